#pragma once
/// \file mapped_window_rows.hpp
/// The windowed log part of a sine-mapped row integrated exactly in the mapped variable c, for rows whose window meets
/// an edge.
///
/// The fine Chebyshev grid in x (windowed_log.hpp) integrates H(x - x_k) ln|x - x_k| Phi exactly for the interpolant in
/// x of H Phi. But Phi = sum_j Phi_j ell_j(c(x)) is smooth in c, not in x (a function of sqrt(1 - x) at the edges), so
/// where the window H meets an edge that rule converges only algebraically in its size M (kappa 1, eps 0.25, mu 0.2,
/// kl 1e4, N = 128: e erred 3.1e-12 at M = 7168, 1.1e-12 at 8192, 2.3e-13 at 16384; docs/method.md §6). Here, in c,
///   R_j = (1/2) int_a^b H(x(t) - x_k) ln|x(t) - x_k| ell_j(t) h'(t) dt,   j < n,
/// which is what the fine rule's window part (1/m) sum_q (-H Lg^m)(x_k, x_q) ell_j(x_q) approximates; [a, b] is the
/// window [x_k - reach, x_k + reach] within [-1, 1], in c. The log splits as in edge_map.hpp, ln|x(t) - x_k| =
/// ln|t - c_k| + sum over the real images ln|t - c*| + A(c_k, t): the logarithms by Legendre product integration on
/// [a, b] (legendre_log_moments, exact for polynomials of degree < P), A with the rest by the P-point Gauss–Legendre
/// rule there.
#include <functional>
#include <vector>

#include "spectral/bases/lobatto_grid.hpp"

namespace punchkit {

/// Whether the window [x - reach, x + reach] meets an edge of [-1, 1].
inline bool window_meets_edge(double x, double reach) { return x + reach >= 1.0 || x - reach <= -1.0; }
/// H(v) at the points v into h, and H(-v) into *reflected when it is not null (sized as v on return).
using WindowCoefficient = std::function<void(const std::vector<double>& v, std::vector<double>& h, std::vector<double>* reflected)>;
/// R (above) for the row at c in the Legendre basis, b_m (m < n) with R_j = sum_m b_m T'_mj (lobatto_transform): [a, b]
/// in panels of panel_points Gauss–Legendre points, uniform in acos(t) at points_per_node n per pi (the Lobatto basis
/// has the density of Chebyshev points), each cut into ceil(x-length / (panel_scales scale)) equal parts in t (scale:
/// the window's, mu); c a panel end.
/// mirror not null: the mirrored row's (at -c, with H(-v)) too, from the same points.
void exact_window_log_moments(const SineMappedGrid& g, double c, double reach, double scale, const WindowCoefficient& H,
                               double* moments, double* mirror = nullptr);

}  // namespace punchkit
