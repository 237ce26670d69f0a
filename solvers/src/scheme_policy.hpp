#pragma once
// The solvers' automatic scheme choice (Nodes::automatic) and its measured thresholds: which collocation
// nodes and which stretching a parameter set gets. Solver policy, kept out of the assembly.
#include "punchkit/parameters.hpp"
#include "punchkit/schemes.hpp"

namespace punchkit {

// ---- flat punch (and the unilateral flat punch's zones of half-length l)
/// From this kl l/mu on (mu >= separable_mu_min, spectral/assembly/collocation_matrix.hpp) the spectral
/// variant collocates in the sine-mapped variable (spectral/bases/edge_map.hpp): the solution has an edge layer of width ~mu/(kl l), which Chebyshev
/// nodes in x resolve only with n ~ 16 sqrt(kl l/mu) (n ~ 2000 at kl/mu = 1e4), the mapped nodes
/// to 12+ digits at n = 128 up to kl/mu = 1e4 (measured; docs/method.md §4). Below 150 the
/// Chebyshev nodes converge faster (measured crossover 150–200 at n = 64).
inline constexpr double sine_map_min_kl_over_mu = 150.0;
/// With mu < 1 (windowed split; on sine-mapped nodes the part beyond the exact log on a fine grid in x:
/// collocation_matrix.hpp) n Chebyshev nodes resolve the edge layer from n ~ 8 sqrt(kl l/mu) (measured at n = 256:
/// 1e-15 at kl/mu = 1e3, 1.6e-11 at 3e3, 4.3e-10 at 3.3e3), the mapped nodes reach ~1e-15 kl (docs/method.md §6):
/// below that n the mapped nodes are used; without n from kl l/mu = windowed_sine_map_min_kl_over_mu.
inline constexpr double windowed_chebyshev_n_per_sqrt_ratio = 8.0, windowed_sine_map_min_kl_over_mu = 2000.0;
/// The parabolic punch with mu < 1 takes the mapped nodes at every n up to parabolic_sine_map_max_n, not only below
/// n = 8 sqrt(kl/mu) as the flat punch: there the Chebyshev-node windowed split carries rounding noise of
/// ~3e-15/(min(eps, 1) mu) (its exact log part and its remainder cancel terms of size (kl/mu) mu |ln mu|) and costs more
/// (measured, N = 256, one thread, warm, kl/mu <= 1e3: eps = 0.05, mu = 0.1, kl = 100 39 -> 23 ms; eps = 0.01, mu = 0.1,
/// kl = 10 316 -> 42 ms; 18 cases eps = 0.01 ... 0.1, mu = 0.1 ... 0.5, kl = 10, 100: worst error 1.9e-12 -> 1.4e-13
/// against mapped N = 512; docs/method.md section 6, round 10).
/// The parabolic punch's Chebyshev-node windowed split samples the scale mu on at most 2048 points per direction
/// (64/mu, parabolic_system.cpp): below mu = 1/32 it does not resolve it (measured at N = 256, mu = 0.01, kl = 10:
/// 3.7e-3 ... 0.7 against a reference, with honest estimates), while the mapped scheme's fine grid does (N = 128, 192,
/// 256 agree to 5e-16). Below this mu the parabolic punch takes the mapped nodes at every n it allows, up to
/// 2 parabolic_sine_map_max_n (at eps = mu = 0.01, kl = 1e3, n = 1024: mapped 4.5e-12 in 23 s, Chebyshev 3.6e-4 in 5 s).
inline constexpr double parabolic_windowed_chebyshev_mu_min = 1.0 / 32.0;
/// The tanh stretching (EdgeMap) of the sine-mapped scheme: beta = log10(kl l/mu) - 2, in [0, 3]
/// (measured best at N = 64..128: beta ~ 1 at kl/mu = 1e3, 1.5-2 at 3e3, 2 at 1e4; docs/method.md).
inline constexpr double sine_map_stretch_from = 100.0, sine_map_beta_per_decade = 1.0, sine_map_max_beta = 3.0;
/// Automatic nodes on a thin layer: the sine-mapped scheme integrated the regular part (scale eps) on its n nodes
/// (measured at N = 256, eps = 0.01, mu = 1, kl = 1e3: flat 7.4e-5, parabolic 8.5e-2), the Chebyshev-node scheme on
/// the fine grid (2e-14, 1e-14; at kl/mu = 3e3 6.5e-14, 2e-14). So below eps/l = 0.05 and up to kl l/mu = 3000
/// Chebyshev nodes were used at every n. Since the mapped scheme takes the fine grid on thin layers too (below
/// n eps/l = 32: mapped_separable_uses_fine_grid, collocation_matrix.hpp) the edge layer decides, as with mu < 1:
/// n Chebyshev nodes resolve it from n ~ 5.7 sqrt(kl l/mu) (round 22, 96 cases each punch, kappa 1, 1.8, 3, eps
/// 0.01 ... 0.049, mu 1 and 10, against Chebyshev n = 2048; kappa >= 1.8: at n = 128 flat and parabolic 5.9e-16 ...
/// 6.5e-14 up to kl/mu = 500, 7.2e-9 ... 1.7e-7 at 1e3, up to 7.7e-3 at 3e3; at n = 256 up to 9e-14 at 2e3, 5e-11 ...
/// 5.5e-10 at 3e3; the mapped nodes 5.1e-15 ... 8.7e-13 at n = 128 at every kl/mu; at kappa = 1 both sit at the thin
/// layer's rounding, ~1e-9). So Chebyshev nodes while n >= 6 sqrt(kl l/mu) (without n: up to kl l/mu = 3000),
/// where they are one or two digits closer (N = 128, kl/mu = 150: 9e-16 against 2.8e-13), the mapped nodes below.
inline constexpr double thin_layer_chebyshev_eps_max = 0.05, thin_layer_chebyshev_max_kl_over_mu = 3000.0,
                        thin_layer_chebyshev_n_per_sqrt_ratio = 6.0;
/// Whether a thin layer keeps Chebyshev nodes at n (0: unknown) on a zone of half-length l.
bool thin_layer_on_chebyshev_nodes(const LayerParameters& p, double half_length = 1.0, int n = 0);
/// Whether the spectral variant uses the sine-mapped scheme on a zone of half-length l.
/// n: the number of nodes (0: unknown), which decides for mu < 1 and for thin layers.
bool uses_sine_map(Variant v, const LayerParameters& p, double half_length = 1.0, Nodes nodes = Nodes::automatic,
                   int n = 0);
/// "paper", "separable", "sine-mapped", "windowed" or "elastic" (kl = 0: nothing to split). Without n: the rules that
/// depend on n (mu < 1, thin layers) take their n-free form; a solution's `scheme` names what ran.
const char* singular_scheme(Variant v, const LayerParameters& p, double half_length = 1.0,
                            Nodes nodes = Nodes::automatic);
/// The stretching the sine-mapped scheme uses on a zone of half-length l (EdgeMap::beta).
double sine_map_beta(const LayerParameters& p, double half_length = 1.0);

// ---- parabolic punch
/// From this kl/mu on (mu >= 1) the automatic nodes are sine-mapped: measured crossover of the two schemes
/// against the orthogonal-polynomial method at n = 2048 (docs/method.md §4): at kl/mu = 200 the mapped
/// scheme is better for n <= 64 (2e-10 against 2e-9), at 300 for n <= 96, both ~1e-14 at n = 128.
inline constexpr double parabolic_sine_map_min_kl_over_mu = 300.0;
/// Automatic nodes are sine-mapped only up to this n: its set-up is O(n^3) partly in extended precision
/// (whole solve with estimate at kl/mu = 1e4: 1.1 s at n = 512, 10.5 s at 1024, measured), while from
/// n = 1024 the orthogonal-polynomial method has converged over the whole box (kl/mu = 1e4: 1.3e-14 at
/// n = 1024 against n = 4096, 0.3 s). Forced sine-mapped nodes allow n <= 2 * this.
inline constexpr int parabolic_sine_map_max_n = 512;
/// Whether n modes use the sine-mapped scheme (throws InvalidParameter for forced nodes that cannot).
bool parabolic_uses_sine_map(Variant v, const LayerParameters& p, Nodes nodes = Nodes::automatic, int n = 0);
/// The tanh stretching of the parabolic punch's sine-mapped scheme: the flat punch's log10(kl/(100 mu)) below
/// kl/mu = 1e3, then 1 + 2 log10(kl/(1000 mu)) up to 2.5 (measured best at n = 128: 1 at kl/mu = 1e3, 1.7 at
/// 2e3, 1.5-2 at 3e3, 2-2.5 at 1e4; at kl/mu = 300, n = 64: 0.5 gives 4e-11, 1 gives 2e-10).
double parabolic_sine_map_beta(const LayerParameters& p);

}  // namespace punchkit
