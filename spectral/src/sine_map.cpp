#include "punchkit/sine_map.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "punchkit/errors.hpp"
#include "punchkit/gauss_rules.hpp"

namespace punchkit {

const SineMappedGrid& sine_mapped_grid(int n) {
    static std::map<int, SineMappedGrid> cache;
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    const QuadratureRule& r = gauss_legendre(n);
    SineMappedGrid g{r.node, r.weight, std::vector<double>(n), Eigen::MatrixXd(n, n)};
    for (int j = 0; j < n; ++j) {
        g.x[j] = std::sin(0.5 * M_PI * g.c[j]);
        double p0 = 1.0, p1 = g.c[j];
        for (int k = 0; k < n; ++k) {
            g.legendre(k, j) = p0;
            const double p2 = ((2.0 * k + 3.0) * g.c[j] * p1 - (k + 1.0) * p0) / (k + 2.0);
            p0 = p1;
            p1 = p2;
        }
    }
    return cache.emplace(n, std::move(g)).first->second;
}

namespace {

// Q_0..Q_n at z > 1 (decaying: ratios Q_m/Q_{m-1} by backward recurrence from the asymptotic ratio 1/rho).
// Near z = 1 the recurrence is nearly neutral for m < 1/acosh(z) and rounding accumulates over the
// ~20/acosh(z) steps (3e-13 at z - 1 = 2e-6 in double), hence extended precision.
std::vector<double> legendre_q_outside(double z, int n) {
    const double a = std::acosh(z);
    const long extra = std::min(4000000L, static_cast<long>(std::ceil(20.0 / a)) + 10);
    const long double zl = z;
    long double r = std::exp(-a);  // r_{M+1}
    std::vector<long double> ratio(n + 1);
    for (long m = n + extra; m >= 1; --m) {
        r = m / ((2.0L * m + 1.0L) * zl - (m + 1.0L) * r);
        if (m <= n) ratio[m] = r;
    }
    std::vector<double> q(n + 1);
    long double qm = std::atanh(1.0L / zl);
    q[0] = static_cast<double>(qm);
    for (int m = 1; m <= n; ++m) q[m] = static_cast<double>(qm *= ratio[m]);
    return q;
}

// Ferrers' Q_0..Q_n on (-1, 1) by forward recurrence (stable on the cut).
std::vector<double> legendre_q_inside(double x, int n) {
    std::vector<double> q(n + 1);
    q[0] = std::atanh(x);
    if (n >= 1) q[1] = x * q[0] - 1.0;
    for (int m = 1; m < n; ++m) q[m + 1] = ((2.0 * m + 1.0) * x * q[m] - m * q[m - 1]) / (m + 1.0);
    return q;
}

double xlogx(double v) { return v == 0.0 ? 0.0 : v * std::log(std::fabs(v)); }

double sinc(double u) { return u == 0.0 ? 1.0 : std::sin(u) / u; }

}  // namespace

std::vector<double> legendre_log_moments(double z, int n) {
    require_finite("z", z);
    if (n < 1) throw InvalidParameter("n", n, ">= 1");
    std::vector<double> mu(n);
    const double az = std::fabs(z);
    mu[0] = xlogx(z + 1.0) - xlogx(z - 1.0) - 2.0;
    if (n == 1) return mu;
    if (az == 1.0) throw InvalidParameter("z", z, "not +-1 for moments of degree >= 1");
    const std::vector<double> q = az < 1.0 ? legendre_q_inside(z, n) : legendre_q_outside(az, n);
    for (int m = 1; m < n; ++m) {
        const double v = 2.0 * (q[m + 1] - q[m - 1]) / (2.0 * m + 1.0);
        mu[m] = (z < -1.0 && (m % 2)) ? -v : v;  // mu_m(-z) = (-1)^m mu_m(z)
    }
    return mu;
}

double sine_map_log_remainder(double c, double cp) {
    const double d = cp - c, s = c + cp;
    const double near_diagonal = std::log(0.5 * M_PI * sinc(0.25 * M_PI * d));
    const double u = 2.0 - std::fabs(s);  // cos(pi s/4) = sin(pi u/4), u >= 0
    const double corner = std::log(0.25 * M_PI * sinc(0.25 * M_PI * u) / (4.0 - u));
    return near_diagonal + corner;
}

std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n) {
    static std::map<int, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex m;
    {
        std::lock_guard<std::mutex> lock(m);
        auto it = cache.find(n);
        if (it != cache.end()) return it->second;
    }
    const SineMappedGrid& g = sine_mapped_grid(n);
    Eigen::MatrixXd moments(n, n);  // row k: mu_m(c_k) + mu_m(2 - c_k) + mu_m(-2 - c_k), scaled by m + 1/2
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < n; ++k) {
        const std::vector<double> a = legendre_log_moments(g.c[k], n), b = legendre_log_moments(2.0 - g.c[k], n),
                                  c = legendre_log_moments(-2.0 - g.c[k], n);
        for (int j = 0; j < n; ++j) moments(k, j) = (a[j] + b[j] + c[j]) * (j + 0.5);
    }
    auto L = std::make_shared<Eigen::MatrixXd>(moments * g.legendre);
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) (*L)(k, j) = g.weight[j] * ((*L)(k, j) + sine_map_log_remainder(g.c[k], g.c[j]));
    std::lock_guard<std::mutex> lock(m);
    return cache.emplace(n, std::move(L)).first->second;
}

std::vector<double> legendre_coefficients(const SineMappedGrid& g, const Eigen::VectorXd& values) {
    const int n = static_cast<int>(g.c.size());
    std::vector<double> a(n);
    for (int m = 0; m < n; ++m) {
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += g.weight[j] * g.legendre(m, j) * values(j);
        a[m] = (m + 0.5) * s;
    }
    return a;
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
