#pragma once
/// \file parabolic_punch.hpp
/// The parabolic punch with smooth edges (paper, section 4): g(x) = g0 + gamma x - x^2/(2 rho),
/// phi(+-1) = 0, phi = omega(x) sqrt(1 - x^2) (eq 4.9), solved in the orthonormal systems (4.11):
///   phi_m - sum_n M_mn phi_n = -g_m, m >= 1       (eq 4.14, right-hand side -g_m; see docs)
///   gamma sqrt(pi) = sum_n M_0n phi_n             (solvability, eq 4.5 second)
/// with M = (kl/mu) a + G/pi (paper) or M = (kl/mu) E' a' E + H/pi (spectral: the whole
/// (kl/mu) e^{w/mu} ln|w| is applied exactly; E, E' multiply by e^{+-cos/mu}), the force from
/// eq 4.5 (P/(Theta_f a) = sqrt(pi/2) phi_1), the eccentricity from eq 4.8 and g0 from eq 4.7.
/// For the edge layer at large kl/mu (width ~mu/kl) the same equation's x-derivative is collocated in the
/// sine-mapped variable instead (Nodes, sine_mapped_derivative_matrix; docs/method.md §4).
#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "spectral/assembly/collocation_matrix.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "spectral/bases/sine_map.hpp"

namespace punchkit {

struct ParabolicPunchOptions {
    int n = 64;  ///< number of sine modes phi_1..phi_n, 2 <= n <= max_n
    Variant variant = Variant::spectral;
    bool error_estimate = true;  ///< also solve with n/2 modes and report the difference
    bool indentation = true;     ///< compute g0 (eq 4.7; needs the F_0n row)
    /// chebyshev: the orthogonal-polynomial method in x. sine_mapped: collocation of the x-derivative of the
    /// equation in c (x = sin(pi h(c)/2), sine_map.hpp), which resolves the edge layer of width ~mu/kl.
    /// automatic: sine_mapped from kl/mu >= parabolic_sine_map_min_kl_over_mu (mu >= 1), else chebyshev.
    Nodes nodes = Nodes::automatic;
    /// solve_*_to_tolerance: called after each n with that n and its error estimate (e.g. a progress line)
    std::function<void(int n, double estimate)> progress{};
    static constexpr int max_n = 4096;
};

struct ParabolicPunchSolution {
    LayerParameters parameters;
    int n = 0;
    Variant variant = Variant::spectral;
    // At rho = R/a = 1 (the solution is linear in 1/rho):
    double P_hat = 0;    ///< P/(Theta_f a)
    double gamma1 = 0;   ///< rotation gamma
    double e1 = 0;       ///< e/a
    double g1 = 0;       ///< indentation g0 (NaN when not computed)
    // The paper's normalization (table of section 5), not multiplied by 100:
    double a = 0;        ///< a sqrt(Theta_f/(P R)) = 1/sqrt(P_hat)
    double gamma = 0;    ///< gamma sqrt(Theta_f R/P)
    double e = 0;        ///< e sqrt(Theta_f/(P R))
    double g = 0;        ///< g sqrt(Theta_f R/P)
    /// max relative change of a, gamma, e, g between n and n/2 (gamma and e relative to max(|value|, 1e-3 a):
    /// they vanish for a symmetric contact)
    double error_estimate = 0;
    std::vector<double> phi;    ///< phi_n, n = 1..N, at rho = 1 (empty for the sine-mapped scheme)
    /// Nodes::sine_mapped: eq (2.4) with g0 + gamma x - x^2/2 collocated at Gauss–Lobatto nodes in
    /// c = (2/pi) asin x, unknowns Phi = phi sqrt(1 - x^2) with Phi(+-1) = 0 replaced by g0 and gamma;
    /// `mapped_Phi` holds the Chebyshev coefficients in c of Phi/P_hat.
    bool sine_mapped = false;
    std::vector<double> mapped_Phi;
    EdgeMap map;

    /// The horizontal force T on the punch (against the motion toward -x when > 0) in the paper's
    /// normalization, T/P sqrt(Theta_f R/P) = gamma - e: the pressure on the frictionless cylinder acts
    /// through its axis, so T = int q g' dx = P (gamma - e/R) in physical units (docs/physics.md).
    double friction() const { return gamma - e; }
    /// True when the error estimate is at most `tolerance` (default: punchkit's threshold for a resolved
    /// result, 1e-6); false when it is larger or was not computed (NaN).
    bool resolved(double tolerance = resolved_threshold) const { return error_estimate <= tolerance; }
    double pressure(double x) const;  ///< p(x) = q(x) a / P, |x| <= 1
};

/// From this kl/mu on (mu >= 1) the automatic nodes are sine-mapped: measured crossover of the two schemes
/// against the orthogonal-polynomial method at n = 2048 (docs/method.md §4): at kl/mu = 200 the mapped
/// scheme is better for n <= 64 (2e-10 against 2e-9), at 300 for n <= 96, both ~1e-14 at n = 128.
inline constexpr double parabolic_sine_map_min_kl_over_mu = 300.0;
/// Automatic nodes are sine-mapped only up to this n: its set-up is O(n^3) partly in extended precision
/// (whole solve with estimate at kl/mu = 1e4: 1.1 s at n = 512, 10.5 s at 1024, measured), while from
/// n = 1024 the orthogonal-polynomial method has converged over the whole box (kl/mu = 1e4: 1.3e-14 at
/// n = 1024 against n = 4096, 0.3 s). Forced sine-mapped nodes allow n <= 2 * this.
inline constexpr int parabolic_sine_map_max_n = 512;
/// Whether n modes use the sine-mapped scheme (throws InvalidParameter for forced nodes that cannot).
bool parabolic_uses_sine_map(Variant v, const LayerParameters& p, Nodes nodes = Nodes::automatic, int n = 0);
/// The tanh stretching of the parabolic punch's sine-mapped scheme: the flat punch's log10(kl/(100 mu)) below
/// kl/mu = 1e3, then 1 + 2 log10(kl/(1000 mu)) up to 2.5 (measured best at n = 128: 1 at kl/mu = 1e3, 1.7 at
/// 2e3, 1.5-2 at 3e3, 2-2.5 at 1e4; at kl/mu = 300, n = 64: 0.5 gives 4e-11, 1 gives 2e-10).
double parabolic_sine_map_beta(const LayerParameters& p);

/// The (n+1) x n matrix M of the system (rows m = 0..n, row 0 gives gamma; columns phi_1..phi_n),
/// exposed for benchmarks and for users who assemble their own right-hand sides.
Eigen::MatrixXd parabolic_system_matrix(const KernelTable& kernel, int n, Variant variant);

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& options = {});

/// Doubles n from options.n until error_estimate <= tolerance or n would exceed max_n.
ParabolicPunchSolution solve_parabolic_punch_to_tolerance(const KernelTable& kernel, double tolerance,
                                                          ParabolicPunchOptions options = {}, int max_n = 4096);

}  // namespace punchkit
