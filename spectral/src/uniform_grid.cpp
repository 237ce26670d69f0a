#include "punchkit/uniform_grid.hpp"

#include <cmath>

namespace punchkit {
namespace {
// Barycentric weights of equispaced nodes 0..P-1: lambda_j = (-1)^j C(P-1, j) (up to a common factor).
constexpr std::array<double, UniformGrid::points> barycentric() {
    std::array<double, UniformGrid::points> l{};
    double c = 1.0;
    for (int j = 0; j < UniformGrid::points; ++j) {
        l[j] = (j % 2 ? -c : c);
        c = c * (UniformGrid::points - 1 - j) / (j + 1);
    }
    return l;
}
constexpr auto lambda = barycentric();
}  // namespace

UniformGrid::Stencil UniformGrid::stencil(double t) const {
    Stencil s;
    const double x = t / step_;
    long k = static_cast<long>(std::floor(x));
    s.first = k - (points / 2 - 1);
    if (s.first < first_) s.first = first_;
    if (s.first + points - 1 > last_) s.first = last_ - points + 1;
    const double theta = x - static_cast<double>(s.first);  // position within the stencil, in [0, P-1]
    double sum = 0.0;
    for (int j = 0; j < points; ++j) {
        const double d = theta - j;
        if (d == 0.0) {  // exactly on a node
            s.weight.fill(0.0);
            s.weight[j] = 1.0;
            return s;
        }
        s.weight[j] = lambda[j] / d;
        sum += s.weight[j];
    }
    for (double& w : s.weight) w /= sum;
    return s;
}

}  // namespace punchkit
