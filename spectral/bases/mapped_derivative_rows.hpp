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
/// Above this n the rows oversample by 1.25, not 1.5: against Chebyshev nodes at n = 2048 (the 25 cases of
/// docs/audit-cases/round14-kl.txt) the errors at n = 160, 192, 256 were the same (median ratio 0.99, 0.97, 0.99; worst
/// 9.2e-13, 4.3e-13, 4.8e-13 against 4.5e-13, 7.2e-13, 6.0e-13: the noise of a, gamma, e there), at n = 128 1.32x larger
/// (4 of 25 above 1e-12 against 1), so n <= 128 keeps 1.5. A warm solve at n = 256 (kappa = 1.8, kl = 1e3; eps = 0.25,
/// mu = 0.1 / eps = 1, mu = 0.03; eps = 0.25, mu = 0.1, kl = 1e4) 15% faster: 40.6 -> 34.0, 69.3 -> 59.7, 83.9 -> 72.2 ms.
inline constexpr int oversampling_drop_n = 128;
int sine_mapped_collocation_points(int n);  ///< m = ceil(1.5 (n - 1)), above oversampling_drop_n ceil(1.25 (n - 1))
std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta = 0.0);

}  // namespace punchkit
