#pragma once
/// \file physical_case.hpp
/// An engineer's case in SI units, mapped onto the paper's dimensionless problem (section 2):
/// kappa = 3 - 4 nu, Theta_f = G_f/(1 - nu) (eq 1.4), eps = h/a, mu = lambda V/a,
/// k lambda = lambda/beta - 1 (the paper's k = (1/beta)(1 - beta/lambda)) unless kl is given.
/// For the parabolic punch the contact half-width a is unknown (eps and mu depend on it): it is the
/// root of a^2 P_hat(h/a, lambda V/a) = P R / Theta_f, found by a bracketed search in log a and
/// Brent's method. Public API; solve from any number of threads.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/material.hpp"
#include "punchkit/schemes.hpp"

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
    double tol = 0;     ///< > 0: double n until the error estimate is below tol (as the dimensionless commands)
    int max_n = punchkit::largest_n;  ///< the largest n that tol may use
    Nodes nodes = Nodes::automatic;
    bool unilateral = false;  ///< rectangular: unknown contact zone with p >= 0 (unilateral_flat_punch.hpp)
    std::vector<double> x_over_a{};  ///< pressure samples at these x/a in [-1, 1] (empty: `points` uniform ones)
    /// A material with a retardation spectrum (material.hpp): when set it replaces G, nu, lambda, beta, kl
    /// (mu_j = lambda_j V / a for each term; the solution's mu, kl are the dominant term's).
    std::optional<Material> material{};

    void validate() const;  ///< InvalidParameter naming the field and the reason
};

/// The punch moves toward -x (the leading edge is x = -a). Forces per unit length of the punch.
struct PhysicalSolution {
    std::string punch;
    double a = 0, eps = 0, mu = 0, kl = 0, kappa = 0;
    double gamma = 0;   ///< rotation [rad] (0 for the flat punch, which does not rotate)
    double e = 0;       ///< eccentricity of the resultant [m]
    double delta = 0;   ///< indentation [m]
    double P = 0;       ///< force per unit length [N/m]
    /// Horizontal force the layer exerts on the punch [N/m], against the motion when > 0 (toward +x).
    /// Parabolic punch: the pressure on a frictionless cylinder acts through its axis, so
    /// T = int q g'(x) dx = P (gamma - e/R) (docs/physics.md). Flat, level punch: 0.
    double T = 0;
    double friction_coefficient = 0;  ///< T / P (rolling resistance coefficient)
    double dissipation = 0;           ///< T V [W/m]: the power the layer dissipates
    double moment = 0;                ///< P e [N m/m]: the moment about the centre that keeps a flat punch level
    double error_estimate = 0;
    int n = 0;                        ///< modes / collocation points used
    bool tolerance_met = true;        ///< with tol: whether the estimate the tolerance is judged by reached it
    std::vector<double> contact{};    ///< contact zone [m] (the unilateral flat punch can lose contact)
    std::vector<double> x{}, q{};     ///< pressure profile: x [m] in the moving frame, q [Pa]
    bool resolved(double tolerance = resolved_threshold) const { return error_estimate <= tolerance; }
};

/// Stiffer than any material (diamond: ~5e11 Pa); bounds G so that forces stay finite.
inline constexpr double max_modulus = 1e13;
/// The parabolic punch's contact half-width a is searched where eps = h/a is in this range: thinner
/// layers relative to the contact are refused (naming P) before anything expensive is computed.
inline constexpr double physical_eps_min = 0.01;
inline constexpr double physical_eps_max = 1e6;

/// Called with a one-line description of each step of a long solve (the a search), e.g. for a progress line.
using PhysicalProgress = std::function<void(const std::string&)>;

/// Solves the case; `points` pressure samples across the contact (or at x_over_a). The parabolic punch's
/// a is bracketed and found with min(n, 64) modes, then refined with n (with tol: the n that tol needs
/// at that a, and a again with it). Throws InvalidParameter naming the user's
/// input (P, h, V, ...) when a derived eps or mu is out of range or no admissible a can carry P;
/// NumericalFailure when no root is found or a result overflows.
PhysicalSolution solve_physical_case(const PhysicalCase& c, int points = 21, const PhysicalProgress& progress = {});

}  // namespace punchkit
