#pragma once
/// \file coefficient_matrices.hpp
/// Coefficient matrices of the parabolic-punch method (paper, section 4) in the orthonormal
/// systems (4.11): u_n(theta) = sqrt(2/pi) sin(n theta), n >= 1; v_0 = 1/sqrt(pi),
/// v_m(psi) = sqrt(2/pi) cos(m psi).
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <functional>
#include <vector>

#include "punchkit/kernel.hpp"

namespace punchkit {

/// A kernel evaluated at +|w| and -|w| (see KernelTable::Pair).
using PairKernel = std::function<KernelTable::Pair(double abs_w)>;

/// C_mn = int_0^pi int_0^pi k(cos theta - cos psi) sin(theta) v_m(psi) u_n(theta) dtheta dpsi,
/// m = 0..rows-1, n = 1..cols, by the midpoint rule on a q x q grid (q >= max(rows, cols)),
/// i.e. one 2-D FFTW r2r transform {REDFT10 in psi, RODFT10 in theta}: O(q^2 log q) plus q^2/4
/// pair lookups (each serves four samples by symmetry). For k analytic near [-2, 2] the error falls
/// geometrically in q.
/// This is G_mn (eq 4.12) for k = G and F_mn (section 4, end) for k = F.
Eigen::MatrixXd kernel_coefficient_matrix(const PairKernel& k, int rows, int cols, int q);

/// The same with the kernel sampled a row at a time: k(i, abs_w, count, out) sets out[m] = k(abs_w[m]) for the
/// points abs_w[m] = |cos theta_{i+m} - cos psi_i|, m < count = q - 2i, rows i < q/2 only (the angles pi (j + 1/2)/q;
/// the other samples follow by symmetry), so that a table can interleave its lookups, or keep values for later
/// (rows may come in any order, from several threads).
using PairKernelRow = std::function<void(int i, const double* abs_w, int count, KernelTable::Pair* out)>;
Eigen::MatrixXd kernel_coefficient_matrix(const PairKernelRow& k, int rows, int cols, int q);

/// The transform size used by the solvers: the smallest 2^a 3^b >= n + max(32, n/4) for an analytic
/// kernel, >= 2n + 16 otherwise (FFT-friendly).
int coefficient_grid_size(int n, bool analytic);
/// The smallest 2^a 3^b >= target.
int smooth_transform_size(int target);

/// The exact matrix a_mn of the log operator (after eq 4.13): for phi(cos theta) = sum phi_n u_n,
/// int_0^pi phi(cos theta) sin(theta) ln|(cos theta - cos psi)/scale| dtheta = -pi sum_m (a phi)_m v_m(psi).
/// Non-zero: a_01 = ln(2 scale)/sqrt 2, a_12 = 1/2, a_{m,m-1} = -1/(2m), a_{m,m+1} = 1/(2m) (m >= 2),
/// and a_21 = -1/4. Rows m = 0..rows-1, columns n = 1..cols.
Eigen::MatrixXd log_coefficient_matrix(int rows, int cols, double scale);

/// Multiplication by e^{z cos theta} in the sine system u_n: (E phi)_j = sum_n (I_{|j-n|}(z) - I_{j+n}(z)) phi_n
/// (modified Bessel functions), j = 1..rows, n = 1..cols. Banded: orders with I_k < 1e-18 I_0 are dropped
/// (I_k(z) falls like (z/2)^k/k!), so the sparse form costs O((rows + cols) band).
Eigen::SparseMatrix<double> sine_exponential_multiplier_sparse(int rows, int cols, double z);
Eigen::MatrixXd sine_exponential_multiplier(int rows, int cols, double z);
/// Chebyshev coefficients of e^{-z x} = sum_m b_m T_m(x): b_0 = I_0(z), b_m = 2 (-1)^m I_m(z).
std::vector<double> exponential_chebyshev_coefficients(int count, double z);
/// Multiplication by e^{-z cos psi} in the cosine system v_m, m = 0..rows-1, input 0..cols-1.
Eigen::SparseMatrix<double> cosine_exponential_multiplier_sparse(int rows, int cols, double z);
Eigen::MatrixXd cosine_exponential_multiplier(int rows, int cols, double z);
Eigen::SparseMatrix<double> log_coefficient_matrix_sparse(int rows, int cols, double scale);
/// The same three in long double (scale 1; I_k by its power series, for z = 1/mu <= 1, orders below 1e-22 I_0 dropped):
/// the separable split's log part of the thin-layer parabolic assembly (extended_parabolic_system.hpp).
Eigen::SparseMatrix<long double> sine_exponential_multiplier_sparse_extended(int rows, int cols, long double z);
Eigen::SparseMatrix<long double> cosine_exponential_multiplier_sparse_extended(int rows, int cols, long double z);
Eigen::SparseMatrix<long double> log_coefficient_matrix_sparse_extended(int rows, int cols);
std::vector<long double> exponential_chebyshev_coefficients_extended(int count, long double z);

/// I_0(z) - 1 = sum_{m >= 1} (z^2/4)^m/(m!)^2 without the cancellation of I_0 - 1 (z <= 1: the terms fall 4-fold each).
template <class Real>
Real bessel_i0_minus_one(Real z) {
    const Real h2 = z * z / 4;
    Real term = 1, sum = 0;
    for (int m = 1; m < 40; ++m) {
        term *= h2 / (Real(m) * Real(m));
        sum += term;
        if (term <= sum * Real(1e-22)) break;
    }
    return sum;
}
/// pi ln 2 - pi e^{x z} L(x), g's kernel term of one wake (z = 1/mu; parabolic_system.cpp): L = I_0(z) ln 2 + S, S =
/// sum_m b_m T_m(x)/m, the log potential of e^{-z x} (b: exponential_chebyshev_coefficients). As
/// -pi [ln 2 (expm1(x z) + e^{x z} (I_0 - 1)) + e^{x z} S], without the cancellation of the two ~pi ln 2 terms, which put
/// ~u kl pi ln 2 into g's kernel and g off by 1.6e-12 at kappa 1.8, eps 0.1, mu 3162, kl 1e3 (round 25).
template <class Real>
Real wake_log_potential(Real x, Real z, Real i0_minus_one, Real S) {
    using std::exp, std::expm1, std::log;
    const Real pi = Real(3.141592653589793238462643383279502884L), e = exp(x * z);
    return -pi * (log(Real(2)) * (expm1(x * z) + e * i0_minus_one) + e * S);
}

}  // namespace punchkit
