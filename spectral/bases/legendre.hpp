#pragma once
/// \file legendre.hpp
/// Legendre polynomials and functions of the second kind, and the log moments int P_m(t) ln|z - t| dt that
/// the product-integration rules of the mapped variable are built from.
#include <vector>

namespace punchkit {

/// P_0..P_{n-1} at c in extended precision (three-term recurrence).
std::vector<long double> legendre_values(long double c, int n);
/// Q_0..Q_n at z = 1 + d > 1, decaying (backward recurrence on the ratios, extended precision); d given, not z.
std::vector<long double> legendre_q_outside(long double d, int n);
/// Ferrers' Q_0..Q_n on (-1, 1) by forward recurrence (stable on the cut), extended precision.
std::vector<long double> legendre_q_inside(double x, int n);
/// legendre_log_moments in extended precision.
std::vector<long double> legendre_log_moments_extended(double z, int n);
/// mu_m(z) = int_{-1}^{1} P_m(t) ln|z - t| dt for m = 0..n-1, any real z:
/// mu_0 = (z+1) ln|z+1| - (z-1) ln|z-1| - 2, mu_m = 2 (Q_{m+1}(z) - Q_{m-1}(z))/(2m+1) (m >= 1), with
/// Ferrers' Q_m by forward recurrence for |z| < 1 and the decaying Q_m(z) by backward recurrence outside.
std::vector<double> legendre_log_moments(double z, int n);

/// sum_m a_m P_m(c) (three-term recurrence).
double legendre_evaluate(const std::vector<double>& a, double c);
}  // namespace punchkit
