#pragma once
/// \file flat_punch.hpp
/// The rectangular (flat, sharp-edged) punch of section 3: eq (2.4) with g(x) = g constant and
/// phi(x) = Phi(x)/sqrt(1 - x^2) (eq 3.1), solved by Multhopp–Kalandiya collocation (3.7) on the
/// N zeros of T_N (3.3), or (spectral variant, edge layers) on Gauss–Lobatto nodes of an edge-clustered
/// variable. Public API.
///
/// Errors: InvalidParameter (naming the option or parameter) for n out of [2, max_n], invalid parameters
/// or an unsupported range (supported_range.hpp); NumericalFailure for a singular system.
/// Thread safety: solves share only thread-safe caches; solve from any number of threads.
#include <functional>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/schemes.hpp"
#include "punchkit/series.hpp"

namespace punchkit {

struct FlatPunchOptions {
    int n = 64;                          ///< collocation points, 2 <= n <= max_n
    Variant variant = Variant::spectral;
    bool error_estimate = true;          ///< also solve at n/2 and, unless that agrees to 1e-12 or the floor, at 7n/8 or 3n/4 (spectral variant, automatic or sine-mapped nodes, n >= 16); report the difference
    double half_length = 1.0;            ///< contact zone half-length l in (0, 1] (unilateral solver)
    Nodes nodes = Nodes::automatic;      ///< spectral variant: Chebyshev or sine-mapped collocation
    /// solve_*_to_tolerance: called after each n with that n and its error estimate (NaN: no solution at that n)
    std::function<void(int n, double estimate)> progress{};
    static constexpr int max_n = punchkit::largest_n;  // 134 MB matrix, ~20 s LU on 2 cores
};

/// The least error_P and error_e a flat-punch estimate reports: P and e carry up to 1.2e-13 of rounding (measured on
/// the accuracy map, docs/method.md section 6), which two agreeing solves cannot rule out.
inline constexpr double flat_rounding_floor = 1e-13;
/// The floor for a layer: flat_rounding_floor, and 5e-17 (1 + sum kl) for the kl-sized kernel (kl = 1e4: e wanders
/// by up to 7e-13 between n = 64 and 1024 at eps = 100, mu = 100, kappa = 3; 1.2e-13 at eps = 8, mu = 3, kappa = 1.5).
/// A solution on sine-mapped nodes with the windowed split (slow motion) whose kernel samples are interpolated from a
/// coarser grid reports at least 3e-13: their rounding moves P and e by up to 3.2e-13 (docs/method.md section 6).
double flat_estimate_floor(const LayerParameters& p);

struct FlatPunchSolution {
    LayerParameters parameters;
    int n = 0;
    Variant variant = Variant::spectral;
    /// How the kernel's singular part was treated: "paper", "separable", "sine-mapped", "windowed" or
    /// "elastic" (kl = 0: nothing to split).
    const char* scheme = "";
    double P_per_g = 0;         ///< P/(Theta_f a g) = int phi dxi / g   (eq 4.6)
    double e_over_a = 0;        ///< eccentricity of the resultant, int q x dx / (P a)
    double sif_left = 0;        ///< Phi(-1) normalized by P/(Theta_f a): lim sqrt(1-x^2) q a/P
    double sif_right = 0;       ///< Phi(+1) normalized likewise
    double min_Phi = 0;         ///< min over [-1, 1] of the normalized Phi (< 0: tension, lift-off)
    double error_estimate = 0;  ///< max of the three below (NaN if not computed)
    /// |P(n) - P(n/2)|/P, or (spectral variant, automatic or sine-mapped nodes, n >= 16, when that exceeds 1e-12) the
    /// lesser of it and 3 |P(n) - P(7n/8)|/P (n < 128: 2 |P(n) - P(3n/4)|/P, n < 64 the larger of both), at least flat_estimate_floor
    /// (solvers/src/estimate_levels.hpp)
    double error_P = 0;
    double error_e = 0;         ///< the same for |e(n) - e(m)|/a
    double error_Phi = 0;       ///< the same for max over 65 points of |Phi_n - Phi_m| (normalized Phi; edges included)
    double condition_estimate = 0;  ///< reciprocal condition estimate of the collocation matrix (LU)
    /// The normalized Phi = p(x) sqrt(1 - x^2) as a Chebyshev series in x (Chebyshev nodes) or in the mapped
    /// variable (scheme "sine-mapped").
    Series Phi_series;

    /// True when the error estimate is at most `tolerance` (default: punchkit's threshold for a resolved
    /// result, 1e-6); false when it is larger or was not computed (NaN).
    bool resolved(double tolerance = resolved_threshold) const { return error_estimate <= tolerance; }
    double Phi(double x) const { return Phi_series(x); }  ///< normalized Phi(x), |x| <= 1
    double pressure(double x) const;  ///< p(x) = q(x) a / P, |x| < 1
};

/// Solves the flat-punch problem. The kernel table must have w_max >= 2.
FlatPunchSolution solve_flat_punch(const KernelTable& kernel, const FlatPunchOptions& options = {});

/// Doubles n from options.n until max(error_P, error_e) <= tolerance or n would exceed max_n;
/// returns the last solution (its n and estimates tell whether the tolerance was met).
FlatPunchSolution solve_flat_punch_to_tolerance(const KernelTable& kernel, double tolerance, FlatPunchOptions options = {},
                                                int max_n = punchkit::largest_n);

}  // namespace punchkit
