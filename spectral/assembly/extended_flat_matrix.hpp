#pragma once
/// \file extended_flat_matrix.hpp
/// The flat punch's collocation matrix (collocation_matrix.hpp, flat_punch_matrix) of a thin elastic layer in long
/// double. There A = Lg + R, Lg the exact log rows and R the fine-grid rows of ln(eps/l) + F1(l v/eps), cancels parts
/// of size ~|ln eps| into an operator of size ~1/P_el (P_el ~ eps^-3 on an incompressible layer), so the rounding of
/// double entries moved P by up to 1.7e-10 at kappa = 1, eps = 0.01 (8e-14 at kappa = 1.8), against 1e-14 from the
/// same assembly in long double (docs/method.md section 6, round 23).
#include <Eigen/Dense>

#include "punchkit/parameters.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

using ExtendedMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

/// Whether flat_punch_matrix's case is assembled here: the spectral variant on an elastic layer (no viscous term)
/// that takes the fine grid (eps/l < fine_grid_eps_max), where long double is wider than double.
bool flat_matrix_is_extended(const LayerParameters& p, double half_length, Variant variant);
/// flat_punch_matrix(kernel of p, n, spectral, half_length) for such a layer, every step in long double: the log rows,
/// F1 (ExtendedElasticTable), the fine grid of fine_grid_size points and its interpolation (FFTW's long double DCTs).
ExtendedMatrix extended_flat_punch_matrix(const LayerParameters& p, int n, double half_length = 1.0);

}  // namespace punchkit
