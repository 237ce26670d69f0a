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
/// sine-mapped variable instead (Nodes::sine_mapped; docs/method.md §4). Public API.
///
/// Errors: InvalidParameter (naming the option or parameter) for n out of [2, max_n], invalid parameters
/// or an unsupported range (supported_range.hpp); NumericalFailure for a singular system or a non-positive
/// force (no contact solution). Thread safety: solve from any number of threads.
#include <functional>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/schemes.hpp"
#include "punchkit/series.hpp"

namespace punchkit {

struct ParabolicPunchOptions {
    int n = 64;  ///< number of sine modes phi_1..phi_n (or mapped nodes), 2 <= n <= max_n
    Variant variant = Variant::spectral;
    bool error_estimate = true;  ///< also solve with n/2 modes and, unless that agrees to 1e-12 or the floor, 7n/8 or 3n/4 (spectral variant, automatic or sine-mapped nodes); report the difference
    bool indentation = true;     ///< compute g0 (eq 4.7; needs the F_0n row)
    /// chebyshev: the orthogonal-polynomial method in x. sine_mapped: collocation of the x-derivative of the
    /// equation in c (x = sin(pi h(c)/2)), which resolves the edge layer of width ~mu/kl.
    /// automatic: sine_mapped from kl/mu >= 300 (mu >= 1, n <= 512; on thin layers, eps < 0.05, only below
    /// n = 6 sqrt(kl/mu) up to kl/mu = 3000), for mu < 1 up to n = 512, else chebyshev (docs/method.md §4, §6).
    Nodes nodes = Nodes::automatic;
    /// solve_*_to_tolerance: called after each n with that n and its error estimate (NaN: no solution at that n)
    std::function<void(int n, double estimate)> progress{};
    static constexpr int max_n = punchkit::largest_n;
};

/// The least error_estimate a parabolic-punch estimate reports: a, gamma, e and g carry up to 2.9e-13 of rounding
/// (measured on the accuracy map at N = 128, docs/accuracy-map/), which two agreeing solves cannot rule out.
inline constexpr double parabolic_rounding_floor = 3e-13;

struct ParabolicPunchSolution {
    LayerParameters parameters;
    int n = 0;
    Variant variant = Variant::spectral;
    /// "paper", "separable", "sine-mapped", "windowed" or "elastic" (as FlatPunchSolution::scheme).
    const char* scheme = "";
    // The solution is linear in 1/rho (rho = R/a): at rho = 1,
    double P_hat = 0;     ///< rho P/(Theta_f a)
    double rho_gamma = 0; ///< rho gamma (the rotation at rho = 1)
    double e_over_a = 0;  ///< e/a (independent of rho)
    double rho_g0 = 0;    ///< rho g0 (the indentation at rho = 1; NaN when not computed)
    // The paper's normalization (table of section 5), not multiplied by 100:
    double a = 0;        ///< a sqrt(Theta_f/(P R)) = 1/sqrt(P_hat)
    double gamma = 0;    ///< gamma sqrt(Theta_f R/P)
    double e = 0;        ///< e sqrt(Theta_f/(P R))
    double g = 0;        ///< g sqrt(Theta_f R/P)
    /// the max relative change of a, gamma, e, g from n/2 or, above 1e-12 (spectral variant, automatic or sine-mapped
    /// nodes), the lesser of it and 3 x the change from 7n/8 (n < 128: 2 x from 3n/4, n < 64 the larger of both) (gamma and e relative to max(|value|, 1e-3 a):
    /// they vanish for a symmetric contact); paper variant, forced Chebyshev nodes, n < 16: the change from n/2; at
    /// least parabolic_rounding_floor and the rounding of g (thin layers: g0 cancels terms of size P |ln(2 eps)|)
    double error_estimate = 0;
    /// The least error of a, gamma, e the solver can vouch for from its own structure (relative, measured as
    /// error_estimate; 0 where it knows none); error_estimate is at least this. Set by the windowed split on Chebyshev
    /// nodes (mu < 1): the rounding of its cancellation, and infinity where its grid does not resolve the scale mu.
    double error_floor = 0;
    /// Phi(x) = p(x) sqrt(1 - x^2) with p = q a/P (zero at both edges), as a Chebyshev series in x
    /// (orthogonal-polynomial method: phi = sum phi_n u_n gives Phi = sum phi_n (T_{n-1} - T_{n+1})/sqrt(2 pi))
    /// or in the mapped variable (scheme "sine-mapped").
    Series Phi_series;

    /// The horizontal force T on the punch (against the motion toward -x when > 0) in the paper's
    /// normalization, T/P sqrt(Theta_f R/P) = gamma - e: the pressure on the frictionless cylinder acts
    /// through its axis, so T = int q g' dx = P (gamma - e/R) in physical units (docs/physics.md).
    double friction() const { return gamma - e; }
    /// True when the error estimate is at most `tolerance` (default: punchkit's threshold for a resolved
    /// result, 1e-6); false when it is larger or was not computed (NaN).
    bool resolved(double tolerance = resolved_threshold) const { return error_estimate <= tolerance; }
    double pressure(double x) const;  ///< p(x) = q(x) a / P, |x| <= 1 (0 at the edges)
};

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& options = {});

/// Doubles n from options.n until error_estimate <= tolerance or n would exceed max_n.
ParabolicPunchSolution solve_parabolic_punch_to_tolerance(const KernelTable& kernel, double tolerance,
                                                          ParabolicPunchOptions options = {}, int max_n = punchkit::largest_n);

}  // namespace punchkit
