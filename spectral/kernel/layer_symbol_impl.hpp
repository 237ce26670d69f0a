#pragma once
// The layer symbol's formulas (punchkit/layer_symbol.hpp) for any floating type: double for the public functions,
// long double for the extended-precision elastic table (extended_elastic_table.hpp). One text, so both evaluate the
// same formulas in the same order.
#include <cmath>

namespace punchkit::detail {

// (sinh x - x)/x for x >= 0, accurate also for small x (the series to x^22: below 1e-20 relative at x = 0.5).
template <class Real>
Real sinh_minus_x_over_x(Real x) {
    if (x < Real(0.5)) {
        const Real x2 = x * x;
        Real term = x2 / Real(6), sum = term;
        for (int n = 2; n < 12; ++n) {
            term *= x2 / ((Real(2) * n) * (Real(2) * n + Real(1)));
            sum += term;
        }
        return sum;
    }
    using std::sinh;
    return (sinh(x) - x) / x;
}

// tanh(u)/u for u >= 0.
template <class Real>
Real tanh_over_u(Real u) {
    if (u < Real(1e-4)) return Real(1) - u * u / Real(3) + Real(2) * u * u * u * u / Real(15);
    using std::tanh;
    return tanh(u) / u;
}

template <class Real>
Real one_minus_layer_symbol(Real u, Real kappa) {
    using std::exp, std::fabs;
    u = fabs(u);
    const Real e2 = exp(Real(-2) * u);
    const Real num = e2 * (Real(2) * kappa * e2 + kappa * kappa + (Real(1) + Real(2) * u) * (Real(1) + Real(2) * u));
    const Real den = kappa * (Real(1) + e2 * e2) + (kappa * kappa + Real(1) + Real(4) * u * u) * e2;
    return num / den;
}

template <class Real>
Real layer_symbol_over_u(Real u, Real kappa) {
    using std::cosh, std::fabs;
    u = fabs(u);
    if (u > Real(1)) return (Real(1) - one_minus_layer_symbol(u, kappa)) / u;
    // (2 kappa sinh 2u - 4u)/u = 4 (kappa - 1) + 4 kappa (sinh 2u - 2u)/(2u)
    const Real num = Real(4) * (kappa - Real(1)) + Real(4) * kappa * sinh_minus_x_over_x(Real(2) * u);
    const Real den = Real(2) * kappa * cosh(Real(2) * u) + kappa * kappa + Real(1) + Real(4) * u * u;
    return num / den;
}

template <class Real>
Real layer_symbol_remainder(Real u, Real kappa) {
    using std::exp, std::fabs;
    u = fabs(u);
    if (u <= Real(1)) return layer_symbol_over_u(u, kappa) - tanh_over_u(u);
    // (1 - tanh u) - (1 - L(u)), both exponentially small and computed directly.
    const Real e2 = exp(Real(-2) * u);
    const Real one_minus_tanh = Real(2) * e2 / (Real(1) + e2);
    return (one_minus_tanh - one_minus_layer_symbol(u, kappa)) / u;
}

}  // namespace punchkit::detail
