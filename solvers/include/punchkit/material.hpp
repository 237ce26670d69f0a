#pragma once
/// \file material.hpp
/// Viscoelastic materials with a retardation spectrum, and the exact interconversion of the generalized Maxwell
/// (relaxation, Prony) form, which fits of dynamic tests give, to the creep form the kernel uses. Public API.
///
///  - Creep form:      G_f J(t) = 1 + sum_j kl_j (1 - exp(-t/lambda_j))       (paper eq 1.4 for one term)
///  - Relaxation form: G(t) = G_inf + sum_i G_i exp(-t/tau_i),  G_f = G_inf + sum_i G_i.
/// In the Laplace domain s G~(s) s J~(s) = 1 with s G~(s) = G_f - sum_i G_i/(1 + s tau_i) and
/// s J~(s) = (1 + sum_j kl_j/(1 + s lambda_j))/G_f: the retardation rates 1/lambda_j are the zeros x of
/// G_f - sum_i G_i/(1 - x tau_i), exactly one below 1/tau_max and one between consecutive 1/tau_i (the function
/// decreases between its poles), found by bisection in long double; the residues give
/// kl_j = G_f lambda_j / sum_i G_i tau_i/(1 - tau_i/lambda_j)^2. The inverse map is the same construction on
/// s J~. One term: G_f = G_inf + G_1, kl = G_1/G_inf, lambda = tau G_f/G_inf.
#include <string>
#include <vector>

#include "punchkit/parameters.hpp"

namespace punchkit {

struct CreepTerm {
    double kl = 0;      ///< kl_j > 0
    double lambda = 0;  ///< retardation time lambda_j > 0 [s]
};
struct CreepSpectrum {
    double G_f = 0;  ///< instantaneous (glassy) shear modulus [Pa]
    std::vector<CreepTerm> terms;
};
struct RelaxationTerm {
    double G = 0;    ///< G_i > 0 [Pa]
    double tau = 0;  ///< relaxation time tau_i > 0 [s]
};
struct RelaxationSpectrum {
    double G_inf = 0;  ///< equilibrium (rubbery) modulus > 0 [Pa]
    std::vector<RelaxationTerm> terms;
};

/// A material: Poisson's ratio and the creep spectrum (at most max_spectrum_terms terms).
struct Material {
    double nu = 0.3;
    CreepSpectrum creep;
    void validate() const;  ///< InvalidParameter naming e.g. "creep[2].lambda"
    /// The dimensionless layer at contact half-width a, thickness h, speed V: mu_j = lambda_j V / a.
    LayerParameters layer(double h, double a, double V) const;
};

void validate(const CreepSpectrum& c);       ///< InvalidParameter naming "G_f", "creep[j].kl", "creep[j].lambda"
void validate(const RelaxationSpectrum& r);  ///< InvalidParameter naming "G_inf", "relaxation[i].G", "relaxation[i].tau"
/// Exact conversion (equal tau_i merged); terms sorted by decreasing time.
CreepSpectrum creep_from_relaxation(const RelaxationSpectrum& r);
RelaxationSpectrum relaxation_from_creep(const CreepSpectrum& c);
/// s G~(s) and s J~(s) (for checks).
double relaxation_laplace(const RelaxationSpectrum& r, double s);
double creep_laplace(const CreepSpectrum& c, double s);

}  // namespace punchkit
