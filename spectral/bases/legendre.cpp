#include "spectral/bases/legendre.hpp"

#include <algorithm>
#include <cmath>

#include "punchkit/errors.hpp"

namespace punchkit {

namespace {

double xlogx(double v) { return v == 0.0 ? 0.0 : v * std::log(std::fabs(v)); }

}  // namespace

std::vector<long double> legendre_values(long double c, int n) {
    std::vector<long double> p(n);
    long double p0 = 1.0L, p1 = c;
    for (int k = 0; k < n; ++k) {
        p[k] = p0;
        const long double p2 = ((2.0L * k + 3.0L) * c * p1 - (k + 1.0L) * p0) / (k + 2.0L);
        p0 = p1;
        p1 = p2;
    }
    return p;
}

// Q_0..Q_n at z = 1 + d > 1 (decaying: ratios Q_m/Q_{m-1} by backward recurrence from the asymptotic ratio 1/rho).
// Near z = 1 the recurrence is nearly neutral for m < 1/acosh(z) and rounding accumulates over the
// ~20/acosh(z) steps (3e-13 at z - 1 = 2e-6 in double), hence extended precision.
// Q_0 = (1/2) log1p(2/d) with d given (not recomputed from z): an inconsistent pair costs ~1e-16/d near
// the edge.
std::vector<long double> legendre_q_outside(long double d, int n) {  // z = 1 + d, d > 0
    const long double zl = 1.0L + d;
    const double a = static_cast<double>(std::acosh(zl));
    const long extra = std::min(4000000L, static_cast<long>(std::ceil(20.0 / a)) + 10);
    long double r = std::exp(-static_cast<long double>(a));  // r_{M+1}
    std::vector<long double> ratio(n + 1);
    for (long m = n + extra; m >= 1; --m) {
        r = m / ((2.0L * m + 1.0L) * zl - (m + 1.0L) * r);
        if (m <= n) ratio[m] = r;
    }
    std::vector<long double> q(n + 1);
    q[0] = 0.5L * std::log1p(2.0L / d);
    for (int m = 1; m <= n; ++m) q[m] = q[m - 1] * ratio[m];
    return q;
}

// Ferrers' Q_0..Q_n on (-1, 1) by forward recurrence (stable on the cut). Near +-1 and for m < 1/acos|x|,
// Q_m ~ ln(2/(m acos|x|)) while the moments need Q_{m+1} - Q_{m-1} ~ 1/m: extended precision keeps
// the cancellation (~4m ulps in double) below double rounding.
std::vector<long double> legendre_q_inside(double x, int n) {
    std::vector<long double> q(n + 1);
    const long double xl = x;
    q[0] = std::atanh(xl);
    if (n >= 1) q[1] = xl * q[0] - 1.0L;
    for (int m = 1; m < n; ++m) q[m + 1] = ((2.0L * m + 1.0L) * xl * q[m] - m * q[m - 1]) / (m + 1.0L);
    return q;
}

// int_{-1}^{1} P_m(t) ln|z - t| dt, m < n, in extended precision (see legendre_log_moments).
std::vector<long double> legendre_log_moments_extended(double z, int n) {
    std::vector<long double> mu(n);
    const double az = std::fabs(z);
    mu[0] = xlogx(z + 1.0) - xlogx(z - 1.0) - 2.0;
    if (n == 1) return mu;
    if (az == 1.0) {  // int P_m(t) ln(1 - t) dt = -2/(m (m+1)); mu_m(-1) = (-1)^m mu_m(1)
        for (int m = 1; m < n; ++m) mu[m] = (z < 0 && (m % 2) ? 2.0L : -2.0L) / (m * (m + 1.0L));
        return mu;
    }
    const std::vector<long double> q = az < 1.0 ? legendre_q_inside(z, n) : legendre_q_outside(az - 1.0, n);
    for (int m = 1; m < n; ++m) {
        const long double v = 2.0L * (q[m + 1] - q[m - 1]) / (2.0L * m + 1.0L);
        mu[m] = (z < -1.0 && (m % 2)) ? -v : v;  // mu_m(-z) = (-1)^m mu_m(z)
    }
    return mu;
}


std::vector<double> legendre_log_moments(double z, int n) {
    require_finite("z", z);
    if (n < 1) throw InvalidParameter("n", n, ">= 1");
    const std::vector<long double> mu = legendre_log_moments_extended(z, n);
    return std::vector<double>(mu.begin(), mu.end());
}

double legendre_evaluate(const std::vector<double>& a, double c) {
    double p0 = 1.0, p1 = c, s = 0.0;
    for (std::size_t m = 0; m < a.size(); ++m) {
        s += a[m] * p0;
        const double p2 = ((2.0 * m + 3.0) * c * p1 - (m + 1.0) * p0) / (m + 2.0);
        p0 = p1;
        p1 = p2;
    }
    return s;
}

}  // namespace punchkit
