#pragma once
/// \file extended_parabolic_system.hpp
/// The parabolic punch's system matrix M (parabolic_system.hpp, the separable split of the spectral variant) of a thin
/// layer whose viscous terms (none, one or a spectrum's) all have mu >= 1, in long double. Its derivative rows take
///   H(w) = -F1'(t)/eps - sum_i (kl_i/mu_i) [W_i(t) - F1(t) - ln eps - expm1(s_i) ln eps],   t = w/eps, s_i = w/mu_i
/// (W = K2 - expm1(t/c) ln|t|, extended_viscous_table.hpp; from K2' = (K2 - K1)/c), whose smoothed 1/w cancels the
/// identity of eq 4.14 into an operator of size ~eps: in double the rounding of M's entries moved gamma by 2.5e-10
/// at kappa = 1, eps = 0.0101, mu = 10, kl = 100 (docs/method.md section 6, round 25). Here H is one node array on
/// the tables' grid (extended_grid.hpp), read by one 14-point stencil per pair of samples, the 2-D transform is
/// FFTW's long double one and the log part (kl/mu) E' a E is formed from long double Bessel series.
#include <Eigen/Dense>

#include "punchkit/kernel.hpp"
#include "punchkit/parameters.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

using ExtendedMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;  // as extended_flat_matrix.hpp

/// Up to this n: the regular part is transformed once per layer for every n up to it (the estimate's coarse solves
/// and a --tol doubling read blocks of the same transform), and the long double LU grows like n^3.
inline constexpr int extended_parabolic_max_n = 512;
/// Whether parabolic_system_matrix's case at n is assembled here: the spectral variant, every mu_i >= separable_mu_min
/// (or none), eps < fine_grid_eps_max, n <= extended_parabolic_max_n, long_double_is_extended().
bool parabolic_system_is_extended(const LayerParameters& p, Variant variant, int n);
/// M ((n+1) x n: rows m = 0..n, columns phi_1..phi_n) = H/pi + sum_i (kl_i/mu_i) E' a E for such a layer. The regular part comes
/// from a transform of (extended_parabolic_max_n + 1) x extended_parabolic_max_n coefficients on q >= 16/eps points
/// per direction, shared per (kappa, eps, terms) (thread-safe; at most 4 kept, ~4 MB each): M at n is that transform's leading block, the same
/// bits at every n. Throws NumericalFailure where parabolic_system_is_extended is false, InvalidParameter when the
/// kernel's w_max is below 2.
ExtendedMatrix extended_parabolic_system_matrix(const KernelTable& kernel, int n);
/// parabolic_indentation_kernel_sum (P_hat ln(2 eps) + the kernel moment of eq 4.7, folded) for such a layer, from g's
/// kernel Psi in long double: sampled with the same stencils as H (F_reg = F1 + sum_i kl_i [W_i - expm1(s_i) ln eps]), kept with
/// the transform; phi = phi_1..phi_n (n <= extended_parabolic_max_n) in long double: the sum cancels parts of size ~P
/// into g0, so a density rounded to double would cost g digits.
double extended_parabolic_indentation_kernel_sum(const KernelTable& kernel, const Eigen::Matrix<long double, Eigen::Dynamic, 1>& phi);

}  // namespace punchkit
