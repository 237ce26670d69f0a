#pragma once
/// \file collocation_matrix.hpp
/// The Multhopp–Kalandiya collocation matrix of the flat punch (paper, eq 3.7) on the N zeros of
/// T_N, from the kernel tables (no quadrature per entry).
#include <Eigen/Dense>

#include "punchkit/kernel.hpp"

namespace punchkit {

/// How the kernel's non-analytic part is discretized.
///  - paper:    eq (3.7) as written: A_kn = Lg_kn + ln eps + F(x_n - x_k). F contains
///              kl (e^{w/mu} - 1) ln|w/mu| (a w ln|w| point), so Gauss–Chebyshev quadrature of it
///              converges only algebraically.
///  - spectral: K = -(1+kl) ln|w| + kl e^{w/mu} ln|w| + R(w) with R analytic; the separable
///              e^{(xi - x)/mu} ln|xi - x| is the exact log operator applied to Phi e^{xi/mu}:
///              A_kn = (1 + kl - kl e^{(x_n - x_k)/mu}) Lg_kn + R(x_n - x_k). Geometric in N.
///              For mu < 1 (where the separable split multiplies by e^{2/mu}) the spectral variant
///              splits off only a windowed part (see windowed_log.hpp): algebraic of order ~10 in
///              N/mu instead of geometric, but uniform in mu.
enum class Variant { paper, spectral };

/// Below this mu the spectral variant uses the windowed split instead of the separable one.
inline constexpr double separable_mu_min = 1.0;
/// From this kl l/mu on (mu >= separable_mu_min) the spectral variant collocates in the sine-mapped
/// variable (sine_map.hpp): the solution has an edge layer of width ~mu/(kl l), which Chebyshev
/// nodes in x resolve only with n ~ 16 sqrt(kl l/mu) (n ~ 2000 at kl/mu = 1e4), the mapped nodes
/// to 12+ digits at n = 128 up to kl/mu = 1e4 (measured; docs/method.md §4). Below 150 the
/// Chebyshev nodes converge faster (measured crossover 150–200 at n = 64).
inline constexpr double sine_map_min_kl_over_mu = 150.0;
/// The tanh stretching (EdgeMap) of the sine-mapped scheme: beta = log10(kl l/mu) - 2, in [0, 3]
/// (measured best at N = 64..128: beta ~ 1 at kl/mu = 1e3, 1.5-2 at 3e3, 2 at 1e4; docs/method.md).
inline constexpr double sine_map_stretch_from = 100.0, sine_map_beta_per_decade = 1.0, sine_map_max_beta = 3.0;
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
/// Automatic nodes on a thin layer: the sine-mapped scheme integrates the regular part (scale eps) on its n nodes
/// (measured at N = 256, eps = 0.01, mu = 1, kl = 1e3: flat 7.4e-5, parabolic 8.5e-2), the Chebyshev-node scheme on
/// the fine grid (2e-14, 1e-14; at kl/mu = 3e3 6.5e-14, 2e-14). So below eps/l = 0.05 and up to kl l/mu = 3000
/// Chebyshev nodes are used.
inline constexpr double thin_layer_chebyshev_eps_max = 0.05, thin_layer_chebyshev_max_kl_over_mu = 3000.0;
bool thin_layer_on_chebyshev_nodes(const LayerParameters& p, double half_length = 1.0);
/// Collocation nodes of the spectral variant: automatic (sine-mapped from kl l/mu >= sine_map_min_kl_over_mu
/// when mu >= separable_mu_min), or forced (for comparisons; sine_mapped needs mu >= 1 or kl = 0).
enum class Nodes { automatic, chebyshev, sine_mapped };
const char* to_string(Nodes m);
Nodes parse_nodes(const std::string& s);  ///< "auto" | "chebyshev" | "sine-mapped", else InvalidParameter
/// Whether the spectral variant uses the sine-mapped scheme on a zone of half-length l.
bool uses_sine_map(Variant v, const LayerParameters& p, double half_length = 1.0, Nodes nodes = Nodes::automatic);
/// "paper", "separable", "sine-mapped", "windowed" or "elastic" (kl = 0: nothing to split).
const char* singular_scheme(Variant v, const LayerParameters& p, double half_length = 1.0,
                            Nodes nodes = Nodes::automatic);

const char* to_string(Variant v);
Variant parse_variant(const std::string& s);  ///< "paper" | "spectral", else InvalidParameter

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
/// The x-derivative of the same equation at the m collocation points of sine_mapped_derivative_rows
/// (contact zone [-1, 1]): the m x n matrix D with sum_j D_kj Phi_j = d/dx (1/pi) int phi K dxi at x_k.
/// With K = a(w) ln|w| + R(w), a = kl e^{w/mu} - 1 - kl, w = xi - x:
///   D_kj = -(1/2) h'_j [a(w_kj) C_kj + a'(w_kj) L_kj + w_j R'(w_kj)],
/// C, L the Cauchy and log rows, R' = -H - kl expm1(w/mu)/w (H: KernelTable::derivative_regular_pair).
/// For the parabolic punch (section 4): g'(x) = gamma - x needs no edge values. mu >= separable_mu_min or kl = 0.
Eigen::MatrixXd sine_mapped_derivative_matrix(const KernelTable& kernel, int n, double beta = 0.0);
/// The stretching the sine-mapped scheme uses on a zone of half-length l (EdgeMap::beta).
double sine_map_beta(const LayerParameters& p, double half_length = 1.0);

}  // namespace punchkit
