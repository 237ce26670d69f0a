#include "punchkit/sine_map.hpp"

#include <algorithm>
#include <array>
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
SineMappedGrid lobatto_grid(int n, double beta) {
    SineMappedGrid g{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), Eigen::MatrixXd(n, n),
                     EdgeMap{beta}, std::vector<double>(n)};
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n - 2, n - 2);
    for (int k = 1; k < n - 2; ++k) J(k - 1, k) = J(k, k - 1) = std::sqrt(k * (k + 2.0) / ((2.0 * k + 1.0) * (2.0 * k + 3.0)));
    const Eigen::VectorXd inner = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J, Eigen::EigenvaluesOnly).eigenvalues();
    g.c[0] = -1.0, g.c[n - 1] = 1.0;
    for (int j = 1; j < n - 1; ++j) g.c[j] = inner(j - 1);
    for (int j = 0; j < n / 2; ++j) g.c[n - 1 - j] = 0.5 * (g.c[n - 1 - j] - g.c[j]), g.c[j] = -g.c[n - 1 - j];
    if (n % 2) g.c[n / 2] = 0.0;
    for (int j = 0; j < n; ++j) {
        g.x[j] = g.map.x(g.c[j]);
        g.dh[j] = g.map.dh(g.c[j]);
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

const SineMappedGrid& sine_mapped_grid(int n, double beta) {
    if (n < 3) throw InvalidParameter("n", n, ">= 3 for the sine-mapped (Gauss–Lobatto) grid");
    require_in_range("beta", beta, 0.0, 5.0);
    static std::map<std::pair<int, double>, SineMappedGrid> cache;
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find({n, beta});
    if (it != cache.end()) return it->second;
    return cache.emplace(std::make_pair(n, beta), lobatto_grid(n, beta)).first->second;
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

namespace {
double sinhc(double z) { return z == 0.0 ? 1.0 : std::sinh(z) / z; }
}  // namespace

double EdgeMap::h(double c) const { return beta == 0.0 ? c : std::tanh(beta * c) / std::tanh(beta); }

double EdgeMap::dh(double c) const {
    if (beta == 0.0) return 1.0;
    const double ch = std::cosh(beta * c);
    return beta / (std::tanh(beta) * ch * ch);
}

double EdgeMap::one_minus_h(double c) const {  // (tanh b - tanh bc)/tanh b = sinh(b(1-c))/(sinh b cosh bc)
    return beta == 0.0 ? 1.0 - c : std::sinh(beta * (1.0 - c)) / (std::sinh(beta) * std::cosh(beta * c));
}

double EdgeMap::one_plus_h(double c) const { return one_minus_h(-c); }  // h is odd

double EdgeMap::c_of_x(double x) const {
    const double y = std::clamp(std::asin(x) * M_2_PI, -1.0, 1.0);
    return beta == 0.0 ? y : std::clamp(std::atanh(y * std::tanh(beta)) / beta, -1.0, 1.0);
}

double EdgeMap::image(double c, int side) const {
    // h(c*) = side (1 + (1 - side h(c))): beyond the edge by as much as c is inside it, in h.
    const double beyond = 1.0 + (side > 0 ? one_minus_h(c) : one_plus_h(c));
    if (beta == 0.0) return side * beyond;
    if (beyond == 1.0) return side;  // the edge node is its own image (exactly: atanh(tanh b)/b may miss 1 by an ulp)
    const double y = beyond * std::tanh(beta);
    if (!(y < std::tanh(3.0 * beta))) return std::nan("");
    return side * std::max(1.0, std::atanh(y) / beta);
}

double EdgeMap::log_divided_difference(double a, double b) const {
    if (beta == 0.0) return 0.0;  // (tanh ba - tanh bb) = sinh(b(a - b))/(cosh ba cosh bb)
    return std::log(beta * sinhc(beta * (b - a)) / (std::tanh(beta) * std::cosh(beta * a) * std::cosh(beta * b)));
}

namespace {

// The remainder with the row's images (EdgeMap::image(c, +-1)) given: they depend on c only.
double log_remainder(const EdgeMap& map, double c, double cp, const std::array<double, 2>& images) {
    // ln|x' - x| = ln 2 + ln|cos(pi s/4)| + ln|sin(pi d/4)|, s = h + h', d = h' - h, with
    //   ln|sin(pi d/4)| = ln(pi/4) + ln sinc(pi d/4) + ln|c' - c| + ln|D(c, c')|,
    //   ln|cos(pi s/4)| = ln(pi/4) + ln sinc(pi (2 - |s|)/4) - ln(2 + |s|) + ln(u + u') + ln(v + v'),
    // u = 1 - h, v = 1 + h, and u + u' = h(c+*) - h(c') = (c+* - c') D(c', c+*) when the image exists.
    const double h = map.h(c), hp = map.h(cp), d = hp - h, s = h + hp;
    double r = std::log(2.0 * (0.25 * M_PI) * (0.25 * M_PI) * sinc(0.25 * M_PI * d) *
                        sinc(0.25 * M_PI * (2.0 - std::fabs(s))) / (2.0 + std::fabs(s)));
    r += map.log_divided_difference(c, cp);
    for (int side : {1, -1}) {
        const double star = images[side > 0 ? 0 : 1];
        if (std::isnan(star))
            r += std::log(side > 0 ? map.one_minus_h(c) + map.one_minus_h(cp) : map.one_plus_h(c) + map.one_plus_h(cp));
        else
            r += map.log_divided_difference(cp, star);
    }
    return r;
}

}  // namespace

double sine_map_log_remainder(const EdgeMap& map, double c, double cp) {
    return log_remainder(map, c, cp, {map.image(c, 1), map.image(c, -1)});
}

std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n, double beta) {
    static std::map<std::pair<int, double>, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex m;
    {
        std::lock_guard<std::mutex> lock(m);
        auto it = cache.find({n, beta});
        if (it != cache.end()) return it->second;
    }
    const SineMappedGrid& g = sine_mapped_grid(n, beta);
    std::vector<std::array<double, 2>> images(n);  // c+* and c-* of each row
    for (int k = 0; k < n; ++k) images[k] = {g.map.image(g.c[k], 1), g.map.image(g.c[k], -1)};
    Eigen::MatrixXd moments(n, n);  // row k: mu_m at c_k and at its real images, scaled by m + 1/2
#pragma omp parallel for schedule(dynamic, 4)
    for (int k = 0; k < n; ++k) {
        std::vector<double> sum = legendre_log_moments(g.c[k], n);
        for (double star : images[k]) {
            if (std::isnan(star)) continue;
            const std::vector<double> b = legendre_log_moments(star, n);
            for (int j = 0; j < n; ++j) sum[j] += b[j];
        }
        for (int j = 0; j < n; ++j) moments(k, j) = sum[j] * (j + 1 < n ? j + 0.5 : 0.5 * (n - 1.0));
    }
    auto L = std::make_shared<Eigen::MatrixXd>(moments * g.legendre);
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
            (*L)(k, j) = g.weight[j] * ((*L)(k, j) + log_remainder(g.map, g.c[k], g.c[j], images[k]));
    std::lock_guard<std::mutex> lock(m);
    return cache.emplace(std::make_pair(n, beta), std::move(L)).first->second;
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
