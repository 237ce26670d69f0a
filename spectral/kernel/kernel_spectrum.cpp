// KernelTable for a retardation spectrum (>= 2 viscous terms): one one-term table per term and the elastic
// table, the kernel functions as sums over the terms (F = F1 + sum_i kl_i K2(w; mu_i), exact by linearity).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "spectral/kernel/elastic_table.hpp"
#include "spectral/kernel/uniform_grid.hpp"
#include "spectral/kernel/viscous_table.hpp"

namespace punchkit {

struct KernelTable::Spectrum {
    std::vector<KernelTable> terms;  // one-term kernels (viscous tables shared through the cache)
    std::vector<double> kl;          // kl_i
    double kl_total = 0;
    std::unique_ptr<const KernelTable> elastic;  // kl = 0
    bool aligned = false;  // every term's viscous table on the first term's grid, with the spectrum's elastic table
    bool fused = false;    // aligned, and every term has the remainders' table bx_
};

void KernelTable::build_spectrum(const KernelTableOptions& opt) {
    auto s = std::make_shared<Spectrum>();
    s->elastic = std::make_unique<const KernelTable>(LayerParameters{p_.kappa, p_.eps, 1.0, 0.0}, opt);
    elastic_ = s->elastic->elastic_;
    const int n = p_.term_count();
    s->terms.reserve(n);
    for (int i = 0; i < n; ++i) {
        s->terms.emplace_back(p_.term(i), opt);
        s->kl.push_back(s->terms.back().p_.kl);
        s->kl_total += s->kl.back();
    }
    log_eps_ = std::log(p_.eps);
    const KernelTable& first = s->terms.front();
    s->aligned = true;
    for (const KernelTable& t : s->terms) {
        const UniformGrid &g = t.viscous_->grid(), &g0 = first.viscous_->grid();
        s->aligned = s->aligned && t.elastic_ == elastic_ && g.step() == g0.step() && g.first() == g0.first() &&
                     g.last() == g0.last();
    }
    s->fused = s->aligned;
    for (const KernelTable& t : s->terms) s->fused = s->fused && !t.bx_.empty();
    spectrum_ = std::move(s);
}

int KernelTable::term_count() const noexcept {
    if (spectrum_) return static_cast<int>(spectrum_->terms.size());
    return viscous_ ? 1 : 0;
}

const KernelTable& KernelTable::term_kernel(int i) const {
    if (!spectrum_ || i < 0 || i >= static_cast<int>(spectrum_->terms.size()))
        throw InvalidParameter("term", i, "a term index of a kernel with a spectrum of >= 2 terms");
    return spectrum_->terms[i];
}

const KernelTable& KernelTable::elastic_kernel() const {
    if (!spectrum_) throw InvalidParameter("spectrum", p_.describe(), "a kernel with a spectrum of >= 2 terms");
    return *spectrum_->elastic;
}

double KernelTable::spectrum_weighted(double w, double KernelValues::*field) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) sum += spectrum_->kl[i] * (spectrum_->terms[i].all(w).*field);
    return sum / spectrum_->kl_total;
}

KernelValues KernelTable::spectrum_all(double w) const {
    const KernelValues e = spectrum_->elastic->all(w);
    KernelValues v = e;
    v.F2 = v.F3 = v.F4 = v.K2 = 0.0;
    double k2 = 0.0;
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) {
        const KernelValues t = spectrum_->terms[i].all(w);
        const double kl = spectrum_->kl[i];
        v.F2 += kl * t.F2;
        v.F3 += kl * t.F3;
        v.F4 += kl * t.F4;
        k2 += kl * t.K2;
        v.dFdw += t.dFdw - e.dFdw;  // the viscous part of term i
        v.G += t.G - e.G;
    }
    v.F = e.F1 + k2;
    v.K2 = k2 / spectrum_->kl_total;
    v.F2 /= spectrum_->kl_total;
    v.F3 /= spectrum_->kl_total;
    v.F4 /= spectrum_->kl_total;
    return v;
}

bool KernelTable::spectrum_fused() const noexcept { return spectrum_ && spectrum_->fused; }

// The spectral remainders summed over the terms from one stencil at t = |w|/eps (one F1 lookup): the sum over i of the
// one-term derivative_regular_pair (derivative) or regular_pair, minus the elastic part counted once per term.
template <bool derivative>
KernelTable::Pair KernelTable::fused_spectrum_pair(double abs_w) const {
    check_w(abs_w);
    const double t = abs_w / p_.eps;
    const bool on_table = t <= ElasticTable::asymptotic_limit;  // beyond, F1 = ln t and F1' = 1/t
    const UniformGrid& vg = spectrum_->terms.front().viscous_->grid();
    const UniformGrid::Stencil st = on_table ? elastic_->grid().stencil(t) : vg.stencil(t);
    const double f1 = on_table ? elastic_->F1(st) : std::log(t);
    double plus = 0.0, minus = 0.0;  // sum_i w_i bx_i(+-t), w_i = kl_i/mu_i (derivative) or kl_i
    double weight = 0.0;             // sum_i w_i
    for (const KernelTable& term : spectrum_->terms) {
        const double w = derivative ? term.p_.kl / term.p_.mu : term.p_.kl;
        plus += w * vg.apply(term.bx_, st);
        minus += w * term.viscous_->mirrored_apply(term.bx_, st);
        weight += w;
    }
    if (!derivative) return {log_eps_ + f1 + plus, log_eps_ + f1 + minus};
    const double d = -(on_table ? elastic_->dF1dt(st) : 1.0 / t) / p_.eps, base = -f1 - log_eps_;
    return {d - weight * base - plus, -d - weight * base - minus};
}
template KernelTable::Pair KernelTable::fused_spectrum_pair<true>(double) const;
template KernelTable::Pair KernelTable::fused_spectrum_pair<false>(double) const;

// F (derivative = false) or G at signed points, all terms from one stencil at t = |w|/eps: term i adds kl_i x_i
// (F) or -(kl_i/mu_i)(x_i + ln(mu_i/eps) - F1) (G), x_i = B_i + F4(w/mu_i) - gamma, from bx_i + expm1(s) ln|w| where
// term i has it (bx = B + F4 - gamma - expm1(s) ln|w|, no F4 call) and the closed form F4 otherwise.
template <bool derivative>
void KernelTable::spectrum_values(const double* w, int count, double* out, double split_mu) const {
    if (!spectrum_->aligned) {
        for (int i = 0; i < count; ++i) {
            const Pair v = spectrum_pair(std::fabs(w[i]), derivative ? &KernelTable::G_pair : &KernelTable::F_pair);
            out[i] = w[i] >= 0 ? v.plus : v.minus;
            for (const KernelTable& term : spectrum_->terms)  // the split terms' log parts
                if (term.p_.mu >= split_mu && w[i] != 0.0)
                    out[i] -= (derivative ? -term.p_.kl / term.p_.mu : term.p_.kl) * std::expm1(w[i] / term.p_.mu) *
                              std::log(std::fabs(w[i]));
        }
        return;
    }
    constexpr int B = 4;  // points at a time: the terms' F4 recurrences side by side (f4_minus_gamma_values)
    const UniformGrid& vg = spectrum_->terms.front().viscous_->grid();
    for (int i0 = 0; i0 < count; i0 += B) {
        const int b = std::min(B, count - i0);
        double t[B], f1[B], log_w[B], s[B], f4[B], sum[B] = {};
        UniformGrid::Stencil st[B];
        for (int j = 0; j < b; ++j) {
            const double abs_w = std::fabs(w[i0 + j]);
            check_w(abs_w);
            t[j] = abs_w / p_.eps;
            const bool on_table = t[j] <= ElasticTable::asymptotic_limit;  // beyond, F1 = ln t
            st[j] = on_table ? elastic_->grid().stencil(t[j]) : vg.stencil(t[j]);
            f1[j] = on_table ? elastic_->F1(st[j]) : std::log(t[j]);
            log_w[j] = std::log(abs_w);
        }
        for (const KernelTable& term : spectrum_->terms) {
            const ViscousTable& v = *term.viscous_;
            const double mu = term.p_.mu, weight = derivative ? term.p_.kl / mu : term.p_.kl;
            const bool split = mu >= split_mu;  // x without expm1(s) ln|w|
            if (term.bx_.empty()) {
                for (int j = 0; j < b; ++j) s[j] = w[i0 + j] / mu;
                f4_minus_gamma_values(s, b, f4);
            }
            for (int j = 0; j < b; ++j) {
                const bool minus = w[i0 + j] < 0;
                double x;
                if (!term.bx_.empty()) {
                    x = minus ? v.mirrored_apply(term.bx_, st[j]) : vg.apply(term.bx_, st[j]);
                    if (!split && w[i0 + j] != 0.0) x += std::expm1(w[i0 + j] / mu) * log_w[j];
                } else {
                    x = (minus ? v.B_mirrored(st[j]) : v.B(st[j])) + f4[j];
                    if (split && w[i0 + j] != 0.0) x -= std::expm1(w[i0 + j] / mu) * log_w[j];
                }
                sum[j] += weight * (derivative ? x + term.log_c_ - f1[j] : x);
            }
        }
        for (int j = 0; j < b; ++j) {
            if (!derivative) {
                out[i0 + j] = f1[j] + sum[j];
                continue;
            }
            const bool on_table = t[j] <= ElasticTable::asymptotic_limit;
            const double d = -(on_table ? elastic_->dF1dt(st[j]) : 1.0 / t[j]) / p_.eps;  // -F1'(t)/eps at +|w|; odd
            out[i0 + j] = (w[i0 + j] < 0 ? -d : d) - sum[j];
        }
    }
}
template void KernelTable::spectrum_values<true>(const double*, int, double*, double) const;
template void KernelTable::spectrum_values<false>(const double*, int, double*, double) const;

KernelTable::Pair KernelTable::spectrum_pair(double abs_w, Pair (KernelTable::*f)(double) const) const {
    const Pair e = (spectrum_->elastic.get()->*f)(abs_w);
    Pair sum = e;
    for (const KernelTable& t : spectrum_->terms) {
        const Pair x = (t.*f)(abs_w);
        sum.plus += x.plus - e.plus;
        sum.minus += x.minus - e.minus;
    }
    return sum;
}

}  // namespace punchkit
