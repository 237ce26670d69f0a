#pragma once
/// \file parabolic_system.hpp
/// Assembly of the parabolic punch's orthogonal-polynomial method (paper, section 4) in the systems (4.11).
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "punchkit/kernel.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

/// The (n+1) x n matrix M of the system (rows m = 0..n, row 0 gives gamma; columns phi_1..phi_n): M = (kl/mu) a
/// + G/pi (paper), (kl/mu) E' a' E + H/pi (spectral, mu >= 1), or the windowed split (spectral, mu < 1), with
/// the coefficient matrices of coefficient_matrices.hpp on grids sized for thin layers and short wakes.
/// `force`, if given, receives the samples the kernel moment below needs when the assembly has them at hand.
/// `windowed_log_part`, if given, receives the windowed split's exact log part of M ((n+1) x n; one term with mu < 1,
/// spectral variant; else empty): M is its sum with the remainder, which nearly cancels it (row 0 at eps = 0.01,
/// mu = 0.05, kl = 100: parts of 1.2e5 for rho gamma = 0.024), so it sets the rounding of M phi.
class ForceKernelSamples;
/// Whether the windowed split's kernel grid at n has its parabolic_points_per_mu/mu points per direction: not where
/// their cap (2048) binds below mu = 1/32 until n reaches ~64/mu (mu = 0.0136: 2.6e3 points at n <= 1024, 4.4e3 at
/// 2048, 8.7e3 at 4096; gamma 6e-11, 1.1e-10, 7e-12 from the sine-mapped value). True for other systems.
bool windowed_system_resolves_wake(const LayerParameters& p, int n);
Eigen::MatrixXd parabolic_system_matrix(const KernelTable& kernel, int n, Variant variant, ForceKernelSamples* force = nullptr,
                                        Eigen::MatrixXd* windowed_log_part = nullptr);

/// The separable split's exact log part of M (spectral, one term with mu >= 1): M = k L + H/pi with k = kl/mu and
/// L = E' a' E, (n+1) x n and banded (shared per (n, mu) up to n = 256). Null when the system has no such part
/// (paper variant, mu < 1, elastic, or a spectrum). The solvers' preconditioner (solvers/src/gmres.hpp).
std::shared_ptr<const Eigen::SparseMatrix<double>> separable_log_part(const LayerParameters& p, int n, Variant variant);

/// (1/pi) int phi(tau) Psi(tau) dtau with Psi(tau) = int_0^pi F(tau - cos psi) dpsi, the kernel term of eq (4.7)
/// for g0, for the density phi = sum phi_n u_n (coefficients phi_1..phi_n). With `force` filled by the assembly
/// of the same n, its samples replace the kernel lookups (the same values).
double parabolic_force_kernel_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant,
                                     const ForceKernelSamples* force = nullptr);
/// P_hat ln(2 eps) + parabolic_force_kernel_moment (P_hat = sqrt(pi/2) phi_1), the kernel part of pi g0 (eq 4.7): on thin
/// layers the two cancel (parts of ~P_hat |ln 2eps| for g0 ~ a g P_hat: 2.7e5 against 0.5 at kappa = 1, eps = 0.0101),
/// so where the moment sums in extended precision the constant pi ln(2 eps) joins its kernel Psi in those sums (round
/// 23: the double sum of the two had moved g by 1.1e-10 there).
double parabolic_indentation_kernel_sum(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant,
                                        const ForceKernelSamples* force = nullptr);
/// Whether that sum folds the constant in: the spectral variant, at most one viscous term, force_kernel_moment_is_extended.
bool indentation_kernel_sum_is_folded(const LayerParameters& p, Variant variant);
/// Whether that moment sums in extended precision (where long double has more digits than double): on thin layers
/// with every mu_i >= 1 (the fine grid's eps < fine_grid_eps_max; the windowed split's own cancellation dominates), where
/// g0 = (P ln(2 eps) + pi/4 + moment)/pi cancels terms of size P |ln 2eps| and double sums of the q = 16/eps kernel
/// terms per angle made most of g's rounding (docs/method.md section 6, round 22).
bool force_kernel_moment_is_extended(const LayerParameters& p);

/// KernelTable::regular_pair at x_j - x_i >= 0 (x = chebyshev_nodes(q)) for j <= i <= q-1-j: what the spectral
/// kernel moment reads, taken by the spectral assembly (separable split) from the lookups it makes at the same
/// points anyway (|cos theta_i - cos psi_j| on the same angles). Empty unless the assembly filled it.
class ForceKernelSamples {
public:
    int q() const noexcept { return q_; }
    void reset(int q) {
        q_ = q;
        v_.resize(offset(q / 2 + q % 2));
    }
    /// Entries i = j..q-1-j of row j.
    KernelTable::Pair* row(int j) { return v_.data() + offset(j); }
    KernelTable::Pair at(int j, int i) const { return v_[offset(j) + (i - j)]; }

private:
    std::size_t offset(int j) const { return static_cast<std::size_t>(j) * (q_ - j + 1); }  // rows of q - 2r
    int q_ = 0;
    std::vector<KernelTable::Pair> v_;
};

}  // namespace punchkit
