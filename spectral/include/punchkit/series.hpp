#pragma once
/// \file series.hpp
/// A function on [-1, 1] as a finite Chebyshev series in x or in the edge-clustered variable c: the value
/// type in which both solutions return their density Phi(x) = p(x) sqrt(1 - x^2) (eq 3.1, eq 4.9).
/// Public API; thread-safe (immutable after construction).
#include <vector>

namespace punchkit {

struct Series {
    enum class Basis {
        chebyshev,         ///< c_0/2 + sum_{m>=1} c_m T_m(x)                           (eq 3.2)
        mapped_chebyshev,  ///< c_0/2 + sum_{m>=1} c_m T_m(c), x = sin(pi h(c)/2), h(c) = tanh(beta c)/tanh(beta)
                           ///< (h(c) = c at beta = 0): the edge-clustered variable of the sine-mapped schemes
    };
    Basis basis = Basis::chebyshev;
    double beta = 0;                   ///< mapped_chebyshev only: the map's stretching, in [0, 5]
    std::vector<double> coefficients;  ///< as in the basis's formula

    /// The basis's variable at x: x or c(x). Throws InvalidParameter unless |x| <= 1.
    double variable(double x) const;
    /// The series at x, |x| <= 1 (Clenshaw's recurrence in the basis's variable).
    double operator()(double x) const;
    bool empty() const noexcept { return coefficients.empty(); }
};

}  // namespace punchkit
