#include "punchkit/layer_symbol.hpp"

#include <cmath>

namespace punchkit {
namespace {

// (sinh x - x)/x for x >= 0, accurate also for small x.
double sinh_minus_x_over_x(double x) {
    if (x < 0.5) {
        const double x2 = x * x;
        double term = x2 / 6.0, sum = term;
        for (int n = 2; n < 12; ++n) {
            term *= x2 / ((2.0 * n) * (2.0 * n + 1.0));
            sum += term;
        }
        return sum;
    }
    return (std::sinh(x) - x) / x;
}

// tanh(u)/u for u >= 0.
double tanh_over_u(double u) {
    if (u < 1e-4) return 1.0 - u * u / 3.0;
    return std::tanh(u) / u;
}

}  // namespace

double layer_symbol(double u, double kappa) {
    if (u < 0) return -layer_symbol(-u, kappa);
    if (u > 1.0) return 1.0 - one_minus_layer_symbol(u, kappa);
    return u * layer_symbol_over_u(u, kappa);
}

double one_minus_layer_symbol(double u, double kappa) {
    u = std::fabs(u);
    const double e2 = std::exp(-2.0 * u);
    const double num = e2 * (2.0 * kappa * e2 + kappa * kappa + (1.0 + 2.0 * u) * (1.0 + 2.0 * u));
    const double den = kappa * (1.0 + e2 * e2) + (kappa * kappa + 1.0 + 4.0 * u * u) * e2;
    return num / den;
}

double layer_symbol_over_u(double u, double kappa) {
    u = std::fabs(u);
    if (u > 1.0) return (1.0 - one_minus_layer_symbol(u, kappa)) / u;
    // (2 kappa sinh 2u - 4u)/u = 4 (kappa - 1) + 4 kappa (sinh 2u - 2u)/(2u)
    const double num = 4.0 * (kappa - 1.0) + 4.0 * kappa * sinh_minus_x_over_x(2.0 * u);
    const double den = 2.0 * kappa * std::cosh(2.0 * u) + kappa * kappa + 1.0 + 4.0 * u * u;
    return num / den;
}

double layer_symbol_remainder(double u, double kappa) {
    u = std::fabs(u);
    if (u <= 1.0) return layer_symbol_over_u(u, kappa) - tanh_over_u(u);
    // (1 - tanh u) - (1 - L(u)), both exponentially small and computed directly.
    const double e2 = std::exp(-2.0 * u);
    const double one_minus_tanh = 2.0 * e2 / (1.0 + e2);
    return (one_minus_tanh - one_minus_layer_symbol(u, kappa)) / u;
}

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
