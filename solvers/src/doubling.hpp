#pragma once
// Tolerance-driven N shared by the solvers: double options.n (from at least 4, estimates on) until
// error(solution) <= tolerance, the next n would exceed max_n, or the solution's whole error_estimate has
// not fallen below 1/1.5 of its lowest value for four doublings in a row (it diverges or sits at rounding:
// more N does not help). Four, because
// pre-asymptotic estimates do rise for two doublings before they fall (measured: parabolic punch at
// eps = 0.01, mu = 1, kl = 1000 from n = 32: 1.2, 1.4, 6.5, 0.62, 1.3e-4), and the edge-layer scheme's
// rounding floor gives way to Chebyshev nodes three doublings later (kl/mu = 1e4: 5e-13 from n = 128 to 512, 2e-14 at 2048). Returns the solution with the
// smallest error(). A NumericalFailure below the last n only moves on to 2n. floor: the least error() the solver
// reports (its rounding floor), a number or a function of the solution (its scheme's floor); a tolerance below it is
// out of reach, so the doubling stops where error() reaches it (the solvers give the lesser of n's floor and that of
// the scheme 2n takes, which may be lower).
#include <algorithm>
#include <limits>
#include <optional>
#include <type_traits>

#include "punchkit/errors.hpp"

namespace punchkit::detail {

template <class Floor, class Solution>
double floor_of(const Floor& floor, const Solution& s) {
    if constexpr (std::is_invocable_v<const Floor&, const Solution&>) return floor(s);
    else return floor;
}

template <class Options, class Solve, class Error, class Floor = double>
auto solve_doubling_n(Options o, double tolerance, int max_n, Solve solve, Error error, Floor floor = 0.0) {
    require_positive("tol", tolerance);
    o.error_estimate = true;
    o.n = std::max(o.n, 4);
    std::optional<decltype(solve(o))> best;
    double best_error = std::numeric_limits<double>::infinity(), lowest_estimate = best_error;
    int stalls = 0;
    for (;; o.n *= 2) {
        const bool last = 2 * o.n > max_n;
        try {  // an n far too small may have no solution (e.g. a non-positive force): try 2n
            auto s = solve(o);
            const double e = error(s), least = floor_of(floor, s);
            if (o.progress) o.progress(o.n, e);
            if (e <= tolerance) return s;
            if (s.error_estimate < lowest_estimate / 1.5) lowest_estimate = s.error_estimate, stalls = 0;
            else ++stalls;
            if (!best || e < best_error) best_error = e, best = std::move(s);  // NaN errors too: never empty
            if (stalls >= 4 || e <= least) return *best;
        } catch (const NumericalFailure&) {
            if (last && !best) throw;
            if (o.progress) o.progress(o.n, std::numeric_limits<double>::quiet_NaN());  // tried, no solution
        }
        if (last) return *best;
    }
}

/// solve_doubling_n where each solve(options, previous) may take the previous n's solution (nullptr at the first n):
/// the n/2 screen of its error estimate (estimate_levels.hpp).
template <class Options, class Solve, class Error, class Floor>
auto solve_doubling_n_reusing_previous(Options o, double tolerance, int max_n, Solve solve, Error error, Floor floor) {
    std::optional<decltype(solve(o, nullptr))> previous;
    return solve_doubling_n(
        o, tolerance, max_n,
        [&](const Options& opt) {
            auto s = solve(opt, previous ? &*previous : nullptr);
            previous = s;
            return s;
        },
        error, floor);
}

}  // namespace punchkit::detail
