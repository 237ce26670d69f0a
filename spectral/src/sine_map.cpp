#include "punchkit/sine_map.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include "punchkit/chebyshev.hpp"
#include "punchkit/errors.hpp"
#include <Eigen/Eigenvalues>

namespace punchkit {

namespace {

// Gauss–Lobatto–Legendre: +-1 and the zeros of P'_{n-1} (eigenvalues of the Jacobi(1,1) matrix);
// weights 2/(n (n-1) P_{n-1}(c)^2).
SineMappedGrid lobatto_grid(int n) {
    SineMappedGrid g{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), Eigen::MatrixXd(n, n)};
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n - 2, n - 2);
    for (int k = 1; k < n - 2; ++k) J(k - 1, k) = J(k, k - 1) = std::sqrt(k * (k + 2.0) / ((2.0 * k + 1.0) * (2.0 * k + 3.0)));
    const Eigen::VectorXd inner = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J, Eigen::EigenvaluesOnly).eigenvalues();
    g.c[0] = -1.0, g.c[n - 1] = 1.0;
    for (int j = 1; j < n - 1; ++j) g.c[j] = inner(j - 1);
    for (int j = 0; j < n / 2; ++j) g.c[n - 1 - j] = 0.5 * (g.c[n - 1 - j] - g.c[j]), g.c[j] = -g.c[n - 1 - j];
    if (n % 2) g.c[n / 2] = 0.0;
    for (int j = 0; j < n; ++j) {
        g.x[j] = std::sin(0.5 * M_PI * g.c[j]);
        double p0 = 1.0, p1 = g.c[j];
        for (int k = 0; k < n; ++k) {
            g.legendre(k, j) = p0;
            const double p2 = ((2.0 * k + 3.0) * g.c[j] * p1 - (k + 1.0) * p0) / (k + 2.0);
            p0 = p1;
            p1 = p2;
        }
        const double last = g.legendre(n - 1, j);
        g.weight[j] = 2.0 / (n * (n - 1.0) * last * last);
    }
    return g;
}

}  // namespace

const SineMappedGrid& sine_mapped_grid(int n) {
    if (n < 3) throw InvalidParameter("n", n, ">= 3 for the sine-mapped (Gauss–Lobatto) grid");
    static std::map<int, SineMappedGrid> cache;
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    return cache.emplace(n, lobatto_grid(n)).first->second;
}

namespace {

// Q_0..Q_n at z > 1 (decaying: ratios Q_m/Q_{m-1} by backward recurrence from the asymptotic ratio 1/rho).
// Near z = 1 the recurrence is nearly neutral for m < 1/acosh(z) and rounding accumulates over the
// ~20/acosh(z) steps (3e-13 at z - 1 = 2e-6 in double), hence extended precision.
// Q_0 = (1/2) log1p(2/(z - 1)), z - 1 exact in floating point (Sterbenz) and consistent with the z of the
// recurrence (an inconsistent pair costs ~1e-16/(z - 1) near the edge).
std::vector<long double> legendre_q_outside(double z, int n) {
    const double d = z - 1.0;
    const double a = std::acosh(z);
    const long extra = std::min(4000000L, static_cast<long>(std::ceil(20.0 / a)) + 10);
    const long double zl = z;
    long double r = std::exp(-a);  // r_{M+1}
    std::vector<long double> ratio(n + 1);
    for (long m = n + extra; m >= 1; --m) {
        r = m / ((2.0L * m + 1.0L) * zl - (m + 1.0L) * r);
        if (m <= n) ratio[m] = r;
    }
    std::vector<long double> q(n + 1);
    q[0] = 0.5L * std::log1p(2.0L / static_cast<long double>(d));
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
    if (az == 1.0) {  // int P_m(t) ln(1 - t) dt = -2/(m (m+1)); mu_m(-1) = (-1)^m mu_m(1)
        for (int m = 1; m < n; ++m) mu[m] = (z < 0 && (m % 2) ? 2.0 : -2.0) / (m * (m + 1.0));
        return mu;
    }
    const std::vector<long double> q = az < 1.0 ? legendre_q_inside(z, n) : legendre_q_outside(az, n);
    for (int m = 1; m < n; ++m) {
        const double v = static_cast<double>(2.0L * (q[m + 1] - q[m - 1]) / (2.0L * m + 1.0L));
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
        for (int j = 0; j < n; ++j) moments(k, j) = (a[j] + b[j] + c[j]) * (j + 1 < n ? j + 0.5 : 0.5 * (n - 1.0));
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
        a[m] = (m + 1 < n ? m + 0.5 : 0.5 * (n - 1.0)) * s;  // Lobatto: ||P_{n-1}||^2 = 2/(n-1) discretely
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

std::vector<double> chebyshev_coefficients_of_legendre_interpolant(const SineMappedGrid& grid,
                                                                    const Eigen::VectorXd& values) {
    const std::vector<double> a = legendre_coefficients(grid, values), t = chebyshev_nodes(static_cast<int>(a.size()));
    std::vector<double> v(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) v[i] = legendre_evaluate(a, t[i]);
    return chebyshev_coefficients(v);
}

}  // namespace punchkit
