#include "spectral/kernel/extended_grid.hpp"

namespace punchkit {
namespace {

// c_j = 1/prod_{i != j} (j - i), at compile time.
constexpr std::array<long double, extended_stencil_points> cardinal_weights() {
    std::array<long double, extended_stencil_points> c{};
    for (int j = 0; j < extended_stencil_points; ++j) {
        long double d = 1.0L;
        for (int i = 0; i < extended_stencil_points; ++i)
            if (i != j) d *= j - i;
        c[j] = 1.0L / d;
    }
    return c;
}
constexpr std::array<long double, extended_stencil_points> cardinal = cardinal_weights();

}  // namespace

// l_j = c_j prod_{i != j} (theta - i) from prefix and suffix products. The floor by a cast (floorl was a fifth of a
// thin-layer assembly's time).
ExtendedStencil extended_stencil(long double t) {
    constexpr int points = extended_stencil_points;
    const long double x = t / extended_grid_step;
    long whole = static_cast<long>(x);
    if (static_cast<long double>(whole) > x) --whole;
    ExtendedStencil s;
    s.first = whole - (points / 2 - 1);
    const long double theta = x - static_cast<long double>(s.first);
    std::array<long double, points> prefix, suffix;
    prefix[0] = suffix[points - 1] = 1.0L;
    for (int j = 1; j < points; ++j) prefix[j] = prefix[j - 1] * (theta - (j - 1));
    for (int j = points - 2; j >= 0; --j) suffix[j] = suffix[j + 1] * (theta - (j + 1));
    for (int j = 0; j < points; ++j) s.weight[j] = cardinal[j] * prefix[j] * suffix[j];
    return s;
}

}  // namespace punchkit
