#pragma once
/// \file mapped_derivative_rows.hpp
/// Log and Cauchy product-integration rows for the x-derivative of the mapped equation (parabolic punch,
/// sine-mapped).
#include <Eigen/Dense>
#include <memory>
#include <vector>

namespace punchkit {

/// Rows for the x-derivative of the mapped equation at the m = sine_mapped_collocation_points(n) Gauss–Legendre
/// points c_k (interior; m = ceil(1.5 (n - 1)) up to n = oversampling_drop_n, ceil(1.25 (n - 1)) above: the parabolic
/// punch solves them in the least-squares sense, which at n = 128, kl/mu = 1e4 is 1000x more accurate than square
/// collocation at n - 1 points, measured):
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
/// Above this n the rows oversample by 1.25, not 1.5: the same errors at n = 160 ... 256 against Chebyshev n = 2048,
/// 1.32x larger at n = 128. Up to 224 they keep 1.5, so n = 256's estimate (its change from 224) is unchanged; a warm
/// n = 256 solve is 13-19% faster (docs/method.md §6, round 15).
inline constexpr int oversampling_drop_n = 224;
int sine_mapped_collocation_points(int n);  ///< m = ceil(1.5 (n - 1)), above oversampling_drop_n ceil(1.25 (n - 1))
std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta = 0.0);

}  // namespace punchkit
