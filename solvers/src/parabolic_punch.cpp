#include "punchkit/parabolic_punch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <string>
#include <string_view>

#include "punchkit/errors.hpp"
#include "punchkit/supported_range.hpp"
#include "solvers/src/doubling.hpp"
#include "solvers/src/estimate_levels.hpp"
#include "solvers/src/parabolic_schemes.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/extended_parabolic_system.hpp"
#include "spectral/assembly/parabolic_system.hpp"

namespace punchkit {

double ParabolicPunchSolution::pressure(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    return std::fabs(x) == 1.0 ? 0.0 : Phi_series(x) / std::sqrt(1.0 - x * x);
}

void set_paper_normalization(ParabolicPunchSolution& s) {
    const double r = std::sqrt(s.P_hat);
    s.a = 1.0 / r;
    s.gamma = s.rho_gamma / r;
    s.e = s.e_over_a / r;
    s.g = s.rho_g0 / r;
}

namespace {

ParabolicPunchSolution solve_once(const KernelTable& kernel, int n, Variant variant, bool indentation, Nodes nodes) {
    const LayerParameters& p = kernel.parameters();
    if (parabolic_uses_sine_map(variant, p, nodes, n)) {
        try {
            return solve_parabolic_mapped(kernel, n, indentation);
        } catch (const NumericalFailure&) {  // automatic nodes: an n far too small for the layer can give a
            if (nodes == Nodes::sine_mapped) throw;  // non-positive force; then Chebyshev nodes
        }
    }
    return solve_parabolic_orthogonal(kernel, n, variant, indentation);
}

// The least estimate of a solution: the rounding of a, gamma, e (parabolic_rounding_floor; on sine-mapped nodes also of
// the kl-sized kernel, 5e-17 (1 + kl): measured up to 2.5e-13 at kl = 1e4, N = 128), and g's. g0 = (P ln(2 eps) +
// pi/4 + int int phi F_reg)/pi cancels terms of size P |ln(2 eps)| into pi rho g0 (thin layers, large P): relative to
// g, a rounding of u |ln(2 eps)|/(pi a g), u = 1e-14 (measured: up to 3.5e-15; at eps = 0.01, kappa = 1, kl = 10,
// g wanders by 9e-10 with rounding alone: one value from n = 224 to 504, another from 512 to 1024, where the dense
// LU changes). Most of that was the moment's own sums in double (q = 16/eps terms of size |ln eps| each): in extended
// precision (parabolic_force_kernel_moment, round 22) the largest change of g under kl moved by 1 ... 3 ulps and over
// n = 256 ... 512 fell 3-1000x where the cancellation dominates (kappa 1.2, eps 0.01, mu 1e4, kl 1e3: 4.1e-13 ->
// 1.1e-16; kappa 1.8, eps 0.01, mu 100, kl 10: 1.4e-13 -> 6.8e-14; kappa 1, eps 0.01, mu 100, kl 10: 1.2e-9 ->
// 1.1e-10), at most 2.1e-16 |ln(2 eps)|/(pi a g) beside the values' floor. On 141 cases (kappa 1 ... 3, eps 0.01 ...
// 0.05, mu 1 ... 1e5, kl 0 ... 300, orthogonal-polynomial method) that change is at most 0.2 of max(values' floor,
// 2e-15 |ln(2 eps)|/(pi a g)), on 96 more at eps 0.08 ... 0.18 (kappa 1 ... 3) at most 0.52. Hence u = 2e-15 where
// the moment is extended (force_kernel_moment_is_extended: thin layers, mu >= 1); the mapped scheme (g from its own
// rows), the windowed split, the paper variant and thicker layers keep 1e-14.
struct EstimateFloors {
    double values;    // a (and the least of gamma and e)
    double gamma, e;  // at least values (0 for an elastic layer's exact zeros, folded_floors)
    double g;         // g (0 when g is not computed)
};
// Slow motion on sine-mapped nodes (a term with mu < 1) adds slow_motion_noise/min(eps, 1) (times (0.03/mu)^2 above
// mu = 0.03): the rounding noise of the derivative rows, which the changes over n do not see (a function of the input's
// bits and of n, not falling with n). Measured, kappa = 1.8, as the largest deviation of a, gamma, e (the estimate's
// measures) from their median over n = 256, 320, 384, 448, 512: kl = 1e3, eps = 0.01: 2.1e-12, 4.5e-12, 3.2e-13 at
// mu = 0.01, 0.0316, 0.1; eps = 0.0316: 6.6e-13, 1.95e-12, 7.6e-14; eps = 0.1: 2.4e-13, 3.7e-13, 4.6e-14; kl = 10 (mu =
// 0.0316) and 1e4 (mu = 0.1, 0.316) at most 4.6e-13; and as the spread over kl moved by 1 ... 3 ulps (7 solves, n =
// 256): at most 5.1e-13 (eps = 0.01), 4.4e-14 (eps = 0.25), 1.4e-14 (eps = 1), 1.2e-12 at n = 128 (eps = 0.01,
// mu = 0.0316). So 1.5e-13 covers each with a margin of 2.2 or more (with parabolic_rounding_floor; tests
// ParabolicPunch.EstimateCoversTheNoiseOfLastBitChangesInSlowMotion, ThinSlowCornerEstimateCoversTheScatterOverN).
// Until the rows took dF/dw by its terms (KernelTable::dFdw_pairs) and one rounding of kl/mu, the noise was (3 ...
// 8.4)e-16/(min(eps, 1) mu^2), up to 4.3e-10:
// a spectrum with a separable term (mu_i >= 1) beside its windowed ones still takes that route, and that floor,
// mixed_slow_motion_noise/(min(eps, 1) mu^2).
// Not measured: kl below 10, retardation spectra (they take their smallest mu: conservative for a weak fast term),
// forced Chebyshev nodes below mu = 1/32, the paper variant (no floor: its estimates are algebraic, far above).
// The windowed split on Chebyshev nodes (automatic only above n = 512 with mu < 1, or forced) has its own noise,
// 6e-15/(min(eps, 1) mu): spreads (7 solves, kl = 10 and 100 moved by 1 ... 3 ulps) 2.1e-12, 8.8e-13, 8.1e-13,
// 4.8e-13 at eps = 0.01, mu = 0.1, 0.2, 0.316, 0.5 (kl = 10; its estimates 3.9e-13 ... 4.9e-13), 3.4e-12 at mu = 0.1,
// kl = 100, 5.4e-13 at eps = 0.0316, mu = 0.1, 1.5e-13 at eps = 0.1: (1.3 ... 3.4)e-15 times 1/(min(eps, 1) mu); the
// same after the rows' change (2.5e-12 at eps = 0.01, mu = 0.1): the cancellation between the window's exact log part and
// its remainder, both of size (kl/mu) mu |ln mu|.
constexpr double slow_motion_noise = 1.5e-13, mixed_slow_motion_noise = 1.5e-15, windowed_chebyshev_noise = 6e-15;
// Thin layers (detail::kernel_cancellation_rounding with P = P_hat = 1/a^2): measured as the flat punch's floor, the
// largest change of a, gamma, e (gamma and e relative to max(|v|, 1e-3 a)) under last-bit changes of eps, N = 256:
// kappa = 1, eps = 0.0101: elastic 1.4e-10 (gamma, which vanishes there: 5e-16 absolute), mu = 10, kl = 100 2.5e-10,
// mu = 0.05, kl = 100 6e-11; eps = 0.0311 1.5e-11; kappa = 1.8, eps = 0.0101 2.9e-13 (estimates without g before:
// 3e-13 but for mu = 0.05, 1.4e-10): at most 5.5 times the scale (gamma at eps = 0.0311), 1.8 where kl > 0.
constexpr double thin_layer_rounding_safety = 12.0;
// gamma and e carry that rounding as a does, in absolute terms (the cancellation moves the whole solution), so relative
// to max(|v|, 1e-3 a), the estimate's measure, it is a/|v| times larger: 42 at gamma/a = 0.024. Measured (round 19) as
// the largest deviation from the median over n = 256, 320, 384, 448, 512, in units of a times the scale: gamma up to
// 1.2, e up to 0.18 (a up to 0.52), on 63 cases (kappa 1 ... 1.8, eps 0.01 ... 0.3, mu 0.01 ... 10, kl 100 ... 1e4); and
// Chebyshev nodes (n = 2048, 4096, an independent discretization) put gamma above the sine-mapped n = 512 by up to 2.7
// of it (43 of 44 above) and e below by up to 1.4 (22 cases, kappa 1 ... 1.8, eps 0.02 ... 1, mu 0.03 ... 0.3, kl 10
// ... 1e3). With the values' floor alone gamma's deviation was above the estimate in 12 of the 63 (up to 4.1x: kappa 1,
// eps 0.02, mu 0.05, kl 1e3), and so was the schemes' disagreement in all 9 of the 22 at mu = 0.05 (gamma/a = 0.024).
// This safety for slow motion (mu < 1, where it was measured), with a/|v| at most 100 (gamma/a = 0.005 at mu = 0.01:
// 0.08 of the scale; not measured below kl = 100, where gamma/a falls further and the cap binds); mu >= 1 and the
// elastic layer below.
constexpr double thin_layer_gamma_e_safety = 4.0;
// With every mu_i >= 1 (and the elastic layer) the same absolute rounding (round 22, 132 cases: kappa 1 ... 3, eps 0.01
// ... 0.2, mu 1 ... 1e4, kl 0 ... 200, the orthogonal-polynomial method, the largest change of gamma and e under eps or
// kl moved by 1 ... 3 ulps and over n = 256 ... 512): where gamma or e is small against a (the elastic layer's gamma
// and e vanish by symmetry: the reference is exact) it reached 17 (gamma, kappa 1, eps 0.05 ... 0.2) ... 25 (kappa
// 1.2, eps 0.2) times the scale, above the values' 12 (kappa 1, eps 0.05, n = 384: gamma 8.3e-12 against the
// estimate 8.1e-12; eps 0.08: a change of 3.1e-12 against 2.1e-12); where it is not, at most 0.39 a/|v| times it.
// Hence 1.5 a/max(|v|, 3e-2 a) times the scale: the worst change at 0.51 of it.
constexpr double gamma_e_safety = 1.5, gamma_e_least_fraction = 3e-2;
// Round 23: on the orthogonal-polynomial method with every mu_i >= 1 (one term, or elastic) on thin layers, where g0's
// kernel sum folds P ln(2 eps) into its extended sums (parabolic_indentation_kernel_sum) and an elastic layer's gamma
// and e are exact zeros (the contact is symmetric), each quantity has its own floor. Measured (274 cases on this
// scheme: kappa 1, 1.2, 1.8, 3; eps 0.0101 ... 0.19; mu 1 ... 1e4; kl 0, 0.01 ... 1e4) as the largest change under eps
// and kl moved by 1 ... 3 ulps (n = 256) and the largest deviation over n = 320 ... 512, in units of the kernel-
// cancellation scale r (kernel_cancellation_rounding):
//  - a: at most 0.37 r (12 r before, which the elastic layer's gamma had set): a >= 1.0 r;
//  - gamma and e, absolute: at most (3.1 |v| + 0.035 a) r (the part ~a leaks from the symmetric part: 0.03 a r at
//    kl = 0.01): relative to max(|v|, 1e-3 a), r (4.5 |v| + 0.05 a)/max(|v|, 1e-3 a); 0 on an elastic layer (exact);
//  - g: a viscous rounding growing with kl: at most 3.4 u (1 + |ln eps|) P_hat kl/sqrt(1 + 3 mu) at kappa = 1 (eps 0.15,
//    mu 10, kl 1e3: 8.2e-13), 1.1 at kappa = 1.2, 0.6 at 1.8 and 3 (u = 2^-52; the previous floors were below it in 9
//    cases, by up to 3.4x, all at kappa = 1, kl >= 100: eps 0.19, mu 1e3, kl 1e4: 1.2e-12 against 3.3e-13), hence 5
//    times it below kappa = 1.2 and 1.5 times from there; and the folded sum's own, at most 1.1e-16 |ln(2 eps)|/(pi a g)
//    (elastic layers), hence 3e-16 of it.
constexpr double folded_a_safety = 1.0;
constexpr double folded_g_viscous_near_incompressible = 5.0, folded_g_viscous = 1.5, folded_g_kappa_split = 1.2,
                 folded_g_unit = 3e-16;
// Round 25: those gamma and e coefficients were set near kappa = 1; from kappa = 1.2 they are pessimistic where they
// bind (thin layers, kappa 1.8, eps 0.01, mu 100, kl 10: e changed by 0.15 r against a floor of 12 r, so --tol 1e-12
// stopped at exit 4). Measured again (the same measure, 450 cases: kappa 1 ... 3; eps 0.0101 ... 0.19; mu 1 ... 1e6;
// kl 0.01 ... 1e4, kl/mu <= 300; 110 of them random in kappa 1.2 ... 3, eps 0.0101 ... 0.06, mu 3 ... 1e6) against
// |change| <= r (alpha |v| + beta a) + c u a: below kappa = 1.2 the coefficients above stay (gamma up to 3.2 |v| r, a
// leak ~a up to 0.018 a r); from kappa = 1.2 e changed by at most 1.05 |e| r, gamma by 2.6 |gamma| r at mu = 1 but at
// most 0.77 |gamma| r from mu = 10, and the leak ~a is mostly the outputs' own rounding (up to 5.6 u a, kappa 1.2, eps
// 0.036; at most 0.001 a r at eps 0.0101): hence alpha_gamma 4.5 below mu = 10 and 1.2 from there, alpha_e 1.5, beta
// 0.005 and c = 8 (the worst change from kappa = 1.2 at 0.61 of that floor, at kappa 1 at 0.67 of its own).
struct FoldedGammaEFloor {
    double gamma_relative, e_relative, absolute, output_units;
};
FoldedGammaEFloor folded_gamma_e_floor(const LayerParameters& p) {
    if (p.kappa < folded_g_kappa_split) return {4.5, 4.5, 0.05, 0.0};
    return {p.mu < 10.0 ? 4.5 : 1.2, 1.5, 0.005, 8.0};
}
bool has_folded_floors(const ParabolicPunchSolution& s) {
    const std::string_view scheme = s.scheme;
    return (scheme == "separable" || scheme == "elastic") && indentation_kernel_sum_is_folded(s.parameters, s.variant);
}
EstimateFloors folded_floors(const ParabolicPunchSolution& s) {
    const LayerParameters& p = s.parameters;
    const double rounding = detail::kernel_cancellation_rounding(p, 1.0, s.P_hat), a = std::fabs(s.a);
    const double values = std::max({parabolic_rounding_floor, s.error_floor, folded_a_safety * rounding});
    const FoldedGammaEFloor c = folded_gamma_e_floor(p);
    auto relative_to = [&](double v, double alpha) {
        if (!p.viscous()) return 0.0;  // exact zeros
        const double m = std::max(std::fabs(v), 1e-3 * a);
        const double absolute = rounding * (alpha * std::fabs(v) + c.absolute * a) + c.output_units * std::numeric_limits<double>::epsilon() * a;
        return std::max(values, absolute / m);
    };
    EstimateFloors f{values, relative_to(s.gamma, c.gamma_relative), relative_to(s.e, c.e_relative), 0.0};
    if (std::isnan(s.g)) return f;
    const double scale = M_PI * std::fabs(s.a * s.g);
    const double safety = p.kappa < folded_g_kappa_split ? folded_g_viscous_near_incompressible : folded_g_viscous;
    const double viscous = p.viscous() ? safety * std::numeric_limits<double>::epsilon() * (1.0 + std::fabs(std::log(p.eps))) *
                                             s.P_hat * p.kl / std::sqrt(1.0 + 3.0 * p.mu)
                                       : 0.0;
    f.g = std::max({values, viscous,
                    scale > 0.0 ? folded_g_unit * std::fabs(std::log(2.0 * p.eps)) / scale : std::numeric_limits<double>::infinity()});
    return f;
}
// Round 25: thin layers (mu >= 1 or elastic) in long double (extended_parabolic_system.hpp: M, the LU, (M phi)_0 and g's
// kernel sum). The same measure as round 23's (the largest change under eps and kl moved by 1 ... 3 ulps at n = 256 and
// over n = 320 ... 512; 220 cases: kappa 1, 1.2, 1.8, 3; eps 0.0101 ... 0.19; mu 1 ... 1e4; kl 0, 0.01 ... 1e4, kl/mu
// <= 300), in units of the scale r with long double's unit (r = 4.2e-14 at kappa 1, eps 0.0101, elastic, where
// double's gave 8.7e-11): a at most 6.2e-15, e 7.2e-14, g 7.3e-14 (elastic; double: 3.9e-12), gamma 6.3e-14 where
// |gamma| > 1e-3 a (at mu 10, kl 100 5.1e-14, double 2.5e-10) and up to 3.7e-13 of 1e-3 a below (kl 0.01: 3.7e-16 a),
// at eps >= 0.05 the outputs' own rounding (~1e-15). In units of r: a at most 0.04 r; gamma and e at most (0.7 |v| +
// 0.009 a) r absolute (the part ~a at kl = 0.01); g at most 1.7 r. Hence a >= r, gamma and e r (alpha |v| + 0.02 a)/
// max(|v|, 1e-3 a) with round 23's alpha (4.5 for gamma, 1.5 for e), g >= 2 r, all at least parabolic_rounding_floor
// (the worst change at 0.39 of its floor: gamma at kappa 1, eps 0.0101, mu 1, kl 0.01).
constexpr double extended_a_safety = 1.0, extended_gamma_relative = 4.5, extended_e_relative = 1.5,
                 extended_gamma_e_absolute = 0.02, extended_g_safety = 2.0;
bool has_extended_floors(const ParabolicPunchSolution& s) {
    const std::string_view scheme = s.scheme;
    return (scheme == "separable" || scheme == "elastic") && parabolic_system_is_extended(s.parameters, s.variant, s.n);
}
EstimateFloors extended_floors(const ParabolicPunchSolution& s) {
    const LayerParameters& p = s.parameters;
    const double r = detail::kernel_cancellation_rounding(p, 1.0, s.P_hat, std::numeric_limits<long double>::epsilon());
    const double a = std::fabs(s.a), values = std::max({parabolic_rounding_floor, s.error_floor, extended_a_safety * r});
    auto relative_to = [&](double v, double alpha) {
        if (!p.viscous()) return 0.0;  // exact zeros
        return std::max(values, r * (alpha * std::fabs(v) + extended_gamma_e_absolute * a) / std::max(std::fabs(v), 1e-3 * a));
    };
    return {values, relative_to(s.gamma, extended_gamma_relative), relative_to(s.e, extended_e_relative),
            std::isnan(s.g) ? 0.0 : std::max(values, extended_g_safety * r)};
}
EstimateFloors estimate_floors(const ParabolicPunchSolution& s) {
    if (has_extended_floors(s)) return extended_floors(s);
    if (has_folded_floors(s)) return folded_floors(s);
    const std::string_view scheme = s.scheme;
    const bool mapped = scheme == "sine-mapped", windowed = scheme.find("windowed") != std::string_view::npos;
    const double mu = s.parameters.smallest_mu(), eps = std::min(s.parameters.eps, 1.0);
    const double slow = mu >= 1.0 ? 0.0
                        : mapped  ? (every_term_windowed(s.parameters) ? slow_motion_noise / eps * std::min(1.0, 9e-4 / (mu * mu))
                                                                       : mixed_slow_motion_noise / (eps * mu * mu))
                        : windowed ? windowed_chebyshev_noise / (eps * mu)
                                   : 0.0;
    const double kl_floor = std::max(mapped ? 5e-17 * (1.0 + s.parameters.total_kl()) : 0.0, slow);
    const double rounding = detail::kernel_cancellation_rounding(s.parameters, 1.0, s.P_hat), thin = thin_layer_rounding_safety * rounding;
    const double values = std::max({parabolic_rounding_floor, kl_floor, s.error_floor, thin}), log_2eps = std::fabs(std::log(2.0 * s.parameters.eps));
    const double thin_absolute = (mu < 1.0 ? thin_layer_gamma_e_safety : gamma_e_safety) * rounding * std::fabs(s.a);
    const double least = (mu < 1.0 ? 1e-2 : gamma_e_least_fraction) * std::fabs(s.a);
    auto relative_to = [&](double v) { return std::max(values, thin_absolute / std::max(std::fabs(v), least)); };
    EstimateFloors f{values, relative_to(s.gamma), relative_to(s.e), 0.0};
    if (std::isnan(s.g)) return f;
    const double scale = M_PI * std::fabs(s.a * s.g);  // g = 0: no relative accuracy at all
    const bool extended = (scheme == "separable" || scheme == "elastic") && force_kernel_moment_is_extended(s.parameters);
    const double u = extended ? 2e-15 : 1e-14;
    f.g = std::max(values, scale > 0.0 ? u * log_2eps / scale : std::numeric_limits<double>::infinity());
    return f;
}
double estimate_floor(const ParabolicPunchSolution& s) {
    const EstimateFloors f = estimate_floors(s);
    return std::max({f.values, f.gamma, f.e, f.g});
}

// half: a solution at n/2 with the same options, if the caller has one (the doubling's previous n); it is the coarse
// solve of the estimate where that is n/2 (the same numbers as solving n/2 again: solve_once is a function of its
// arguments). refine_below: screened_estimates' bounds, for a, gamma, e (together) and g.
ParabolicPunchSolution solve_with_estimate(const KernelTable& kernel, const ParabolicPunchOptions& opt,
                                           const ParabolicPunchSolution* half,
                                           const std::array<double, 2>& refine_below = {detail::unbounded, detail::unbounded}) {
    if (opt.n < 2 || opt.n > ParabolicPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(ParabolicPunchOptions::max_n) + "]");
    require_solvable(kernel.parameters());
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ParabolicPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.indentation, opt.nodes);
    s.error_estimate = std::nan("");
    const bool mapped_coarse = parabolic_uses_sine_map(opt.variant, kernel.parameters(), opt.nodes, opt.n) ||
                               parabolic_uses_sine_map(opt.variant, kernel.parameters(), opt.nodes, opt.n / 2);
    const int min_n = mapped_coarse ? 3 : 2;  // the sine-mapped grid needs 3 nodes
    // The coarse solves: estimate_levels.hpp, as for the flat punch. The change from n/2 overstated the error at
    // n = 128 by more than 100x in 59 of 130 map cases (up to 4e6x), from 3n/4 in 45 of 133; three times the change
    // from 7n/8 in 2 (measured over 290 cases, kappa 1 ... 3, kl 10 ... 1e4, n = 32 ... 256; docs/method.md §6).
    const bool mapped = s.Phi_series.basis == Series::Basis::mapped_chebyshev;
    const bool geometric = opt.variant == Variant::spectral && (mapped || opt.nodes == Nodes::automatic);
    if (!opt.error_estimate || opt.n < 4 || std::max(opt.n / 2, min_n) >= opt.n) return s;
    // gamma and e vanish for a symmetric contact (kl = 0): relative to max(|value|, 1e-3 a) there.
    auto rel = [floor = 1e-3 * std::fabs(s.a)](double a, double b, bool zero_possible = false) {
        return std::fabs(a - b) / std::max({std::fabs(a), zero_possible ? floor : 0.0, 1e-300});
    };
    // a, gamma, e, g apart: each its own rate where the tight level extrapolates (estimate_levels.hpp; one maximum of
    // a, gamma, e could take its n/2 change from one and its 7n/8 change from another), a, gamma, e against the
    // values' floor, g against its own.
    auto changes_at = [&](int m) {
        try {
            const ParabolicPunchSolution h =
                half && half->n == m ? *half : solve_once(kernel, m, opt.variant, opt.indentation, opt.nodes);
            return std::array<double, 4>{rel(s.a, h.a), rel(s.gamma, h.gamma, true), rel(s.e, h.e, true),
                                         opt.indentation ? rel(s.g, h.g) : 0.0};
        } catch (const NumericalFailure&) {  // non-positive force: the coarse n far too small, the case unresolved
            return std::array<double, 4>{1.0, 1.0, 1.0, 1.0};
        }
    };
    const EstimateFloors floor = estimate_floors(s);
    if (std::isinf(floor.values)) {  // no bound (the solver's error_floor): no coarse solve can give one
        s.error_estimate = floor.values;
        return s;
    }
    const std::array<double, 4> estimate = detail::screened_estimates<4>(
        opt.n, geometric, min_n, {floor.values, floor.gamma, floor.e, floor.g}, changes_at,
        {refine_below[0], refine_below[0], refine_below[0], refine_below[1]});
    s.error_estimate = *std::max_element(estimate.begin(), estimate.end());  // each at least its floor: together estimate_floor(s)
    return s;
}
}  // namespace

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& opt) {
    return solve_with_estimate(kernel, opt, nullptr);
}

ParabolicPunchSolution solve_parabolic_punch_to_tolerance(const KernelTable& kernel, double tolerance,
                                                          ParabolicPunchOptions o, int max_n) {
    return detail::solve_doubling_n_reusing_previous(
        o, tolerance, max_n,
        [&](const ParabolicPunchOptions& opt, const ParabolicPunchSolution* previous) {
            const double bound = detail::tolerance_refine_factor * tolerance;
            return solve_with_estimate(kernel, opt, previous, {bound, bound});
        },
        [](const ParabolicPunchSolution& s) { return s.error_estimate; },
        [&](const ParabolicPunchSolution& s) {  // or the floor of the scheme 2n takes, if lower: it may reach the tolerance
            if (o.nodes != Nodes::automatic) return estimate_floor(s);  // forced nodes: 2n may not take them (throws)
            const LayerParameters& p = kernel.parameters();
            const char* next_scheme = parabolic_uses_sine_map(o.variant, p, o.nodes, 2 * s.n)
                                          ? "sine-mapped"
                                          : singular_scheme(o.variant, p, 1.0, Nodes::chebyshev);
            if (std::string_view(next_scheme) == s.scheme) return estimate_floor(s);
            ParabolicPunchSolution next = s;
            next.scheme = next_scheme;  // the windowed split's own floor: unbounded where its grid misses the wake
            next.error_floor = std::string_view(next_scheme).find("windowed") != std::string_view::npos &&
                                       !windowed_system_resolves_wake(p, 2 * s.n)
                                   ? std::numeric_limits<double>::infinity()
                                   : 0.0;
            return std::min(estimate_floor(s), estimate_floor(next));
        });
}

}  // namespace punchkit
