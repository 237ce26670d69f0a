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
/// Above this n the rows oversample by 1.25, not 1.5. Against Chebyshev nodes at n = 2048 (the 25 cases of
/// docs/audit-cases/round14-kl.txt) 1.25 erred as 1.5 at n = 160, 192, 256 (median ratios 0.99, 0.97, 0.99; worst
/// 9.2e-13, 4.3e-13, 4.8e-13 against 4.5e-13, 7.2e-13, 6.0e-13: the noise of a, gamma, e there) but 1.32x more at
/// n = 128 (4 of 25 above 1e-12 against 1). Up to n = 224 the rows keep 1.5: n = 256's estimate takes its change from
/// n = 224, which with 1.25 rows moved more (kappa = 1.8, eps = 0.01, mu = 0.1, kl = 1e3: estimate 6.5e-12 against its
/// floor 2.2e-12 for the same error, and --tol 1e-12 went on to n = 512). At n = 256, 55 audit cases (round13-split,
/// round13-mapped, round14-kl): estimates below the error 9 -> 8 (the same 8 as before, all at mu <= 0.06 or
/// eps <= 0.05, errors within 1.4x of before), more than 100x above 0 -> 0. A warm solve at n = 256 13-19% faster (BM_HardRegionParabolicSolve, with 16
/// indentation rows: eps = 1, mu = 0.03, kl = 1e3 69.7 -> 56.9 ms).
inline constexpr int oversampling_drop_n = 224;
int sine_mapped_collocation_points(int n);  ///< m = ceil(1.5 (n - 1)), above oversampling_drop_n ceil(1.25 (n - 1))
std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta = 0.0);

}  // namespace punchkit
