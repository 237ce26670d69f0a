#include "punchkit/parameters.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "punchkit/errors.hpp"

namespace punchkit {

LayerParameters LayerParameters::with_spectrum(double kappa, double eps, std::vector<ViscousTerm> terms) {
    LayerParameters p{kappa, eps, 1.0, 0.0};
    p.spectrum = std::move(terms);
    return p.normalized_fields();
}

LayerParameters LayerParameters::normalized_fields() const {
    LayerParameters p = *this;
    if (p.spectrum.empty()) return p;
    const LayerParameters d = p.dominant();
    p.mu = d.mu;
    p.kl = d.kl;
    return p;
}

std::vector<ViscousTerm> LayerParameters::terms() const {
    std::vector<ViscousTerm> out;
    if (spectrum.empty()) {
        if (kl > 0.0) out.push_back({kl, mu});
        return out;
    }
    for (const ViscousTerm& t : spectrum)
        if (t.kl > 0.0) out.push_back(t);
    return out;
}

int LayerParameters::term_count() const { return static_cast<int>(terms().size()); }

LayerParameters LayerParameters::term(int i) const {
    const std::vector<ViscousTerm> t = terms();
    if (i < 0 || i >= static_cast<int>(t.size()))
        throw InvalidParameter("term", i, "in [0, " + std::to_string(t.size()) + ")");
    return {kappa, eps, t[i].mu, t[i].kl};
}

LayerParameters LayerParameters::dominant() const {
    const std::vector<ViscousTerm> t = terms();
    if (t.empty()) return {kappa, eps, spectrum.empty() ? mu : 1.0, 0.0};
    std::size_t best = 0;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i].kl / t[i].mu > t[best].kl / t[best].mu) best = i;
    return {kappa, eps, t[best].mu, t[best].kl};
}

LayerParameters LayerParameters::normalized() const {
    if (spectrum.empty()) return *this;
    const std::vector<ViscousTerm> t = terms();
    if (t.size() <= 1) {
        LayerParameters p{kappa, eps, t.empty() ? (spectrum.empty() ? mu : spectrum[0].mu) : t[0].mu,
                          t.empty() ? 0.0 : t[0].kl};
        return p;
    }
    LayerParameters p = normalized_fields();
    p.spectrum = t;
    return p;
}

double LayerParameters::total_kl() const {
    double s = 0.0;
    for (const ViscousTerm& t : terms()) s += t.kl;
    return s;
}

double LayerParameters::smallest_mu() const {
    double m = mu;
    const std::vector<ViscousTerm> t = terms();
    if (!t.empty()) m = t.front().mu;
    for (const ViscousTerm& x : t) m = std::min(m, x.mu);
    return m;
}

double LayerParameters::total_kl_over_mu() const {
    double s = 0.0;
    for (const ViscousTerm& t : terms()) s += t.kl / t.mu;
    return s;
}

void LayerParameters::validate() const {
    require_in_range("kappa", kappa, 1.0, 3.0);
    require_positive("eps", eps);
    require_in_range("eps", eps, 1e-300, 1e12);
    if (!spectrum.empty()) {
        if (spectrum.size() > static_cast<std::size_t>(max_spectrum_terms))
            throw InvalidParameter("spectrum", static_cast<double>(spectrum.size()),
                                   "at most " + std::to_string(max_spectrum_terms) + " terms");
        for (std::size_t i = 0; i < spectrum.size(); ++i) {
            const std::string name = "spectrum[" + std::to_string(i) + "]";
            require_positive((name + ".mu").c_str(), spectrum[i].mu);
            require_in_range((name + ".mu").c_str(), spectrum[i].mu, 1e-300, 1e15);
            require_nonnegative((name + ".kl").c_str(), spectrum[i].kl);
            require_in_range((name + ".kl").c_str(), spectrum[i].kl, 0.0, 1e12);
        }
        require_in_range("sum of spectrum kl", total_kl(), 0.0, 1e12);
        return;
    }
    require_positive("mu", mu);
    require_nonnegative("kl", kl);
    // Beyond these the kernel's magnitudes (kl K2, kl/mu) leave the range where the solvers' sums
    // stay finite; physical layers have kl = lambda/beta - 1 of order 1e3-1e6.
    require_in_range("kl", kl, 0.0, 1e12);
    require_in_range("eps", eps, 1e-300, 1e12);
    require_in_range("mu", mu, 1e-300, 1e15);
}

std::string LayerParameters::describe() const {
    char buf[160];
    if (!spectrum.empty()) {
        std::snprintf(buf, sizeof buf, "kappa=%.6g eps=%.6g spectrum=", kappa, eps);
        std::string s = buf;
        for (std::size_t i = 0; i < spectrum.size(); ++i) {
            std::snprintf(buf, sizeof buf, "%s%.6g:%.6g", i ? "," : "", spectrum[i].kl, spectrum[i].mu);
            s += buf;
        }
        return s;
    }
    std::snprintf(buf, sizeof buf, "kappa=%.6g eps=%.6g mu=%.6g kl=%.6g", kappa, eps, mu, kl);
    return buf;
}

}  // namespace punchkit
