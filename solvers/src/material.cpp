#include "punchkit/material.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "punchkit/errors.hpp"

namespace punchkit {

namespace {

using ld = long double;

std::string at(const char* name, std::size_t i, const char* field) {
    return std::string(name) + "[" + std::to_string(i) + "]." + field;
}

void check_count(const char* name, std::size_t n) {
    if (n < 1 || n > static_cast<std::size_t>(max_spectrum_terms))
        throw InvalidParameter(name, static_cast<double>(n), "1 to " + std::to_string(max_spectrum_terms) + " terms");
}

// The zero of the strictly monotone f on (a, b) (f changes sign there; b may be +inf, then a finite bound is
// found by doubling), by bisection in long double to the last bit.
template <class F>
ld bisect(F f, ld a, ld b, bool increasing) {
    if (std::isinf(b)) {
        b = 2 * a;
        while ((f(b) > 0) != increasing) b *= 2;
    }
    for (int it = 0; it < 20000; ++it) {
        const ld m = (a > 0 && b / a > 4) ? std::sqrt(a) * std::sqrt(b) : a + (b - a) / 2;
        if (!(m > a && m < b)) break;
        ((f(m) > 0) == increasing ? b : a) = m;
    }
    return a + (b - a) / 2;
}

}  // namespace

void validate(const CreepSpectrum& c) {
    require_positive("G_f", c.G_f);
    check_count("creep", c.terms.size());
    for (std::size_t j = 0; j < c.terms.size(); ++j) {
        require_positive(at("creep", j, "kl").c_str(), c.terms[j].kl);
        require_in_range(at("creep", j, "kl").c_str(), c.terms[j].kl, 1e-300, 1e12);
        require_positive(at("creep", j, "lambda").c_str(), c.terms[j].lambda);
    }
}

void validate(const RelaxationSpectrum& r) {
    require_positive("G_inf", r.G_inf);
    check_count("relaxation", r.terms.size());
    for (std::size_t i = 0; i < r.terms.size(); ++i) {
        require_positive(at("relaxation", i, "G").c_str(), r.terms[i].G);
        require_positive(at("relaxation", i, "tau").c_str(), r.terms[i].tau);
    }
}

double relaxation_laplace(const RelaxationSpectrum& r, double s) {
    ld v = r.G_inf;
    for (const RelaxationTerm& t : r.terms) v += ld(t.G) * s * t.tau / (1 + ld(s) * t.tau);
    return static_cast<double>(v);
}

double creep_laplace(const CreepSpectrum& c, double s) {
    ld v = 1;
    for (const CreepTerm& t : c.terms) v += ld(t.kl) / (1 + ld(s) * t.lambda);
    return static_cast<double>(v / c.G_f);
}

CreepSpectrum creep_from_relaxation(const RelaxationSpectrum& r0) {
    validate(r0);
    std::vector<RelaxationTerm> t = r0.terms;  // merged equal tau, decreasing tau
    std::sort(t.begin(), t.end(), [](const RelaxationTerm& a, const RelaxationTerm& b) { return a.tau > b.tau; });
    std::vector<RelaxationTerm> m;
    for (const RelaxationTerm& x : t)
        if (!m.empty() && m.back().tau == x.tau) m.back().G += x.G;
        else m.push_back(x);
    ld Gf = r0.G_inf;
    for (const RelaxationTerm& x : m) Gf += x.G;
    // f(x) = s G~(s) at s = -x: G_f - sum G_i/(1 - x tau_i), decreasing between its poles 1/tau_i.
    auto f = [&](ld x) {
        ld v = Gf;
        for (const RelaxationTerm& y : m) v -= ld(y.G) / (1 - x * ld(y.tau));
        return v;
    };
    CreepSpectrum c;
    c.G_f = static_cast<double>(Gf);
    ld lo = 0;
    for (const RelaxationTerm& p : m) {
        const ld hi = 1 / ld(p.tau);
        const ld x = bisect(f, lo, hi, false);
        const ld lambda = 1 / x;
        ld d = 0;  // d/ds s G~ at s = -x
        for (const RelaxationTerm& y : m) {
            const ld q = 1 - ld(y.tau) / lambda;
            d += ld(y.G) * y.tau / (q * q);
        }
        c.terms.push_back({static_cast<double>(Gf * lambda / d), static_cast<double>(lambda)});
        lo = hi;
    }
    return c;
}

RelaxationSpectrum relaxation_from_creep(const CreepSpectrum& c0) {
    validate(c0);
    std::vector<CreepTerm> t = c0.terms;
    std::sort(t.begin(), t.end(), [](const CreepTerm& a, const CreepTerm& b) { return a.lambda > b.lambda; });
    std::vector<CreepTerm> m;
    for (const CreepTerm& x : t)
        if (!m.empty() && m.back().lambda == x.lambda) m.back().kl += x.kl;
        else m.push_back(x);
    ld klsum = 0;
    for (const CreepTerm& x : m) klsum += x.kl;
    // g(x) = G_f s J~(s) at s = -x: 1 + sum kl_j/(1 - x lambda_j), increasing between its poles 1/lambda_j;
    // one zero between consecutive poles and one above the last.
    auto g = [&](ld x) {
        ld v = 1;
        for (const CreepTerm& y : m) v += ld(y.kl) / (1 - x * ld(y.lambda));
        return v;
    };
    RelaxationSpectrum r;
    r.G_inf = static_cast<double>(ld(c0.G_f) / (1 + klsum));
    for (std::size_t j = 0; j < m.size(); ++j) {
        const ld lo = 1 / ld(m[j].lambda);
        const ld hi = j + 1 < m.size() ? 1 / ld(m[j + 1].lambda) : INFINITY;
        const ld x = bisect(g, lo, hi, true);
        const ld tau = 1 / x;
        ld d = 0;
        for (const CreepTerm& y : m) {
            const ld q = 1 - ld(y.lambda) / tau;
            d += ld(y.kl) * y.lambda / (q * q);
        }
        r.terms.push_back({static_cast<double>(ld(c0.G_f) * tau / d), static_cast<double>(tau)});
    }
    return r;
}

void Material::validate() const {
    require_in_range("nu", nu, 0.0, 0.5);
    punchkit::validate(creep);
}

LayerParameters Material::layer(double h, double a, double V) const {
    std::vector<ViscousTerm> terms;
    for (const CreepTerm& t : creep.terms) terms.push_back({t.kl, t.lambda * V / a});
    LayerParameters p = LayerParameters::with_spectrum(3.0 - 4.0 * nu, h / a, std::move(terms));
    return p.normalized();
}

}  // namespace punchkit
