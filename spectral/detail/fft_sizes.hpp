#pragma once
// Private: FFT-friendly transform sizes shared by the fine grids (spectral/bases, spectral/assembly).
namespace punchkit::detail {

/// The least 2^k >= m with k >= 6, at most 2^30 (a double argument: no int overflow; callers cap far below).
inline int power_of_two_at_least(double m) {
    int p = 64;
    while (p < m && p < (1 << 30)) p *= 2;
    return p;
}

}  // namespace punchkit::detail
