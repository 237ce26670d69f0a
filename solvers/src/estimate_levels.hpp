#pragma once
// The coarse solves behind an error estimate at n, shared by the punches. The spectral schemes the automatic policy
// picks, and the sine-mapped ones, converge geometrically and fast: the change from n/2 (the error at n/2) overstated
// the error at n = 128 by more than 100x in 60 of 132 flat-punch cases (up to 8e7x), the change from 3n/4 in 29 of
// 133 (accuracy map, kl = 1e3: mu < 1 and eps <= 0.1). There three times the change from 7n/8: honest while the error
// falls by 4/3 from 7n/8 to n (docs/method.md §6 has the measurements); where the screen shows geometric convergence
// less, by the mean rate from n/2 to 7n/8 (extrapolated_estimate, round 18). Below n = 128 the convergence can still be
// pre-asymptotic or not monotone (the sine-mapped parabolic punch at eps = 0.25, mu = 1, kl = 1e3 errs 1.1e-8, 2.9e-9,
// 1.0e-8, 1.25e-8 at n = 56, 63, 64, 65, where 3 d(7n/8) was 6.8e-9 at n = 65): there twice the change from 3n/4
// (the previous flat rule; never below the error at n = 64 on either grid), below n = 64 with 3 d(7n/8) beside it (an
// elastic thin layer, eps = 0.03, crosses its limit between n = 12 and 16: P(14) and P(16) agree to 5e-9 for an error
// of 3e-4; at n = 32, eps = 0.01, mu = 3162, 2 d(3n/4) was 9.3e-7 for an error of 8.7e-6). One level from 64 on keeps
// the estimate's cost near the old one (a parabolic sweep at n = 64 refines 60 of 400 cases). The paper variant
// (algebraic convergence) and forced Chebyshev nodes: the change from n/2.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "punchkit/parameters.hpp"

namespace punchkit::detail {

/// The rounding scale of a solution from its kernel's cancellation: on a thin layer -ln|v| + ln(eps/l) + F cancels
/// parts of size ~1 + |ln(eps/l)| into a kernel of size ~1/P_el (P_el: the force per indentation on the elastic
/// layer, which for an incompressible one grows like eps^-3: the flat punch's 1e6 at kappa = 1, eps = 0.0101), so
/// their rounding moves the solution by ~u (1 + |ln(eps/l)|) P_el, relative (a near-constant shift of the kernel, which
/// the changes over n do not see). P_el from the solution's P: P (1 + sum kl_i/(1 + 3 mu_i)) (slow motion relaxes the
/// layer by 1 + kl; measured P_el/P: kappa = 1.8, eps = 0.01, kl = 1e3: 865, 35, 11 at mu = 0.1, 10, 31.6, where this
/// gives 770, 33, 11.4; kappa = 1, eps = 0.0101, mu = 10, kl = 100: 4, here 4.2). Each punch scales it by its measured
/// safety (flat_punch.cpp, parabolic_punch.cpp). unit: the assembly's rounding unit (long double's where the matrix is
/// extended, extended_flat_matrix.hpp).
inline double kernel_cancellation_rounding(const LayerParameters& p, double half_length, double P,
                                           double unit = std::numeric_limits<double>::epsilon()) {
    double relaxation = 1.0;
    for (const ViscousTerm& t : p.terms()) relaxation += t.kl / (1.0 + 3.0 * t.mu);
    return unit * (1.0 + std::fabs(std::log(p.eps / half_length))) * std::fabs(P) * relaxation;
}

struct CoarseLevel {
    int n;          // the coarse solve's n
    double safety;  // the estimate is at least safety x the change from it
};

inline constexpr int two_level_max_n = 64, tight_level_min_n = 128;

/// The estimate from a change d between n and a level: safety x d, less the part of it that is the rounding floor
/// (agreeing to the floor, two solves say nothing about convergence; safety x rounding would be noise counted
/// thrice: kl = 1e4, mu = 0.1, eps = 0.25: changes of 3.4e-13 between n = 224 and 256, e wandering by 6.8e-13 from
/// n = 512 to 1024, so --tol 1e-12 doubled on to n = 4096), never below the floor.
inline double estimate_from_change(const CoarseLevel& level, double d, double floor) {
    if (!(d >= 0.0) || !(floor >= 0.0)) return std::numeric_limits<double>::infinity();  // NaN: nothing resolved
    return std::max(floor, level.safety * d - (level.safety - 1.0) * floor);
}

/// The tight level's estimate (7n/8 from n = tight_level_min_n, safety 3) from its change d and the screen's dn2 (n/2),
/// where both say the convergence is geometric: the error fell from n/2 to 7n/8 by the mean factor r = (d/dn2)^(1/3)
/// per n/8, and the estimate allows the last n/8 to fall extrapolation_margin times slower, f = margin r, but not below
/// extrapolation_least (claiming at most that the error falls 4.3-fold from 7n/8: e(n) <= 0.3 (e(7n/8) - e(n))) nor
/// above the level's safety (the extrapolation binds for r < 0.3). With rounding noise of up to `floor` in each
/// solution, the discretization error at 7n/8 is at most d + 2 floor and the one at n f times that, so the estimate is
/// f (d + 2 floor) + floor: near the floor the rate is partly the noise's, which no extrapolation shrinks. Only where
/// the n/2 solve was in the asymptotic range (dn2 <= extrapolation_max_screen: an unresolved n/2 says nothing of the
/// rate) and d is above the floor; else estimate_from_change. Measured on the 70 + 70 audit cases of docs/method.md §6
/// (round 18; N = 128 and 256 against Chebyshev N = 2048 and the own scheme at N = 512): the change from 7n/8 at N =
/// 128 is 20 ... 300 times the error where the error fell 1e3 ... 1e5 from n/2 to 7n/8 (kl/mu >= 1e4: 3e-11 against
/// 1e-13 ... 1e-12), and 3 d had been more than 100x the error in 24 flat and 17 parabolic cases.
inline constexpr double extrapolation_margin = 10.0, extrapolation_least = 0.3, extrapolation_max_screen = 1e-4;
inline double extrapolated_estimate(const CoarseLevel& level, double d, double dn2, double floor) {
    const double plain = estimate_from_change(level, d, floor);
    if (!(d > floor) || !(dn2 > 0.0 && dn2 <= extrapolation_max_screen) || !std::isfinite(plain)) return plain;
    const double f = std::clamp(extrapolation_margin * std::cbrt(d / dn2), extrapolation_least, level.safety);
    return std::max(floor, std::min(plain, f * (d + 2.0 * floor) + floor));
}

/// The finer levels of a geometric scheme (the spectral variant with automatic or sine-mapped nodes) at n >= 16.
inline std::vector<CoarseLevel> geometric_levels(int n) {
    if (n < two_level_max_n) return {{7 * n / 8, 3.0}, {3 * n / 4, 2.0}};
    if (n < tight_level_min_n) return {{3 * n / 4, 2.0}};
    return {{7 * n / 8, 3.0}};
}

/// At most this the estimate is within issue 13's 100 max(error, 1e-14) whatever the error: no finer levels needed.
inline constexpr double tight_enough = 1e-12;
/// Under --tol the levels are solved only where the screen is within this factor of the tolerance: a doubling far
/// from its target needs no tight estimate (flat eps = 0.25, mu = 0.1, kl = 1e3, --tol 1e-12: screen 3.6e-5 at
/// n = 64). The screen exceeded the levels' estimate 3 d(7n/8) by more than 1e7 in 1 of 590 screened cases at
/// n = 128 (both grids of docs/method.md §6; at most 1.2e7): there the doubling may go one n further than needed.
inline constexpr double tolerance_refine_factor = 1e7;
/// refine_below for a plain solve: every quantity may refine.
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// The estimates of K quantities at n: first a screen, the change from n/2 (honest on both measured grids at n = 32 …
/// 256, and cheap: under --tol it is the previous doubling's solution); where it is at its floor or at most
/// tight_enough it is the estimate (sweeps in the middle of the box converge by n = 32: their n = 64 solves then
/// cost 1.5 solves, not 2.6), else for the geometric schemes the lesser of it and the levels' estimate.
/// changes_at(m): the K changes between n and a solve at m (1 for a failed solve). refine_below: the levels only where
/// some quantity's screen lies between tight_enough and its bound (--tol: far above the tolerance a tighter estimate
/// would not stop the doubling; 0 for a quantity the tolerance does not judge).
template <std::size_t K, class ChangesAt>
std::array<double, K> screened_estimates(int n, bool geometric, int min_n, const std::array<double, K>& floors,
                                         const ChangesAt& changes_at, const std::array<double, K>& refine_below) {
    const CoarseLevel screen{std::max(n / 2, min_n), 1.0};
    std::array<double, K> e{}, d = changes_at(screen.n);
    bool refine = false;
    for (std::size_t q = 0; q < K; ++q) {
        e[q] = estimate_from_change(screen, d[q], floors[q]);
        refine = refine || (e[q] > std::max(floors[q], tight_enough) && !(e[q] > refine_below[q]));  // one in between
    }
    if (!geometric || !refine || n < 16) return e;
    std::array<double, K> levels = floors;
    const std::array<double, K> screen_changes = d;
    for (const CoarseLevel& level : geometric_levels(n)) {
        d = changes_at(level.n);
        const bool tight = n >= tight_level_min_n && level.n == 7 * n / 8;  // with the screen at n/2
        for (std::size_t q = 0; q < K; ++q)
            levels[q] = std::max(levels[q], tight ? extrapolated_estimate(level, d[q], screen_changes[q], floors[q])
                                                  : estimate_from_change(level, d[q], floors[q]));
    }
    for (std::size_t q = 0; q < K; ++q) e[q] = std::min(e[q], levels[q]);
    return e;
}

}  // namespace punchkit::detail
