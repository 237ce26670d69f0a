#pragma once
// Tolerance-driven N shared by the solvers: double options.n (from at least 4, estimates on) until
// error(solution) <= tolerance or the next n would exceed max_n; returns the last solution. A NumericalFailure
// below the last n only moves on to 2n.
#include <algorithm>

#include "punchkit/errors.hpp"

namespace punchkit::detail {

template <class Options, class Solve, class Error>
auto solve_doubling_n(Options o, double tolerance, int max_n, Solve solve, Error error) {
    require_positive("tol", tolerance);
    o.error_estimate = true;
    o.n = std::max(o.n, 4);
    for (;;) {
        if (2 * o.n <= max_n) {
            try {  // an n far too small may have no solution (e.g. a non-positive force): try 2n
                auto s = solve(o);
                if (error(s) <= tolerance) return s;
            } catch (const NumericalFailure&) {
            }
            o.n *= 2;
            continue;
        }
        return solve(o);
    }
}

}  // namespace punchkit::detail
