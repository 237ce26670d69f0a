#pragma once
/// \file extended_flat_matrix.hpp
/// The flat punch's collocation matrix (collocation_matrix.hpp, flat_punch_matrix) of a thin layer whose viscous terms
/// (none, one, or a spectrum's) all have mu >= 1 (the spectral split), in long double. There A = Lg + R, Lg the exact
/// log rows and R the fine-grid rows of ln(eps/l) + F1(l v/eps) (+ the terms' wake parts), cancels parts of size
/// ~|ln eps| into an operator of size ~1/P_el (P_el ~ eps^-3 on an incompressible layer), so the rounding of double
/// entries moved P by up to 1.7e-10 at kappa = 1, eps = 0.01 (8e-14 at kappa = 1.8), against 1e-14 from the same
/// assembly in long double (docs/method.md section 6, round 23). The wake part W (K2 less its log singularity) cancels
/// as well and comes from ExtendedViscousTable (round 24).
#include <Eigen/Dense>

#include "punchkit/kernel.hpp"
#include "punchkit/parameters.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

using ExtendedMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

/// Up to this n (the long double LU's cost grows like n^3: 21 ms at n = 256, one thread; ~1.4 s at 1024).
inline constexpr int extended_flat_max_n = 1024;
/// Whether flat_punch_matrix's case at n is assembled here: the spectral variant on a layer whose terms all have
/// mu >= separable_mu_min (or none), that takes the fine grid (eps/l < fine_grid_eps_max), n <= extended_flat_max_n,
/// where long double is wider than double (long_double_is_extended).
bool flat_matrix_is_extended(const LayerParameters& p, double half_length, Variant variant, int n);
/// flat_punch_matrix(kernel, n, spectral, half_length) for such a layer, every step in long double: the log rows,
/// F1 (ExtendedElasticTable), W (ExtendedViscousTable), the fine grid of fine_grid_size points and its interpolation
/// (FFTW's long double DCTs).
/// Throws InvalidParameter as flat_punch_matrix does (require_contact_zone), NumericalFailure where
/// flat_matrix_is_extended is false.
ExtendedMatrix extended_flat_punch_matrix(const KernelTable& kernel, int n, double half_length = 1.0);

}  // namespace punchkit
