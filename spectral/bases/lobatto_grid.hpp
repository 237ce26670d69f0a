#pragma once
/// \file lobatto_grid.hpp
/// The Gauss–Lobatto–Legendre grid of the mapped variable c (edge values are nodes) and interpolation on it.
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "spectral/bases/centrosymmetric_matrix.hpp"
#include "spectral/bases/edge_map.hpp"

namespace punchkit {

/// Gauss–Lobatto–Legendre nodes c_j (c_0 = -1, c_{n-1} = 1: edge values are unknowns, not
/// extrapolations) and weights w_j, x_j = x(c_j), h'(c_j), and P(m, j) = P_m(c_j).
struct SineMappedGrid {
    std::vector<double> c, weight, x;
    Eigen::MatrixXd legendre;  ///< P_m(c_j), m, j = 0..n-1
    EdgeMap map;
    std::vector<double> dh;    ///< h'(c_j)
    std::vector<double> barycentric;  ///< 1/prod_{i != j} (c_j - c_i), scaled by the largest (correctly rounded)
    /// (pi/2) w_j h'(c_j): int phi dxi = sum_j density_weight(j) Phi(x_j) (dxi/sqrt(1 - xi^2) = (pi/2) h' dc)
    double density_weight(int j) const { return 0.5 * M_PI * weight[j] * dh[j]; }
};
/// n >= 3, beta in [0, 5]; cached (at most detail::mapped_cache_entries grids), thread-safe.
std::shared_ptr<const SineMappedGrid> sine_mapped_grid(int n, double beta = 0.0);

/// The m x n matrix I of the grid's Lagrange basis at the zeros of T_m in x (x_q = cos theta_q, theta_q = pi (q + 1/2)/m,
/// c_q from theta_q, exact near the edges): row q interpolates the nodal values to x_q. Barycentric. It is
/// centrosymmetric (both grids are symmetric about 0), and kept folded: half the memory, and products with all of it
/// (product_transposed) or a few of its rows (add_rows_product_transposed) at half the multiply-adds or the same.
/// Cached per (n, beta, m), at most detail::mapped_cache_entries.
std::shared_ptr<const CentrosymmetricMatrix> folded_lobatto_interpolation_at_chebyshev_zeros(int n, double beta, int m);
/// The same matrix unfolded (built from the cached folded one; not cached).
Eigen::MatrixXd lobatto_interpolation_at_chebyshev_zeros(int n, double beta, int m);
/// U^T I for I = folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m) and U the upsampling from the zeros of T_coarse to
/// those of T_m (ChebyshevUpsampling): the coarse x n matrix that takes samples s at the coarse zeros, carried to the
/// fine zeros by their interpolant, to the fine rule's weights on the nodal values: (U s)^T I = s^T (U^T I). Built by
/// the transposed upsampling of I's columns (two FFTs per column). Both grids are symmetric about 0, so it is
/// centrosymmetric: built from its left half and kept folded (half the memory, and half the multiply-adds in
/// product_transposed). Cached per (n, beta, m, coarse) like I.
std::shared_ptr<const CentrosymmetricMatrix> upsampled_lobatto_interpolation(int n, double beta, int m, int coarse);
/// The Lobatto transform T' (a_m = sum_j T'_mj f_j, the Legendre coefficients of the interpolant of nodal values f), corrected
/// for the rounded nodes to be the interpolation's inverse to rounding; depends on n only, cached, thread-safe.
std::shared_ptr<const Eigen::MatrixXd> lobatto_transform(const SineMappedGrid& g);
/// Legendre coefficients a_m of the interpolant of values at the Gauss–Lobatto nodes (sum_m a_m P_m).
std::vector<double> legendre_coefficients(const SineMappedGrid& grid, const Eigen::VectorXd& values);
/// Chebyshev coefficients in c (c_0/2 + sum c_m T_m(c), as chebyshev_coefficients) of the interpolant
/// of values at the Gauss–Lobatto nodes: the same polynomial, evaluable by chebyshev_evaluate.
std::vector<double> chebyshev_coefficients_of_legendre_interpolant(const SineMappedGrid& grid,
                                                                    const Eigen::VectorXd& values);

}  // namespace punchkit
