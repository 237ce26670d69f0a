#include "spectral/kernel/uniform_grid.hpp"

#include <cmath>

namespace punchkit {
namespace {
// c_j = 1 / prod_{i != j} (j - i) for the nodes 0..P-1.
constexpr std::array<double, UniformGrid::points> cardinal_constants() {
    std::array<double, UniformGrid::points> c{};
    for (int j = 0; j < UniformGrid::points; ++j) {
        double d = 1.0;
        for (int i = 0; i < UniformGrid::points; ++i)
            if (i != j) d *= (j - i);
        c[j] = 1.0 / d;
    }
    return c;
}
constexpr auto cardinal = cardinal_constants();
}  // namespace

UniformGrid::Stencil UniformGrid::stencil(double t) const {
    // Lagrange weights l_j(theta) = c_j prod_{i != j} (theta - i) from prefix and suffix products:
    // no divisions, exact at the nodes.
    Stencil s;
    const double x = t * inv_step_;
    const long k = static_cast<long>(std::floor(x));
    s.first = k - (points / 2 - 1);
    if (s.first < first_) s.first = first_;
    if (s.first + points - 1 > last_) s.first = last_ - points + 1;
    const double theta = x - static_cast<double>(s.first);
    std::array<double, points> prefix, suffix;
    prefix[0] = 1.0;
    for (int j = 1; j < points; ++j) prefix[j] = prefix[j - 1] * (theta - (j - 1));
    suffix[points - 1] = 1.0;
    for (int j = points - 2; j >= 0; --j) suffix[j] = suffix[j + 1] * (theta - (j + 1));
    for (int j = 0; j < points; ++j) s.weight[j] = cardinal[j] * prefix[j] * suffix[j];
    return s;
}

}  // namespace punchkit
