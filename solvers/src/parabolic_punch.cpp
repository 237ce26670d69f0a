#include "punchkit/parabolic_punch.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "punchkit/errors.hpp"
#include "punchkit/supported_range.hpp"
#include "solvers/src/doubling.hpp"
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

// The sine-mapped estimate's floor: the rounding of the solution, and of the kl-sized kernel, 5e-17 (1 + kl) (measured:
// up to 2.5e-13 at kl = 1e4, N = 128, 9.5e-14 at N = 192).
double mapped_estimate_floor(const LayerParameters& p) { return std::max(5e-17 * (1.0 + p.total_kl()), parabolic_rounding_floor); }

// half: a solution at n/2 with the same options, if the caller has one (the doubling's previous n); it is the coarse
// solve of the estimate (the same numbers as solving n/2 again: solve_once is a function of its arguments).
ParabolicPunchSolution solve_with_estimate(const KernelTable& kernel, const ParabolicPunchOptions& opt,
                                           const ParabolicPunchSolution* half) {
    if (opt.n < 2 || opt.n > ParabolicPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(ParabolicPunchOptions::max_n) + "]");
    require_solvable(kernel.parameters());
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ParabolicPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.indentation, opt.nodes);
    s.error_estimate = std::nan("");
    const int min_n = parabolic_uses_sine_map(opt.variant, kernel.parameters(), opt.nodes, opt.n) ? 3 : 2;
    const int coarse = std::max(opt.n / 2, min_n);  // the sine-mapped grid needs 3 nodes
    if (opt.error_estimate && opt.n >= 4 && coarse < opt.n) {
        auto change = [&s, &opt](const ParabolicPunchSolution& h) {
            // gamma and e vanish for a symmetric contact (kl = 0): relative to max(|value|, 1e-3 a) there.
            auto rel = [floor = 1e-3 * std::fabs(s.a)](double a, double b, bool zero_possible = false) {
                return std::fabs(a - b) / std::max({std::fabs(a), zero_possible ? floor : 0.0, 1e-300});
            };
            return std::max({rel(s.a, h.a), rel(s.gamma, h.gamma, true), rel(s.e, h.e, true),
                             opt.indentation ? rel(s.g, h.g) : 0.0});
        };
        // A coarse solve that fails (non-positive force: n/2 far too small) means the case is unresolved.
        auto change_at = [&](int m) {
            if (half && half->n == m) return change(*half);
            try {
                return change(solve_once(kernel, m, opt.variant, opt.indentation, opt.nodes));
            } catch (const NumericalFailure&) {
                return 1.0;
            }
        };
        // Never below the rounding of the solution (parabolic_rounding_floor): equal digits at n and n/2 do not make
        // it exact (errors at rounding level up to 2.9e-13 on the accuracy map, where one unit of double precision was
        // the floor and the estimate fell below the error in 37 of 135 cases).
        const double d_half = std::max(change_at(coarse), parabolic_rounding_floor);
        s.error_estimate = d_half;
        if (s.Phi_series.basis == Series::Basis::mapped_chebyshev && opt.n >= 16) {
            // The mapped scheme converges so fast that the change from n/2 (the error at n/2) overstates the
            // error at n by orders of magnitude. With the change from 3n/4, geometric convergence gives
            // e(n) ~ d(3n/4)^2 / d(n/2); the rate still grows with n (kl/mu = 3e3: x2500 from 64 to 96, x600
            // from 96 to 128), hence a factor 10, and a rounding floor 5e-17 (1 + kl) (measured: up to 2.5e-13 at
            // kl = 1e4, N = 128, 9.5e-14 at N = 192). Used only while the changes decrease, and only with every
            // term separable: in slow motion (windowed terms) the convergence can stall between the levels (eps =
            // 0.25, mu = 0.1, kl = 1e3: errors 1.4e-7, 1.3e-8, 1.1e-8, 2.9e-10 at n = 48, 64, 72, 80, where the
            // extrapolation gave 1.6e-9, 4.6e-10, 5.3e-12): there the change from 3n/4 itself.
            const double d_tq = change_at(3 * opt.n / 4);
            const double floor = mapped_estimate_floor(kernel.parameters());
            const bool regular = !has_windowed_term(kernel.parameters());
            const double extrapolated = regular ? 10.0 * d_tq * d_tq / d_half : d_tq;
            s.error_estimate = d_tq < d_half ? std::max(extrapolated, floor) : std::max(d_tq, d_half);
        }
    }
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
        [floor = mapped_estimate_floor(kernel.parameters())](const ParabolicPunchSolution& s) {
            return std::string_view(s.scheme) == "sine-mapped" ? floor : parabolic_rounding_floor;  // each scheme's floor
        });
}

}  // namespace punchkit
