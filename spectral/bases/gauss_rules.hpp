#pragma once
/// \file gauss_rules.hpp
/// Gauss quadrature rules: Legendre by Newton's method in long double, Laguerre by the Golub–Welsch eigenvalue method (Eigen).
#include <vector>

namespace punchkit {

struct QuadratureRule {
    std::vector<double> node;
    std::vector<double> weight;
};

/// Gauss–Legendre rule on [-1, 1] with n nodes (exact for degree 2n-1).
const QuadratureRule& gauss_legendre(int n);
/// The same rule in long double, before its rounding to double (for the long double kernel tables).
struct ExtendedQuadratureRule {
    std::vector<long double> node;
    std::vector<long double> weight;
};
const ExtendedQuadratureRule& gauss_legendre_extended(int n);
/// Gauss–Laguerre rule for int_0^inf e^{-y} f(y) dy with n nodes.
const QuadratureRule& gauss_laguerre(int n);

}  // namespace punchkit
