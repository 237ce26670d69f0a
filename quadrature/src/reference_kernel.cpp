#include "punchkit/reference_kernel.hpp"

#include "spectral/detail/gsl_calls.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_expint.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/layer_symbol.hpp"

namespace punchkit {
namespace {

constexpr double eps_abs = 1e-17;
constexpr double eps_rel = 1e-14;
constexpr std::size_t limit = 2000;

using Fn = std::function<double(double)>;
enum class Weight { cosine, sine };

double call(double x, void* p) { return (*static_cast<const Fn*>(p))(x); }

struct Workspace {
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(limit);
    gsl_integration_workspace* cycle = gsl_integration_workspace_alloc(limit);
    ~Workspace() {
        gsl_integration_workspace_free(w);
        gsl_integration_workspace_free(cycle);
    }
};

void check(int status, const char* what) {
    // Round-off and iteration limits still return the best estimate with its error; report others.
    if (status && status != GSL_EROUND && status != GSL_EMAXITER && status != GSL_ESING && status != GSL_EDIVERGE)
        throw NumericalFailure(std::string("GSL ") + what + " failed: " + gsl_strerror(status));
}

// int over [breaks[0], breaks.back()] (and to infinity when tail) of f(u) * weight(omega u).
Estimate fourier_integral(const Fn& f, double omega, Weight weight, std::vector<double> breaks, bool tail) {
    const detail::QuietGsl quiet;
    Estimate sum;
    if (weight == Weight::sine && omega == 0.0) return sum;
    Workspace ws;
    gsl_function F{&call, const_cast<Fn*>(&f)};
    const bool plain = (omega == 0.0);
    const double w_abs = std::fabs(omega);
    const double sign = (weight == Weight::sine && omega < 0) ? -1.0 : 1.0;
    const auto kind = weight == Weight::sine ? GSL_INTEG_SINE : GSL_INTEG_COSINE;
    std::unique_ptr<gsl_integration_qawo_table, void (*)(gsl_integration_qawo_table*)> table(
        plain ? nullptr : gsl_integration_qawo_table_alloc(w_abs, 1.0, kind, 50), gsl_integration_qawo_table_free);
    // Few oscillations on a piece: Gauss–Kronrod on f * weight; many: QAWO's Chebyshev moments.
    Fn weighted = [&](double u) { return f(u) * (weight == Weight::sine ? std::sin(w_abs * u) : std::cos(w_abs * u)); };
    gsl_function FW{&call, &weighted};
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        const double a = breaks[i], b = breaks[i + 1];
        if (!(b > a)) continue;
        double r = 0, e = 0;
        for (double loose : {1.0, 100.0}) {  // retry looser if round-off spoils the error estimate
            const double ea = eps_abs * loose, er = eps_rel * loose;
            if (plain || w_abs * (b - a) <= 200.0) {
                check(gsl_integration_qag(plain ? &F : &FW, a, b, ea, er, limit, GSL_INTEG_GAUSS61, ws.w, &r, &e), "qag");
            } else {
                gsl_integration_qawo_table_set_length(table.get(), b - a);
                check(gsl_integration_qawo(&F, a, ea, er, limit, ws.w, table.get(), &r, &e), "qawo");
            }
            if (std::isfinite(e)) break;
        }
        sum.value += r;
        sum.error += e;
    }
    if (tail) {
        double r = 0, e = 0;
        if (plain)
            check(gsl_integration_qagiu(&F, breaks.back(), eps_abs, eps_rel, limit, ws.w, &r, &e), "qagiu");
        else
            check(gsl_integration_qawf(&F, breaks.back(), 1e-16, limit, ws.w, ws.cycle, table.get(), &r, &e), "qawf");
        sum.value += r;
        sum.error += e;
    }
    sum.value *= sign;
    return sum;
}

// Break points 0 < b < 10 b < ... so that the adaptive rule sees the scale b of the pole.
std::vector<double> breaks_with(double b, std::vector<double> base) {
    std::vector<double> out{0.0};
    for (double x : {b, 10.0 * b})
        if (x < base.front()) out.push_back(x);
    for (double x : base) out.push_back(x);
    return out;
}

const std::vector<double> fast_decay_breaks{1.0, 4.0, 12.0, 30.0};  // (1 - L) < 1e-23 beyond 30

}  // namespace

Estimate reference_F1(double t, double kappa) {
    Fn f = [kappa](double u) {
        return (u < 1.0 ? -std::expm1(-u) - layer_symbol(u, kappa) : one_minus_layer_symbol(u, kappa) - std::exp(-u)) / u;
    };
    Estimate e = fourier_integral(f, t, Weight::cosine, {0.0, 1.0, 4.0, 12.0, 45.0}, false);
    return {-e.value + 0.5 * std::log1p(t * t), e.error};
}

Estimate reference_dF1dt(double t, double kappa) {
    Fn f = [kappa](double u) { return one_minus_layer_symbol(u, kappa); };
    return fourier_integral(f, t, Weight::sine, breaks_with(1.0, fast_decay_breaks), false);
}

Estimate reference_F2(double t, double kappa, double b) {
    Fn f = [kappa, b](double u) { return one_minus_layer_symbol(u, kappa) * u / (u * u + b * b); };
    return fourier_integral(f, t, Weight::cosine, breaks_with(b, fast_decay_breaks), false);
}

Estimate reference_F3(double t, double kappa, double b) {
    Fn f = [kappa, b](double u) { return one_minus_layer_symbol(u, kappa) * b / (u * u + b * b); };
    return fourier_integral(f, t, Weight::sine, breaks_with(b, fast_decay_breaks), false);
}

Estimate reference_F4(double s) {
    const detail::QuietGsl quiet;
    Workspace ws;
    double r = 0, e = 0;
    if (s == 0) return {0.57721566490153286, 0.0};
    if (s > 0 && s < 1) {
        // -int_0^inf e^{-y} ln(s + y) dy = e^s (gamma + int_0^s e^{-z} ln z dz): the log at z = 0 by QAWS weights.
        // (The direct QAGIU integrand has a near-log singularity at y = -s: 2.8e-8 off at s = 5e-9.)
        Fn minus_exp = [](double z) { return std::exp(-z); };
        gsl_function F{&call, &minus_exp};
        gsl_integration_qaws_table* t = gsl_integration_qaws_table_alloc(0.0, 0.0, 1, 0);  // ln(z - 0)
        check(gsl_integration_qaws(&F, 0.0, s, t, eps_abs, eps_rel, limit, ws.w, &r, &e), "qaws");
        gsl_integration_qaws_table_free(t);
        return {std::exp(s) * (0.57721566490153286 + r), std::exp(s) * e};
    }
    if (s >= 0) {
        Fn f = [s](double y) { return -std::exp(-y) * std::log(s + y); };
        gsl_function F{&call, &f};
        check(gsl_integration_qagiu(&F, 0.0, eps_abs, eps_rel, limit, ws.w, &r, &e), "qagiu");
        return {r, e};
    }
    // s < 0: the integrand has ln|y - y0| at y0 = -s; integrate it with the QAWS log weights.
    const double y0 = -s, span = 40.0;
    Fn minus_exp = [](double y) { return -std::exp(-y); };
    gsl_function F{&call, &minus_exp};
    Estimate out;
    gsl_integration_qaws_table* left = gsl_integration_qaws_table_alloc(0.0, 0.0, 0, 1);   // ln(y0 - y)
    gsl_integration_qaws_table* right = gsl_integration_qaws_table_alloc(0.0, 0.0, 1, 0);  // ln(y - y0)
    check(gsl_integration_qaws(&F, 0.0, y0, left, eps_abs, eps_rel, limit, ws.w, &r, &e), "qaws");
    out = {r, e};
    check(gsl_integration_qaws(&F, y0, y0 + span, right, eps_abs, eps_rel, limit, ws.w, &r, &e), "qaws");
    out.value += r, out.error += e;
    gsl_integration_qaws_table_free(left);
    gsl_integration_qaws_table_free(right);
    Fn tail = [y0](double y) { return -std::exp(-y) * std::log(y - y0); };
    gsl_function T{&call, &tail};
    check(gsl_integration_qagiu(&T, y0 + span, eps_abs, eps_rel, limit, ws.w, &r, &e), "qagiu");
    out.value += r, out.error += e;
    return out;
}

Estimate reference_K2_direct(double t, double kappa, double b) {
    Fn fc = [kappa, b](double u) { return layer_symbol_over_u(u, kappa) * b * b / (b * b + u * u); };
    Fn fs = [kappa, b](double u) { return layer_symbol(u, kappa) * b / (b * b + u * u); };
    const std::vector<double> br = breaks_with(b, {1.0, 5.0, 30.0});
    const Estimate c = fourier_integral(fc, t, Weight::cosine, br, true);
    const Estimate s = fourier_integral(fs, t, Weight::sine, br, true);
    return {c.value - s.value, c.error + s.error};
}

Estimate reference_tanh_transform(double t) {
    // [0, 20] by QAWO; beyond, tanh u = 1 to 1e-17 and int_20^inf cos(ut)/u du = -Ci(20|t|).
    Fn f = [](double u) { return u < 1e-8 ? 1.0 : std::tanh(u) / u; };
    Estimate e = fourier_integral(f, t, Weight::cosine, {0.0, 1.0, 5.0, 20.0}, false);
    const detail::QuietGsl quiet;
    if (t != 0.0) e.value -= gsl_sf_Ci(20.0 * std::fabs(t));
    return e;
}

ReferenceKernel::ReferenceKernel(const LayerParameters& p) : p_(p) {
    p_.validate();
    p_ = p_.normalized();
}

ReferenceKernel::Result ReferenceKernel::evaluate(double w) const {
    require_finite("w", w);
    if (p_.term_count() > 1) {  // a retardation spectrum: the sum of the one-term kernels' viscous parts (linear
        // in the creep function); F2, F3, F4, K2 as kl-weighted means, as KernelTable reports them
        const Result e = ReferenceKernel(LayerParameters{p_.kappa, p_.eps, 1.0, 0.0}).evaluate(w);
        Result r = e;
        double kl_total = 0.0, k2 = 0.0;
        for (double KernelValues::*f : {&KernelValues::F2, &KernelValues::F3, &KernelValues::F4, &KernelValues::K2})
            r.value.*f = r.error.*f = 0.0;
        for (int i = 0; i < p_.term_count(); ++i) {
            const LayerParameters q = p_.term(i);
            const Result t = ReferenceKernel(q).evaluate(w);
            kl_total += q.kl;
            for (double KernelValues::*f : {&KernelValues::F2, &KernelValues::F3, &KernelValues::F4})
                r.value.*f += q.kl * (t.value.*f), r.error.*f += q.kl * (t.error.*f);
            k2 += q.kl * t.value.K2;
            r.error.K2 += q.kl * t.error.K2;
            r.value.dFdw += t.value.dFdw - e.value.dFdw;
            r.value.G += t.value.G - e.value.G;
            r.error.dFdw += t.error.dFdw;
            r.error.G += t.error.G;
            r.error.F += t.error.F;
        }
        r.value.F = e.value.F1 + k2;
        r.value.K2 = k2 / kl_total;
        for (double KernelValues::*f : {&KernelValues::F2, &KernelValues::F3, &KernelValues::F4, &KernelValues::K2})
            r.value.*f /= (f == &KernelValues::K2 ? 1.0 : kl_total), r.error.*f /= kl_total;
        return r;
    }
    const double t = w / p_.eps, s = w / p_.mu, b = p_.eps / p_.mu, nan = std::nan("");
    const Estimate f1 = reference_F1(t, p_.kappa), d1 = reference_dF1dt(t, p_.kappa), f4 = reference_F4(s);
    Result r;
    r.value = {w, f1.value, nan, nan, f4.value, nan, f1.value, d1.value / p_.eps, -d1.value / p_.eps};
    r.error = {0, f1.error, nan, nan, f4.error, nan, f1.error, d1.error / p_.eps, d1.error / p_.eps};
    if (!p_.viscous()) return r;
    const Estimate f2 = reference_F2(t, p_.kappa, b), f3 = reference_F3(t, p_.kappa, b);
    const double kl = p_.kl, mu = p_.mu;
    r.value.F2 = f2.value;
    r.value.F3 = f3.value;
    r.value.K2 = f1.value + f2.value + f3.value + f4.value - std::log(mu / p_.eps);
    r.value.F = f1.value + kl * r.value.K2;
    const double wake = f2.value + f3.value + f4.value;
    r.value.dFdw = w == 0.0 ? nan : d1.value / p_.eps + (kl / mu) * (wake + std::log(std::fabs(s)));
    r.value.G = -d1.value / p_.eps - (kl / mu) * wake;
    r.error.F2 = f2.error;
    r.error.F3 = f3.error;
    r.error.K2 = f1.error + f2.error + f3.error + f4.error;
    r.error.F = f1.error + kl * r.error.K2;
    r.error.dFdw = r.error.G = d1.error / p_.eps + (kl / mu) * (f2.error + f3.error + f4.error);
    return r;
}

KernelValues ReferenceKernel::values(double w) const { return evaluate(w).value; }
KernelValues ReferenceKernel::errors(double w) const { return evaluate(w).error; }

}  // namespace punchkit
