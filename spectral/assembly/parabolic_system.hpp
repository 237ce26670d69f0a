#pragma once
/// \file parabolic_system.hpp
/// Assembly of the parabolic punch's orthogonal-polynomial method (paper, section 4) in the systems (4.11).
#include <Eigen/Dense>

#include "punchkit/kernel.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

/// The (n+1) x n matrix M of the system (rows m = 0..n, row 0 gives gamma; columns phi_1..phi_n): M = (kl/mu) a
/// + G/pi (paper), (kl/mu) E' a' E + H/pi (spectral, mu >= 1), or the windowed split (spectral, mu < 1), with
/// the coefficient matrices of coefficient_matrices.hpp on grids sized for thin layers and short wakes.
Eigen::MatrixXd parabolic_system_matrix(const KernelTable& kernel, int n, Variant variant);

/// (1/pi) int phi(tau) Psi(tau) dtau with Psi(tau) = int_0^pi F(tau - cos psi) dpsi, the kernel term of eq (4.7)
/// for g0, for the density phi = sum phi_n u_n (coefficients phi_1..phi_n).
double parabolic_force_kernel_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant);

}  // namespace punchkit
