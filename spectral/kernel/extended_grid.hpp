#pragma once
/// \file extended_grid.hpp
/// The long double kernel tables' grid t_k = k pi/256 (the double tables' step) and its 14-point Lagrange stencils.
/// Their functions' nearest singularities are F1's double poles at t = +-2i: 14 points err ~2e-24 there (10 points
/// 6e-19 ... 8.5e-19 at kappa = 1, against mpmath at 34 digits).
#include <array>

namespace punchkit {

inline constexpr long double extended_pi = 3.141592653589793238462643383279502884L;
inline constexpr long double extended_grid_step = extended_pi / 256.0L;
inline constexpr int extended_stencil_points = 14;

/// The interpolation weights of the nodes first .. first + 13 around t (any sign).
struct ExtendedStencil {
    long first;
    std::array<long double, extended_stencil_points> weight;
};
ExtendedStencil extended_stencil(long double t);

}  // namespace punchkit
