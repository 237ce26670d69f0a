#pragma once
/// \file collocation_matrix.hpp
/// The Multhopp–Kalandiya collocation matrix of the flat punch (paper, eq 3.7) on the N zeros of
/// T_N, from the kernel tables (no quadrature per entry).
#include <Eigen/Dense>
#include <vector>

#include "punchkit/kernel.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

/// Below this mu the spectral variant uses the windowed split instead of the separable one.
inline constexpr double separable_mu_min = 1.0;
/// Whether a term of the layer (any, for a spectrum) needs the windowed split (mu < separable_mu_min).
bool has_windowed_term(const LayerParameters& p);
/// Whether the layer has viscous terms and every one needs the windowed split.
bool every_term_windowed(const LayerParameters& p);
/// The windowed derivative rows' smooth part at v = 0: the limit of dF/dw - (sum_i kl_i/mu_i) ln|v|,
/// -G(0) - sum_i (kl_i/mu_i) ln mu_i (every term windowed).
double windowed_derivative_limit_at_zero(const KernelTable& kernel);
/// The sine-mapped flat punch keeps the separable split below mu = 1 where it is the more accurate of the two: its
/// rounding grows like 1e-16 e^{2 l/mu} (the log coefficient kl e^{w/mu} and the cancelling regular part; measured
/// at eps = 1, kl = 1e3, n = 128 ... 384: 1e-15 at mu = 0.5, 3e-14 at 0.3, 5e-13 at 0.25, 1e-11 at 0.2), while the
/// windowed split's grows with kl (with the consistent force, sine_mapped_flat_punch_quadrature: ~5e-14 at kl = 1e3,
/// up to 1.2e-12 at kl = 1e4, mu = 0.3, against ~1e-13 separable). So the separable split is kept
/// while e^{2 l/mu} <= mapped_separable_noise_ratio * sum kl, mu/l >= mapped_separable_mu_min (the regular part's
/// series stays accurate for |w/mu| <= 8) and eps/l >= fine_grid_eps_max (thinner layers need the windowed scheme's
/// fine grid); below, the windowed split (docs/method.md, section 6).
/// With every mu_i >= 1 (no window) the separable split integrates the regular part on the n mapped nodes, which
/// resolve the scale eps only from n eps/l ~ 32 (their middle is sparser than Chebyshev nodes': errors ~e^{-1.6 n eps},
/// measured against Chebyshev nodes at N = 2048, kl = 1e4: parabolic 0.1, 4.9e-4, 2.8e-10, 3.9e-12, 2e-13 at N = 128,
/// eps = 0.055, 0.08, 0.15, 0.19, 0.25; flat 3.5e-6 at eps = 0.055, 8.5e-5 at N = 256, eps = 0.01). Below eps/l =
/// mapped_separable_fine_grid_eps_max and n eps/l = mapped_separable_fine_grid_n_eps (n = 0: the first test alone) it
/// takes the windowed scheme's fine grid instead (its separable terms split globally there, as in mixed spectra):
/// 3e-13 ... 6e-12 (flat, kl/mu = 3500 ... 1e4), 1e-13 ... 9e-13 (parabolic) at N = 192 ... 320 (docs/method.md
/// section 6, round 12). Above, the n nodes are the more accurate (their rounding is smaller).
inline constexpr double mapped_separable_fine_grid_eps_max = 0.2, mapped_separable_fine_grid_n_eps = 32.0;
bool mapped_separable_uses_fine_grid(const LayerParameters& p, double half_length = 1.0, int n = 0);
inline constexpr double mapped_separable_mu_min = 0.25, mapped_separable_noise_ratio = 10.0;
/// Whether the sine-mapped flat rows take the fine-grid (windowed) scheme: for mu < 1 as above, for every mu_i >= 1 on
/// thin layers (mapped_separable_uses_fine_grid; n as there).
bool mapped_flat_uses_window(const LayerParameters& p, double half_length = 1.0, int n = 0);
/// Thin layers (eps/l < fine_grid_eps_max, Chebyshev nodes): the regular part R of the kernel is analytic only
/// in |Im w| < ~2 eps, so its Gauss–Chebyshev rule on the n nodes errs like exp(-4 n eps) (9e-4 at eps = 0.01,
/// n = 256, measured). It is then integrated against the degree-(n-1) interpolant of Phi on a fine grid of
/// fine_grid_size points (zeros of T_M): fine_points_per_eps/eps, for mu < 1 also fine_points_per_mu/mu (the C^8
/// remainder of the windowed split, capped), at least 2n, rounded up to a power of 2. The windowed split (mu < 1)
/// always uses the fine grid.
inline constexpr double fine_grid_eps_max = 0.2, fine_points_per_eps = 16.0, fine_points_per_mu = 96.0;
/// The mu term is capped (cost ~ n M): below mu = 96/16384 ~ 0.006 the windowed remainder is resolved less well.
inline constexpr double fine_grid_mu_cap = 16384.0;
int fine_grid_size(int n, double eps, double mu);
bool uses_fine_grid(const LayerParameters& p, double half_length = 1.0);
/// The fine grid of the sine-mapped windowed split (mu < 1): fine_grid_size and windowed_fine_size, and for the edge
/// layer of width ~mu/(kl l) at the edges p sqrt(kl l/mu) points (capped): the flat punch's rows p = 36 rounded up to
/// 2^k {1, 5/4, 3/2, 7/4}; the parabolic punch's derivative rows (derivative = true) p = 32 rounded up to a power of
/// 2, as before (their Cauchy part needs the margin: at mu = 0.03, kl = 1e3, n = 128 6144 points gave 2.2e-12 against
/// 4.7e-13 with 8192). Flat, measured on the flat map (135 cases, kl = 1e3): N = 256 all <= 1e-12 (worst 3.1e-13) as
/// with p = 32 and powers of 2, 12% fewer samples at mu = 0.03 (at mu = 0.1 both give 4096); with p = 32 here the N = 96 estimate solve
/// erred up to 7x more at mu = 0.03.
inline constexpr double mapped_fine_points_per_layer = 32.0, mapped_flat_fine_points_per_layer = 36.0,
                        mapped_fine_grid_cap = 32768.0;
/// The points a at which the sine-mapped windowed flat rows (fine grid m) sample the kernel, which they carry to the
/// m points by its Chebyshev interpolant (a coarser grid where the edge layer sets m: at mu = 0.1, kl = 1e3, n = 256,
/// a = 1280 and m = 4096). The kernel's scales: windowed_fine_points_per_mu/mu (the remainder, C^8 on the scale mu),
/// fine_points_per_eps/eps (the regular part), 2n; and at least (kl/kernel_sample_kl_per_sqrt_point)^2, at most m,
/// rounded up to 2^k {1, 5/4, 3/2, 7/4}: the samples are kl-sized with relative rounding, which the interpolant
/// averages over a points instead of m, so it grows like kl/sqrt(a). Measured (flat punch, N = 256, against the
/// samples at every fine point): kl = 1e3: P, e moved by at most 2.2e-13 on the flat map's mu < 1 rows (the same
/// with 96/mu and 64/mu points), 3.2e-13 on a second grid (its largest error 2.6e-13, 2.7e-13 before);
/// kl = 3e3 with a = 3072: 6.2e-13, hence 30 (kl = 3e3 then keeps m points). Measured with the kernel's own samples;
/// they now come from a table of the smooth part (SmoothPartTable, windowed_samples.hpp), whose errors at N = 224 ...
/// 320 have the same rms within 12% (47 cases at kl 1e3 ... 1e4, docs/method.md section 6, round 21).
/// The parabolic punch's derivative rows use mapped_derivative_sample_size: with the flat rows' window their remainder
/// is C^7 with amplitude ~kl/mu, and coarser samples moved a, gamma, e, g by 1e-12 ... 4e-11 at mu = 0.03 ... 0.1
/// (with 3x the flat requirements, 2e-13). Its indentation's 32 flat rows use this one (within the parabolic
/// estimates' floor of 3e-13).
inline constexpr double kernel_sample_kl_per_sqrt_point = 30.0;
int mapped_kernel_sample_size(int n, const LayerParameters& p, double half_length, int m);
/// The same for the derivative rows (contact zone [-1, 1]) when every term is windowed: they split with the flatter
/// window chi_12 (windowed_expm1_derivative_pair, power 12: a C^11 remainder), whose edge at |s| ~ 1.5 is on a scale
/// ~mu/8, hence mapped_derivative_points_per_mu/mu in place of the flat rows' 48/mu. Measured (parabolic, N = 256,
/// kappa 1.8 and 3, eps 0.01 ... 10, mu 0.03 ... 0.9, kl 10 and 1e3; against every fine point with chi): at most
/// 4.5e-13 apart but for eps = 0.01, mu = 0.03 (3.3e-12, where gamma and e carry ~1e-11 of rounding); 96/mu moved those
/// by 2e-11 (and power 16: 2e-8 at kl = 10, its edge too steep for the fine grid). From eps = 0.25 (l = 1) without the
/// flat rows' (kl/30)^2 (derivative_rows_kl_noise_eps_max).
inline constexpr double mapped_derivative_points_per_mu = 144.0;
/// Below this eps the derivative rows keep the flat rows' (kl/30)^2 samples. At kl = 1e4 that term had them sample every
/// fine point (16384 at mu = 0.1). Dropping it, measured as the scatter of a, gamma, e, g over N = 192, 256, 320, 384
/// against the old samples' (kl 3e3 ... 1e4, mu 0.1 ... 0.5): from eps = 0.25 at most 9.6e-14 (2.5e-14 before; kappa =
/// 1, eps = 0.25, mu = 0.1; estimates >= 3e-13; 8 cases, kappa 1 ... 3), and over 21 more cases at N = 128, 256, 384
/// (kappa 1 ... 3, eps 0.25 ... 5, mu 0.027 ... 0.53, kl 1045 ... 1e4) the values moved by at most 1.3e-13 (N = 128;
/// 7.1e-14 at N = 256, both kappa = 1, eps = 0.25, mu = 0.1, kl = 1e4). Below it the rounding is amplified by the
/// thin layer's stiffness (round 10): at kappa = 1 the scatter rose past the estimate (eps = 0.1, mu = 0.1, kl = 1e4:
/// 1.4e-12 against 2.2e-13 and an estimate of 1.1e-12; eps = 0.03: 4.4e-11 against 7e-12). The warm solve at kappa =
/// 1.8, eps = 0.25, mu = 0.1, kl = 1e4, N = 256: 325 -> 130 ms.
inline constexpr double derivative_rows_kl_noise_eps_max = 0.25;
/// The split derivative rows (every term windowed, the kernel sampled coarsely) take their scale-mu samples by the
/// density the Chebyshev zeros have within split_row_margin_per_mu mu of the row's point (the window's edge is at
/// |v| ~ 1.5 mu ... 2.2 mu): a row nearer the zone's edges samples fewer, by that density in quarter octaves
/// (split_derivative_row_sample_size in collocation_matrix.cpp).
inline constexpr double split_row_margin_per_mu = 3.0;
int mapped_derivative_sample_size(int n, const LayerParameters& p, int m);
/// The sine-mapped derivative rows whose window meets an edge of the contact take its log part exact in c
/// (mapped_window_rows.hpp) instead of on the fine grid in x, where that converged only algebraically in the grid's size
/// (the interpolated Phi is smooth in c, like sqrt(1 - x) in x), from kl/mu = exact_edge_min_kl_over_mu, at every n (the
/// estimate's levels share one discretization). On 70 audit cases at N = 128 against Chebyshev N = 2048: from 3e3 the
/// errors fell up to 80x, but the estimates (3 d(7n/8)) less (5 more over 100x the error) and warm solves cost 10 ... 65%
/// more; from 5e4 one estimate below its error fixed (kappa 1, eps 0.25, mu 0.2, kl 1e4: 1.2e-12 under 5e-13 -> 3.5e-13
/// under 1.5e-12), none more loose, 15% faster at kl/mu = 1e5 (docs/method.md section 6, round 16). N = 256: unchanged.
inline constexpr double exact_edge_min_kl_over_mu = 5e4;
bool derivative_rows_exact_edges(const LayerParameters& p);
/// Whether the n-point sine-mapped flat matrix (or its rows) interpolates kernel samples: the windowed split
/// (mapped_flat_uses_window) with mapped_kernel_sample_size below the fine grid.
bool mapped_flat_interpolates_kernel(int n, const LayerParameters& p, double half_length = 1.0);
int mapped_fine_grid_size(int n, const LayerParameters& p, double half_length = 1.0, bool derivative = false);
/// Throws InvalidParameter unless 0 < half_length <= 1 and the kernel's tables cover |w| <= 2 half_length.
void require_contact_zone(const KernelTable& kernel, double half_length);
/// N x N matrix A with A Phi = N g for the nodal values Phi_n = Phi(x_n) (eq 3.7), on a contact
/// zone of half-length `half_length` <= 1 (in units of the base half-width a; the kernel depends on
/// xi - x only, so the zone's centre does not matter): the zone is mapped to [-1, 1], w = l (s - r),
/// and K(l v) = -ln|v| + ln(eps/l) + F(l v). Requires kernel.w_max() >= 2 half_length.
Eigen::MatrixXd flat_punch_matrix(const KernelTable& kernel, int n, Variant variant, double half_length = 1.0);

/// The same equation collocated at the n Gauss–Lobatto nodes c_k (n >= 3) of the sine-mapped variable
/// (x = sin(pi c/2), sine_map.hpp) for the unknowns Phi_j = Phi(x_j): A Phi = g, where
///   (1/pi) int phi K dxi = (1/2) int_{-1}^{1} Phi(x(c')) K(x(c') - x) dc'
/// and K(l v) = (kl e^{l v/mu} - 1 - kl) ln|v| + R(l v) + ln l (kl e^{l v/mu} - 1 - kl) as in the
/// separable split: A_kj = (1/2)[(kl e_kj - 1 - kl) L_kj + w_j (R_kj + ln l (kl e_kj - 1 - kl))].
/// Geometric in n also across the edge layer; mu >= separable_mu_min or kl = 0.
/// With beta > 0 the nodes are c_k of the stretched map (EdgeMap) and column j carries h'(c_j).
Eigen::MatrixXd sine_mapped_flat_punch_matrix(const KernelTable& kernel, int n, double half_length = 1.0,
                                              double beta = 0.0);
/// The rows of sine_mapped_flat_punch_matrix at the nodes `rows` (indices 0..n-1): with the windowed split only
/// those rows' fine-grid samples are computed.
Eigen::MatrixXd sine_mapped_flat_punch_rows(const KernelTable& kernel, int n, const std::vector<int>& rows,
                                            double half_length = 1.0, double beta = 0.0);
/// The parabolic punch's indentation rows (its g0 needs a few rows of the flat matrix on [-1, 1], not the matrix): with
/// the windowed split on the derivative rows' fine grid where those take one (sine_mapped_derivative_matrix) of at least
/// the flat rows' own size, so that both use one interpolation matrix (a cold solve builds one m x n matrix, not two:
/// 25 MB fewer at eps = 0.25, mu = 0.1, kl = 1e4, N = 256, m = 16384 against 12288), and from eps =
/// derivative_rows_kl_noise_eps_max without the flat rows' (kl/30)^2 samples: g is an average over the rows and kept
/// its digits (scatter over N = 192 ... 384 at most 9.3e-15, 1.8e-15 before, on the 8 cases of the derivative rows'
/// measurement; estimates >= 3e-13). Otherwise sine_mapped_flat_punch_rows.
Eigen::MatrixXd sine_mapped_indentation_rows(const KernelTable& kernel, int n, const std::vector<int>& rows, double beta);
/// The quadrature of int phi dxi and int phi xi dxi (xi in the zone's variable) over the nodal Phi that is consistent
/// with sine_mapped_flat_punch_matrix: with the separable split its Lobatto rule (the matrix's Nystrom weights), with
/// the windowed split the fine grid's exact integral of the interpolant the matrix integrates, (pi/m) sum_q
/// ell_j(x_q) (times x_q). The Lobatto rule is not exact for that interpolant when the map is stretched (beta > 0):
/// the force then answered to the matrix's edge modes (its condition for P 1e5 against 2e2, measured at eps = 1,
/// mu = 0.1, kl = 1e3, n = 256), whose rounding moved P by ~1e-15 kl (4.3e-12 there; 3.8e-15 with these weights).
struct NodalQuadrature {
    std::vector<double> weight, moment;
};
NodalQuadrature sine_mapped_flat_punch_quadrature(const KernelTable& kernel, int n, double half_length = 1.0,
                                                  double beta = 0.0);
/// The x-derivative of the same equation at the m collocation points of sine_mapped_derivative_rows
/// (contact zone [-1, 1]): the m x n matrix D with sum_j D_kj Phi_j = d/dx (1/pi) int phi K dxi at x_k.
/// With K = a(w) ln|w| + R(w), a = kl e^{w/mu} - 1 - kl, w = xi - x:
///   D_kj = -(1/2) h'_j [a(w_kj) C_kj + a'(w_kj) L_kj + w_j R'(w_kj)],
/// C, L the Cauchy and log rows, R' = -H - kl expm1(w/mu)/w (H: KernelTable::derivative_regular_pair).
/// For the parabolic punch (section 4): g'(x) = gamma - x needs no edge values. mu >= separable_mu_min or kl = 0.
Eigen::MatrixXd sine_mapped_derivative_matrix(const KernelTable& kernel, int n, double beta = 0.0);
}  // namespace punchkit
