#include "punchkit/layer_symbol.hpp"

#include <cmath>

#include "spectral/kernel/layer_symbol_impl.hpp"

namespace punchkit {

double layer_symbol(double u, double kappa) {
    if (u < 0) return -layer_symbol(-u, kappa);
    if (u > 1.0) return 1.0 - one_minus_layer_symbol(u, kappa);
    return u * layer_symbol_over_u(u, kappa);
}

double one_minus_layer_symbol(double u, double kappa) { return detail::one_minus_layer_symbol(u, kappa); }

double layer_symbol_over_u(double u, double kappa) { return detail::layer_symbol_over_u(u, kappa); }

double layer_symbol_remainder(double u, double kappa) { return detail::layer_symbol_remainder(u, kappa); }

double layer_symbol_strip(double kappa) {
    // Solve f(y) = 2 kappa cos 2y + kappa^2 + 1 - 4 y^2 = 0 on (0, pi/2) by bisection + Newton.
    auto f = [kappa](double y) { return 2.0 * kappa * std::cos(2.0 * y) + kappa * kappa + 1.0 - 4.0 * y * y; };
    double lo = 0.0, hi = 1.5707963267948966;  // f(lo) > 0, f(hi) < 0
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace punchkit
