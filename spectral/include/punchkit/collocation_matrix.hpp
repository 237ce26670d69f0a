#pragma once
/// \file collocation_matrix.hpp
/// The Multhopp–Kalandiya collocation matrix of the flat punch (paper, eq 3.7) on the N zeros of
/// T_N, from the kernel tables (no quadrature per entry).
#include <Eigen/Dense>

#include "punchkit/kernel_table.hpp"

namespace punchkit {

/// How the kernel's non-analytic part is discretized.
///  - paper:    eq (3.7) as written: A_kn = Lg_kn + ln eps + F(x_n - x_k). F contains
///              kl (e^{w/mu} - 1) ln|w/mu| (a w ln|w| point), so Gauss–Chebyshev quadrature of it
///              converges only algebraically.
///  - spectral: K = -(1+kl) ln|w| + kl e^{w/mu} ln|w| + R(w) with R analytic; the separable
///              e^{(xi - x)/mu} ln|xi - x| is the exact log operator applied to Phi e^{xi/mu}:
///              A_kn = (1 + kl - kl e^{(x_n - x_k)/mu}) Lg_kn + R(x_n - x_k). Geometric in N.
enum class Variant { paper, spectral };

const char* to_string(Variant v);
Variant parse_variant(const std::string& s);  ///< "paper" | "spectral", else InvalidParameter

/// N x N matrix A with A Phi = N g for the nodal values Phi_n = Phi(x_n) (eq 3.7).
/// Requires kernel.w_max() >= 2.
Eigen::MatrixXd flat_punch_matrix(const KernelTable& kernel, int n, Variant variant);

}  // namespace punchkit
