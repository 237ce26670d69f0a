#pragma once
/// \file sine_map.hpp
/// Edge-clustered collocation for densities with edge layers: x = sin(pi c/2), c in [-1, 1]
/// (optionally after a tanh stretching, EdgeMap).
///
/// With xi = sin(pi c'/2), dxi/sqrt(1 - xi^2) = (pi/2) dc': the density Phi(xi)/sqrt(1 - xi^2) of
/// eq (3.1) becomes the smooth, unweighted Phi(sin(pi c'/2)) in c', and a feature of width d at an
/// edge in x has width ~sqrt(d) in c. The log kernel splits as
///   ln|xi - x| = ln|c' - c| + ln|c' - (2 - c)| + ln|c' - (-2 - c)| + A(c, c'),
///   A = ln|2 sin(pi (c' - c)/4)/(c' - c)| + ln|cos(pi (c + c')/4)/((2 - c - c')(2 + c + c'))|,
/// A analytic on [-1, 1]^2 (sin a - sin b = 2 cos((a+b)/2) sin((a-b)/2)). The three logarithms are
/// integrated exactly against Legendre series (product integration), A by Gauss–Lobatto.
#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <vector>

namespace punchkit {

/// The stretching h(c) = tanh(beta c)/tanh(beta) (the identity at beta = 0) before the sine map,
/// x = sin(pi h(c)/2): beta > 0 clusters the nodes further toward both edges (h'(+-1) = 2 beta/sinh 2 beta)
/// for edge layers thinner than the sine map alone resolves. With h, the log kernel splits as
///   ln|xi - x| = ln|c' - c| + ln|c' - c+*| + ln|c' - c-*| + A(c, c'),
/// where c+* > 1 solves h(c+*) = 2 - h(c) and c-* < -1 solves h(c-*) = -2 - h(c) (beta = 0: 2 - c and
/// -2 - c). When c+* is complex or beyond 3 (beta > 0, c away from the edge) that image is at least
/// pi/(2 beta) off the real axis or 2 off the interval, and stays in the analytic A.
struct EdgeMap {
    double beta = 0;
    double h(double c) const;
    double dh(double c) const;           ///< h'(c)
    double one_minus_h(double c) const;  ///< 1 - h(c), to full relative accuracy near c = 1
    double one_plus_h(double c) const;   ///< 1 + h(c), likewise near c = -1
    double x(double c) const { return std::sin(0.5 * M_PI * h(c)); }
    double c_of_x(double x) const;       ///< the inverse map, |x| <= 1
    /// The real image of c (side +1: c+*, side -1: c-*), or NaN when it is not within |c*| < 3.
    double image(double c, int side) const;
    /// ln|(h(b) - h(a))/(b - a)| (ln h'(a) at b = a): analytic, the divided difference never vanishes.
    double log_divided_difference(double a, double b) const;
};

/// Gauss–Lobatto–Legendre nodes c_j (c_0 = -1, c_{n-1} = 1: edge values are unknowns, not
/// extrapolations) and weights w_j, x_j = x(c_j), h'(c_j), and P(m, j) = P_m(c_j).
struct SineMappedGrid {
    std::vector<double> c, weight, x;
    Eigen::MatrixXd legendre;  ///< P_m(c_j), m, j = 0..n-1
    EdgeMap map;
    std::vector<double> dh;    ///< h'(c_j)
    /// (pi/2) w_j h'(c_j): int phi dxi = sum_j density_weight(j) Phi(x_j) (dxi/sqrt(1 - xi^2) = (pi/2) h' dc)
    double density_weight(int j) const { return 0.5 * M_PI * weight[j] * dh[j]; }
};
const SineMappedGrid& sine_mapped_grid(int n, double beta = 0.0);  ///< n >= 3; cached, thread-safe

/// mu_m(z) = int_{-1}^{1} P_m(t) ln|z - t| dt for m = 0..n-1, any real z:
/// mu_0 = (z+1) ln|z+1| - (z-1) ln|z-1| - 2, mu_m = 2 (Q_{m+1}(z) - Q_{m-1}(z))/(2m+1) (m >= 1), with
/// Ferrers' Q_m by forward recurrence for |z| < 1 and the decaying Q_m(z) by backward recurrence outside.
std::vector<double> legendre_log_moments(double z, int n);

/// A(c, c') of the split above (the analytic part of ln|x(c') - x(c)|).
double sine_map_log_remainder(const EdgeMap& map, double c, double cp);
inline double sine_map_log_remainder(double c, double cp) { return sine_map_log_remainder(EdgeMap{}, c, cp); }

/// L with sum_j L_kj f(c_j) = int_{-1}^{1} f(c') ln|x(c') - x(c_k)| dc' for the degree < n interpolant
/// f of values f(c_j) at the Gauss–Lobatto nodes: exact for the split logarithms, Gauss for A
/// (geometric). O(n^3) once per (n, beta) (one matrix product), cached; shared by all parameter sets.
std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n, double beta = 0.0);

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

/// Legendre coefficients a_m of the interpolant of values at the Gauss–Lobatto nodes (sum_m a_m P_m).
std::vector<double> legendre_coefficients(const SineMappedGrid& grid, const Eigen::VectorXd& values);
/// sum_m a_m P_m(c) (three-term recurrence).
double legendre_evaluate(const std::vector<double>& a, double c);
/// Chebyshev coefficients in c (c_0/2 + sum c_m T_m(c), as chebyshev_coefficients) of the interpolant
/// of values at the Gauss–Lobatto nodes: the same polynomial, evaluable by chebyshev_evaluate.
std::vector<double> chebyshev_coefficients_of_legendre_interpolant(const SineMappedGrid& grid,
                                                                    const Eigen::VectorXd& values);

}  // namespace punchkit
