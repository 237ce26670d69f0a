#pragma once
/// \file adaptive_coefficients.hpp
/// One coefficient C_mn = int_0^pi int_0^pi k(cos th - cos psi) sin(th) v_m(psi) u_n(th) dth dpsi by
/// nested adaptive Gauss–Kronrod quadrature (GSL QAG): the per-entry way of building G_mn or F_mn
/// without punchkit's 2-D DCT/DST. Used as the baseline in the benchmarks and as an independent check.
#include <functional>

#include "punchkit/reference_kernel.hpp"

namespace punchkit {

/// k is evaluated at w = cos th - cos psi; abs_tol is the requested absolute accuracy of each level.
Estimate adaptive_coefficient(const std::function<double(double)>& k, int m, int n, double abs_tol = 1e-12);

}  // namespace punchkit
