#pragma once
/// \file parameters.hpp
/// Dimensionless parameters of the layer kernel (paper, section 2).
#include <string>
#include <vector>

namespace punchkit {

/// One term of a retardation spectrum (Prony series): G_f J(t) = 1 + sum_i kl_i (1 - exp(-t/lambda_i)),
/// mu_i = lambda_i V / a. The kernel is linear in the creep function, so
/// F(w) = F1(w/eps) + sum_i kl_i K2(w; mu_i) (docs/method.md, "Retardation spectra").
struct ViscousTerm {
    double kl = 0.0;  ///< kl_i = k_i lambda_i >= 0
    double mu = 1.0;  ///< mu_i = lambda_i V / a > 0
};

/// The largest number of spectrum terms accepted (each term costs one viscous table and one assembly pass).
inline constexpr int max_spectrum_terms = 32;

/// Parameters of the integral equation (2.4).
///  - kappa = 3 - 4 nu, in [1, 3]         (eq 1.3)
///  - eps   = h / a in (0, 1e12]           relative layer thickness
///  - mu    = lambda V / a in (0, 1e15]    relative wake length
///  - kl    = k lambda in [0, 1e12]        viscous weight; the paper's example
///                                         lambda/beta = 1001 gives kl = 1000
struct LayerParameters {
    double kappa = 1.8;
    double eps = 0.25;
    double mu = 600.0;
    double kl = 1000.0;
    /// A retardation spectrum. Empty (the default): the one term (kl, mu) above. Non-empty: these terms replace
    /// (kl, mu), which are then ignored on input (with_spectrum and normalized() set them to the dominant term,
    /// the one with the largest kl_i/mu_i, for display and the scheme choice). Terms with kl_i = 0 are dropped.
    std::vector<ViscousTerm> spectrum = {};

    /// Parameters with the given spectrum (mu, kl set to the dominant term; a one-term spectrum is today's case).
    static LayerParameters with_spectrum(double kappa, double eps, std::vector<ViscousTerm> terms);
    /// Throws InvalidParameter (naming the field, e.g. "spectrum[2].mu") when a value is out of range.
    void validate() const;
    /// The viscous terms with kl_i > 0: the spectrum, or {(kl, mu)} (empty when kl = 0).
    std::vector<ViscousTerm> terms() const;
    /// Number of viscous terms with kl_i > 0.
    int term_count() const;
    /// The same layer in canonical form: a spectrum of at most one term is folded into (kl, mu) (spectrum
    /// emptied), a longer one keeps its terms (kl_i = 0 dropped) and (kl, mu) = the dominant term.
    LayerParameters normalized() const;
    /// (kl, mu) set to the dominant term when the spectrum is non-empty (the spectrum kept as given).
    LayerParameters normalized_fields() const;
    /// The one-term layer of term i of terms().
    LayerParameters term(int i) const;
    /// The one-term layer of the dominant term (largest kl_i/mu_i: the thinnest edge layer, width ~mu_i/kl_i);
    /// the layer itself when it has one term; elastic (kl = 0) when none.
    LayerParameters dominant() const;
    /// sum_i kl_i (the relaxed layer's modulus is Theta_f/(1 + sum kl_i)).
    double total_kl() const;
    /// The smallest mu_i of the viscous terms (the shortest wake, which the windowed split resolves); mu without them.
    double smallest_mu() const;
    /// sum_i kl_i/mu_i (the coefficient of the kernel's w ln|w| part: the edge layer's width ~1/sum); 0 without terms.
    double total_kl_over_mu() const;
    /// True when the viscous part K2 enters the kernel (some kl_i > 0).
    bool viscous() const noexcept {
        if (spectrum.empty()) return kl > 0.0;
        for (const ViscousTerm& t : spectrum)
            if (t.kl > 0.0) return true;
        return false;
    }
    std::string describe() const;
};

}  // namespace punchkit
