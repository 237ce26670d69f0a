#include "spectral/kernel/extended_grid.hpp"

#include <cmath>

namespace punchkit {

ExtendedStencil extended_stencil(long double t) {
    // l_j = c_j prod_{i != j} (theta - i) from prefix and suffix products, c_j = 1/prod_{i != j} (j - i).
    constexpr int points = extended_stencil_points;
    static const std::array<long double, points> cardinal = [] {
        std::array<long double, points> c{};
        for (int j = 0; j < points; ++j) {
            long double d = 1.0L;
            for (int i = 0; i < points; ++i)
                if (i != j) d *= j - i;
            c[j] = 1.0L / d;
        }
        return c;
    }();
    const long double x = t / extended_grid_step;
    ExtendedStencil s;
    s.first = static_cast<long>(floorl(x)) - (points / 2 - 1);
    const long double theta = x - static_cast<long double>(s.first);
    std::array<long double, points> prefix, suffix;
    prefix[0] = suffix[points - 1] = 1.0L;
    for (int j = 1; j < points; ++j) prefix[j] = prefix[j - 1] * (theta - (j - 1));
    for (int j = points - 2; j >= 0; --j) suffix[j] = suffix[j + 1] * (theta - (j + 1));
    for (int j = 0; j < points; ++j) s.weight[j] = cardinal[j] * prefix[j] * suffix[j];
    return s;
}

}  // namespace punchkit
