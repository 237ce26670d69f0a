#pragma once
/// \file physical_case.hpp
/// An engineer's case in SI units, mapped onto the paper's dimensionless problem (section 2):
/// kappa = 3 - 4 nu, Theta_f = G_f/(1 - nu) (eq 1.4), eps = h/a, mu = lambda V/a,
/// k lambda = lambda/beta - 1 (the paper's k = (1/beta)(1 - beta/lambda)) unless kl is given.
/// For the parabolic punch the contact half-width a is unknown (eps and mu depend on it): it is the
/// root of a^2 P_hat(h/a, lambda V/a) = P R / Theta_f, found by a bracketed search in log a and
/// Brent's method.
#include <optional>
#include <string>
#include <vector>

#include "punchkit/collocation_matrix.hpp"

namespace punchkit {

struct PhysicalCase {
    std::string punch = "parabolic";  ///< "parabolic" or "rectangular"
    double P = 0;       ///< force per unit length [N/m] (parabolic)
    double R = 0;       ///< radius of curvature at the vertex [m] (parabolic)
    double a = 0;       ///< half-width of the base [m] (rectangular)
    double delta = 0;   ///< indentation [m] (rectangular)
    double h = 0;       ///< layer thickness [m]
    double V = 0;       ///< speed [m/s]
    double lambda = 0;  ///< relaxation constant lambda [s]
    double beta = 0;    ///< relaxation constant beta [s]
    std::optional<double> kl;  ///< k lambda directly (overrides lambda/beta - 1)
    double G = 0;       ///< instantaneous shear modulus G_f [Pa]
    double nu = 0.3;    ///< Poisson's ratio, in [0, 0.5]
    int n = 64;         ///< modes / collocation points
    Variant variant = Variant::spectral;

    void validate() const;  ///< InvalidParameter naming the field and the reason
};

struct PhysicalSolution {
    std::string punch;
    double a = 0, eps = 0, mu = 0, kl = 0, kappa = 0;
    double gamma = 0;   ///< rotation [rad] (0 for the flat punch, which does not rotate)
    double e = 0;       ///< eccentricity of the resultant [m]
    double delta = 0;   ///< indentation [m]
    double P = 0;       ///< force per unit length [N/m]
    double error_estimate = 0;
    std::vector<double> x, q;  ///< pressure profile: x [m] in the moving frame, q [Pa]
};

/// Solves the case; `points` pressure samples across the contact. Throws NumericalFailure when
/// no contact half-width exists in a^ in [1e-6, 1e6] x the Hertz value.
PhysicalSolution solve_physical_case(const PhysicalCase& c, int points = 21);

/// Reads a case from JSON text (fields as in PhysicalCase; "variant": "spectral"|"paper").
PhysicalCase physical_case_from_json(const std::string& text);

}  // namespace punchkit
