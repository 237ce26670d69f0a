#pragma once
/// \file schemes.hpp
/// The discretization choices a user can make (solver options). Public API.
#include <string>

namespace punchkit {

/// The largest number of collocation points or modes any solver accepts (memory ~ 8 max_n^2 bytes per matrix).
inline constexpr int largest_n = 4096;

/// How the kernel's non-analytic part is discretized.
///  - paper:    eq (3.7) as written: A_kn = Lg_kn + ln eps + F(x_n - x_k). F contains
///              kl (e^{w/mu} - 1) ln|w/mu| (a w ln|w| point), so Gauss–Chebyshev quadrature of it
///              converges only algebraically.
///  - spectral: K = -(1+kl) ln|w| + kl e^{w/mu} ln|w| + R(w) with R analytic; the separable
///              e^{(xi - x)/mu} ln|xi - x| is the exact log operator applied to Phi e^{xi/mu}:
///              A_kn = (1 + kl - kl e^{(x_n - x_k)/mu}) Lg_kn + R(x_n - x_k). Geometric in N.
///              For mu < 1 (where the separable split multiplies by e^{2/mu}) the spectral variant
///              splits off only a windowed part (spectral/bases/windowed_log.hpp): algebraic of order ~10 in
///              N/mu instead of geometric, but uniform in mu.
enum class Variant { paper, spectral };
const char* to_string(Variant v);
Variant parse_variant(const std::string& s);  ///< "paper" | "spectral", else InvalidParameter naming "variant"

/// Collocation nodes of the spectral variant: automatic (sine-mapped from kl l/mu >= sine_map_min_kl_over_mu
/// when mu >= 1, on thin layers only below n = 6 sqrt(kl l/mu); for mu < 1 by n: solvers/src/scheme_policy.hpp),
/// or forced (for comparisons; sine_mapped needs mu >= 1 or kl = 0).
enum class Nodes { automatic, chebyshev, sine_mapped };
const char* to_string(Nodes m);
Nodes parse_nodes(const std::string& s);  ///< "auto" | "chebyshev" | "sine-mapped", else InvalidParameter

}  // namespace punchkit
