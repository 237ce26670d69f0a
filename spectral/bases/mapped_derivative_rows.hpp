#pragma once
/// \file mapped_derivative_rows.hpp
/// Log and Cauchy product-integration rows for the x-derivative of the mapped equation (parabolic punch,
/// sine-mapped).
#include <Eigen/Dense>
#include <memory>
#include <vector>

namespace punchkit {

/// Rows for the x-derivative of the mapped equation at the m = sine_mapped_collocation_points(n) Gauss–Legendre
/// points c_k (interior; m = ceil(1.5 (n - 1)): the parabolic punch solves them in the least-squares sense,
/// which at n = 128, kl/mu = 1e4 is 1000x more accurate than square collocation at n - 1 points, measured):
/// for the degree < n interpolant f of values f(c_j),
///   sum_j log(k, j) f(c_j)    = int_{-1}^{1} f(t) ln|x(t) - x(c_k)| dt,
///   sum_j cauchy(k, j) f(c_j) = PV int_{-1}^{1} f(t) / (x(t) - x(c_k)) dt.
/// The Cauchy kernel is written 1/((t - c)(t - c+*)(t - c-*) S(c, t)) with S analytic, and its Legendre
/// moments are divided differences of Q_m (forward recurrence at c): no term is divided by x'(c), which
/// near the edges is ~1e-9 (the c-derivative of the log weights loses that much). Weights exact for the
/// rounded nodes (one correction step in extended precision). O(n^3) in long double once per (n, beta);
/// cached, thread-safe.
struct SineMappedCollocationRows {
    std::vector<double> c, x;      ///< collocation points c_k and x(c_k), k = 0..m-1
    Eigen::MatrixXd log, cauchy;   ///< m x n
};
int sine_mapped_collocation_points(int n);  ///< m = ceil(1.5 (n - 1))
std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta = 0.0);

}  // namespace punchkit
