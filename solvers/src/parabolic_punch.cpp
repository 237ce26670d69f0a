#include "punchkit/parabolic_punch.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "punchkit/errors.hpp"
#include "punchkit/supported_range.hpp"
#include "solvers/src/doubling.hpp"
#include "solvers/src/estimate_levels.hpp"
#include "solvers/src/parabolic_schemes.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/collocation_matrix.hpp"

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
// LU changes).
double estimate_floor(const ParabolicPunchSolution& s) {
    const double kl_floor = std::string_view(s.scheme) == "sine-mapped" ? 5e-17 * (1.0 + s.parameters.total_kl()) : 0.0;
    const double g_floor =
        std::isnan(s.g) ? 0.0 : 1e-14 * std::fabs(std::log(2.0 * s.parameters.eps)) / (M_PI * s.a * std::fabs(s.g));
    return std::max({parabolic_rounding_floor, kl_floor, g_floor});
}

// half: a solution at n/2 with the same options, if the caller has one (the doubling's previous n); it is the coarse
// solve of the estimate where that is n/2 (the same numbers as solving n/2 again: solve_once is a function of its
// arguments).
ParabolicPunchSolution solve_with_estimate(const KernelTable& kernel, const ParabolicPunchOptions& opt,
                                           const ParabolicPunchSolution* half) {
    if (opt.n < 2 || opt.n > ParabolicPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(ParabolicPunchOptions::max_n) + "]");
    require_solvable(kernel.parameters());
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ParabolicPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.indentation, opt.nodes);
    s.error_estimate = std::nan("");
    const int min_n = parabolic_uses_sine_map(opt.variant, kernel.parameters(), opt.nodes, opt.n) ? 3 : 2;
    // The coarse solves: estimate_levels.hpp, as for the flat punch. Here the change from n/2 overstated the error at
    // n = 128 by more than 100x in 59 of 130 map cases (up to 4e6x), the change from 3n/4 in 45 of 133; three times
    // the change from 7n/8 (measured over 290 cases, kappa 1 ... 3, kl 10 ... 1e4, n = 32 ... 256: below the error
    // twice, by 1.1x, at n = 64; more than 100x above it in 2 of 133 at n = 128; docs/method.md §6).
    const bool mapped = s.Phi_series.basis == Series::Basis::mapped_chebyshev;
    const bool geometric = opt.variant == Variant::spectral && (mapped || opt.nodes == Nodes::automatic);
    const std::vector<detail::CoarseLevel> levels = detail::estimate_levels(opt.n, geometric, min_n);
    if (!opt.error_estimate || opt.n < 4 || levels.front().n >= opt.n) return s;  // the largest level first
    auto change = [&s, &opt](const ParabolicPunchSolution& h) {
        // gamma and e vanish for a symmetric contact (kl = 0): relative to max(|value|, 1e-3 a) there.
        auto rel = [floor = 1e-3 * std::fabs(s.a)](double a, double b, bool zero_possible = false) {
            return std::fabs(a - b) / std::max({std::fabs(a), zero_possible ? floor : 0.0, 1e-300});
        };
        return std::max({rel(s.a, h.a), rel(s.gamma, h.gamma, true), rel(s.e, h.e, true),
                         opt.indentation ? rel(s.g, h.g) : 0.0});
    };
    const double floor = estimate_floor(s);
    double estimate = floor;  // estimate_levels.hpp: from 7n/8 (the spectral schemes) or n/2
    for (const detail::CoarseLevel& level : levels) {
        double d = 1.0;  // a failed coarse solve (non-positive force: its n far too small): the case is unresolved
        try {
            d = change(half && half->n == level.n ? *half : solve_once(kernel, level.n, opt.variant, opt.indentation, opt.nodes));
        } catch (const NumericalFailure&) {
        }
        estimate = std::max(estimate, detail::estimate_from_change(level, d, floor));
    }
    s.error_estimate = estimate;
    return s;
}
}  // namespace

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& opt) {
    return solve_with_estimate(kernel, opt, nullptr);
}

ParabolicPunchSolution solve_parabolic_punch_to_tolerance(const KernelTable& kernel, double tolerance,
                                                          ParabolicPunchOptions o, int max_n) {
    std::optional<ParabolicPunchSolution> previous;  // n/2 of the next doubling: its estimate's coarse solve
    return detail::solve_doubling_n(
        o, tolerance, max_n,
        [&](const ParabolicPunchOptions& opt) {
            ParabolicPunchSolution s = solve_with_estimate(kernel, opt, previous ? &*previous : nullptr);
            previous = s;
            return s;
        },
        [](const ParabolicPunchSolution& s) { return s.error_estimate; },
        estimate_floor);
}

}  // namespace punchkit
