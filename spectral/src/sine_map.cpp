#include "punchkit/sine_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "punchkit/chebyshev.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/gauss_rules.hpp"
#include "parallel_policy.hpp"
#include "shared_cache.hpp"
#include <Eigen/Eigenvalues>

namespace punchkit {

namespace {

// P_0..P_{n-1} at c in extended precision.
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

// Newton steps on P'_{m}(c) = 0 in extended precision: the eigenvalues are good to ~1e-15 absolute, which
// near the edges (spacing ~5/m^2) is up to 3e-11 of the spacing at m = 1024 and spoils the discrete
// orthogonality the product-integration weights rely on; after this the nodes are correctly rounded.
double refine_lobatto_node(double c0, int m) {
    long double c = c0;
    for (int it = 0; it < 3; ++it) {
        long double p0 = 1.0L, p1 = c;  // P_{m-1}, P_m
        for (int k = 1; k < m; ++k) {
            const long double p2 = ((2.0L * k + 1.0L) * c * p1 - k * p0) / (k + 1.0L);
            p0 = p1;
            p1 = p2;
        }
        const long double d1 = m * (p0 - c * p1) / (1.0L - c * c);                 // P'_m
        const long double d2 = (2.0L * c * d1 - m * (m + 1.0L) * p1) / (1.0L - c * c);  // P''_m
        c -= d1 / d2;
    }
    return static_cast<double>(c);
}

// Gauss–Lobatto–Legendre: +-1 and the zeros of P'_{n-1} (eigenvalues of the Jacobi(1,1) matrix, refined);
// weights 2/(n (n-1) P_{n-1}(c)^2).
SineMappedGrid lobatto_grid(int n, double beta) {
    SineMappedGrid g{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), Eigen::MatrixXd(n, n),
                     EdgeMap{beta}, std::vector<double>(n)};
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n - 2, n - 2);
    for (int k = 1; k < n - 2; ++k) J(k - 1, k) = J(k, k - 1) = std::sqrt(k * (k + 2.0) / ((2.0 * k + 1.0) * (2.0 * k + 3.0)));
    const Eigen::VectorXd inner = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J, Eigen::EigenvaluesOnly).eigenvalues();
    g.c[0] = -1.0, g.c[n - 1] = 1.0;
    for (int j = 1; j < n - 1; ++j) g.c[j] = refine_lobatto_node(inner(j - 1), n - 1);
    for (int j = 0; j < n / 2; ++j) g.c[n - 1 - j] = 0.5 * (g.c[n - 1 - j] - g.c[j]), g.c[j] = -g.c[n - 1 - j];
    if (n % 2) g.c[n / 2] = 0.0;
    for (int j = 0; j < n; ++j) {
        g.x[j] = g.map.x(g.c[j]);
        g.dh[j] = g.map.dh(g.c[j]);
        const std::vector<long double> p = legendre_values(g.c[j], n);
        for (int k = 0; k < n; ++k) g.legendre(k, j) = static_cast<double>(p[k]);
        g.weight[j] = static_cast<double>(2.0L / (n * (n - 1.0L) * p[n - 1] * p[n - 1]));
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

double xlogx(double v) { return v == 0.0 ? 0.0 : v * std::log(std::fabs(v)); }

double sinc(double u) { return u == 0.0 ? 1.0 : std::sin(u) / u; }

}  // namespace

namespace {

// int_{-1}^{1} P_m(t) ln|z - t| dt, m < n, in extended precision (see legendre_log_moments).
std::vector<long double> log_moments(double z, int n) {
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

}  // namespace

std::vector<double> legendre_log_moments(double z, int n) {
    require_finite("z", z);
    if (n < 1) throw InvalidParameter("n", n, ">= 1");
    const std::vector<long double> mu = log_moments(z, n);
    return std::vector<double>(mu.begin(), mu.end());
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

namespace {

Eigen::MatrixXd log_matrix(int n, double beta) {
    const SineMappedGrid& g = sine_mapped_grid(n, beta);
    std::vector<std::array<double, 2>> images(n);  // c+* and c-* of each row
    for (int k = 0; k < n; ++k) images[k] = {g.map.image(g.c[k], 1), g.map.image(g.c[k], -1)};
    Eigen::MatrixXd moments(n, n);  // row k: mu_m at c_k and at its real images, scaled by m + 1/2
#pragma omp parallel for schedule(dynamic, 4) if (n >= detail::parallel_min_build_n)
    for (int k = 0; k < n; ++k) {
        std::vector<double> sum = legendre_log_moments(g.c[k], n);
        for (double star : images[k]) {
            if (std::isnan(star)) continue;
            const std::vector<double> b = legendre_log_moments(star, n);
            for (int j = 0; j < n; ++j) sum[j] += b[j];
        }
        for (int j = 0; j < n; ++j) moments(k, j) = sum[j] * (j + 1 < n ? j + 0.5 : 0.5 * (n - 1.0));
    }
    Eigen::MatrixXd L = moments * g.legendre;
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) L(k, j) = g.weight[j] * (L(k, j) + log_remainder(g.map, g.c[k], g.c[j], images[k]));
    return L;
}

}  // namespace

std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n, double beta) {
    static std::map<std::pair<int, double>, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex m;
    return detail::shared_cached(cache, m, std::make_pair(n, beta),
                                 [&] { return std::make_shared<const Eigen::MatrixXd>(log_matrix(n, beta)); });
}

namespace {

// The Lobatto transform corrected for the rounded nodes: T (a_m = s_m sum_j w_j P_m(c_j) f_j) inverts the
// interpolation V (f_j = sum_m a_m P_m(c_j)) only to the nodes' rounding, which near the edges (spacing
// ~5/n^2) costs up to 1e-11 of the Cauchy weights. T' = (2I - T V) T is exact to rounding: T V = diag(s) G
// with the discrete Gram matrix G = sum_j w_j P_m(c_j) P_m'(c_j) in extended precision (symmetric nodes:
// G = 0 for m + m' odd; n^3/8 operations), the correction (I - T V) T, tiny, in double. Depends on n only.
Eigen::MatrixXd corrected_transform_of(const SineMappedGrid& g) {
    const int n = static_cast<int>(g.c.size());
    auto scale = [n](int m) { return m + 1 < n ? m + 0.5 : 0.5 * (n - 1.0); };
    const int half = (n + 1) / 2;  // nodes c_0 .. c_{half-1} <= 0; the middle one (n odd) counted once
    std::vector<std::vector<long double>> p(half);
    for (int j = 0; j < half; ++j) p[j] = legendre_values(g.c[j], n);
    Eigen::MatrixXd E = Eigen::MatrixXd::Identity(n, n);  // I - T V
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_build_n)
    for (int m = 0; m < n; ++m)
        for (int q = m; q < n; q += 2) {
            long double sum = 0.0L;
            for (int j = 0; j < half; ++j) sum += (2 * j + 1 == n ? 1.0L : 2.0L) * g.weight[j] * p[j][m] * p[j][q];
            E(m, q) -= static_cast<double>(scale(m) * sum);
            if (q != m) E(q, m) -= static_cast<double>(scale(q) * sum);
        }
    Eigen::MatrixXd T(n, n);
    for (int m = 0; m < n; ++m)
        for (int j = 0; j < n; ++j) T(m, j) = scale(m) * g.legendre(m, j) * g.weight[j];
    return T + E * T;
}

std::shared_ptr<const Eigen::MatrixXd> corrected_transform(const SineMappedGrid& g) {
    static std::map<int, std::shared_ptr<const Eigen::MatrixXd>> cache;  // depends on n only
    static std::mutex m;
    return detail::shared_cached(cache, m, static_cast<int>(g.c.size()),
                                 [&] { return std::make_shared<const Eigen::MatrixXd>(corrected_transform_of(g)); });
}

// Rows of product-integration weights: sum_j W_kj f(c_j) = sum_m moments_km a_m(f), U = M T'. Where the
// moments are large and cancel (Cauchy rows with a pole near an edge: |moments| ~ 1e3 at n = 192), the
// rounding of that product is ~1e-11 of the result; those rows (`refine`) get one more correction with the
// residual M - U V in extended precision (one n^2 pass per row).
Eigen::MatrixXd exact_weights(const SineMappedGrid& g, const std::vector<std::vector<long double>>& moments,
                              const std::vector<char>& refine) {
    const int n = static_cast<int>(g.c.size()), rows = static_cast<int>(moments.size());
    Eigen::MatrixXd M(rows, n);
    for (int k = 0; k < rows; ++k)
        for (int m = 0; m < n; ++m) M(k, m) = static_cast<double>(moments[k][m]);
    const std::shared_ptr<const Eigen::MatrixXd> T = corrected_transform(g);
    Eigen::MatrixXd W = M * *T;
    std::vector<int> which;
    for (int k = 0; k < rows; ++k)
        if (refine[k]) which.push_back(k);
    if (which.empty()) return W;
    std::vector<std::vector<long double>> p(n);
    for (int j = 0; j < n; ++j) p[j] = legendre_values(g.c[j], n);
    Eigen::MatrixXd R(which.size(), n);
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int i = 0; i < static_cast<int>(which.size()); ++i) {
        std::vector<long double> r(moments[which[i]].begin(), moments[which[i]].end());
        for (int j = 0; j < n; ++j) {
            const long double u = W(which[i], j);
            for (int m = 0; m < n; ++m) r[m] -= u * p[j][m];
        }
        for (int m = 0; m < n; ++m) R(i, m) = static_cast<double>(r[m]);
    }
    const Eigen::MatrixXd C = R * *T;
    for (int i = 0; i < static_cast<int>(which.size()); ++i) W.row(which[i]) += C.row(i);
    return W;
}

// A point of the divided differences with 1 + z and 1 - z to full relative accuracy.
struct Point {
    long double z, p, q;
};
Point image_point(int side, long double beyond) {
    return side > 0 ? Point{1.0L + beyond, 2.0L + beyond, -beyond} : Point{-1.0L - beyond, -beyond, 2.0L + beyond};
}
long double difference(const Point& a, const Point& b) {
    if (std::fabs(a.p) < 0.5L && std::fabs(b.p) < 0.5L) return a.p - b.p;
    if (std::fabs(a.q) < 0.5L && std::fabs(b.q) < 0.5L) return b.q - a.q;
    return a.z - b.z;
}
// Q_0 = (1/2)(ln|1 + z| - ln|1 - z|) (inside and outside alike): Q_0[a, b] from ratios, no cancellation.
long double q0_divided(const Point& a, const Point& b) {
    return 0.5L * (std::log(std::fabs(a.p / b.p)) - std::log(std::fabs(a.q / b.q))) / difference(a, b);
}
// Q_0..Q_n at an image point (|z| > 1): Q_m(-z) = (-1)^{m+1} Q_m(z).
std::vector<long double> q_at(const Point& a, int n) {
    std::vector<long double> q = legendre_q_outside(a.z > 0 ? -a.q : -a.p, n);
    if (a.z < 0)
        for (int m = 0; m <= n; m += 2) q[m] = -q[m];
    return q;
}

// |c*| - 1 for the real image on `side`, in extended precision: from h(c*) = side (2 - side h(c)),
// atanh(y) - atanh(t) = atanh((y - t)/(1 - y t)) with t = tanh(beta), y = (1 + u) t, u = 1 - side h(c).
long double image_beyond(const EdgeMap& map, double c, int side) {
    const long double b = map.beta, cl = side * static_cast<long double>(c);
    if (b == 0.0L) return 1.0L - cl;
    const long double u = std::sinh(b * (1.0L - cl)) / (std::sinh(b) * std::cosh(b * cl)), t = std::tanh(b);
    const long double sech2 = 1.0L / (std::cosh(b) * std::cosh(b));
    return std::atanh(u * t / (sech2 - u * t * t)) / b;
}

// C_m = int_{-1}^{1} P_m(t) dt / ((t - c) prod_i (t - z_i)) = -2 Q_m[c, z_1, ...] (divided differences of Q_m
// in z; PV at c). The divided differences obey the Legendre recurrence at c (forward-stable inside) with the
// Leibniz term of z Q_m: (z Q)[c, z1, z2] = c Q[c, z1, z2] + Q[z1, z2]. z_1 is the image nearer to c.
std::vector<long double> cauchy_moments(double c, const std::vector<Point>& images, int n) {
    const Point z0{c, 1.0L + c, 1.0L - c};
    std::vector<long double> e(n), forcing(n, 0.0L);
    if (images.empty()) {
        e = legendre_q_inside(c, n);
        e.resize(n);
    } else {
        const std::vector<long double> q1 = q_at(images[0], n);
        if (images.size() == 1) {
            e[0] = q0_divided(z0, images[0]);
            for (int m = 0; m < n; ++m) forcing[m] = q1[m];
        } else {
            const std::vector<long double> q2 = q_at(images[1], n);
            const long double d12 = difference(images[0], images[1]);
            e[0] = (q0_divided(z0, images[0]) - q0_divided(images[0], images[1])) / difference(z0, images[1]);
            for (int m = 0; m < n; ++m) forcing[m] = (q1[m] - q2[m]) / d12;
        }
        const long double cl = c;
        for (int m = 0; m + 1 < n; ++m)
            e[m + 1] = ((2.0L * m + 1.0L) * (cl * e[m] + forcing[m]) - (m > 0 ? m * e[m - 1] : 0.0L)) / (m + 1.0L);
    }
    for (long double& v : e) v *= -2.0L;
    return e;
}

// S(c, t) with x(t) - x(c) = (t - c) prod_kept (t - c*) S(c, t), analytic and non-zero on [-1, 1]: the
// remainder of the log split is A = ln|S|, and S < 0 exactly when c+* is kept (t < c+*, t > c-*).
double cauchy_factor(double log_remainder_value, const std::array<double, 2>& images) {
    return (std::isnan(images[0]) ? 1.0 : -1.0) * std::exp(log_remainder_value);
}

SineMappedCollocationRows derivative_rows(int n, double beta) {
    const SineMappedGrid& g = sine_mapped_grid(n, beta);
    const int rows = sine_mapped_collocation_points(n);
    const QuadratureRule& gauss = gauss_legendre(rows);
    SineMappedCollocationRows r{gauss.node, std::vector<double>(rows), Eigen::MatrixXd(rows, n), Eigen::MatrixXd(rows, n)};
    std::vector<std::array<double, 2>> images(rows);
    std::vector<std::vector<long double>> moments(2 * rows);  // log rows, then Cauchy rows
    std::vector<char> refine(2 * rows, 0);
#pragma omp parallel for schedule(dynamic, 4) if (n >= detail::parallel_min_build_n)
    for (int k = 0; k < rows; ++k) {
        const double c = r.c[k];
        r.x[k] = g.map.x(c);
        images[k] = {g.map.image(c, 1), g.map.image(c, -1)};
        std::vector<long double> log = log_moments(c, n);
        std::vector<Point> poles;
        for (int side : {1, -1}) {
            const double star = images[k][side > 0 ? 0 : 1];
            if (std::isnan(star)) continue;
            const std::vector<long double> b = log_moments(star, n);
            for (int m = 0; m < n; ++m) log[m] += b[m];
            poles.push_back(image_point(side, image_beyond(g.map, c, side)));
        }
        if (poles.size() == 2 && std::fabs(poles[1].z - c) < std::fabs(poles[0].z - c)) std::swap(poles[0], poles[1]);
        moments[k] = std::move(log);
        moments[rows + k] = cauchy_moments(c, poles, n);
        refine[rows + k] = !poles.empty() && std::fabs(poles[0].z) < 1.25L;  // an image within 0.25 of an edge
    }
    const Eigen::MatrixXd w = exact_weights(g, moments, refine);
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int k = 0; k < rows; ++k)
        for (int j = 0; j < n; ++j) {
            const double a = log_remainder(g.map, r.c[k], g.c[j], images[k]);
            r.log(k, j) = w(k, j) + g.weight[j] * a;
            r.cauchy(k, j) = w(rows + k, j) / cauchy_factor(a, images[k]);
        }
    return r;
}

}  // namespace

int sine_mapped_collocation_points(int n) { return static_cast<int>(std::ceil(1.5 * (n - 1))); }

std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta) {
    static std::map<std::pair<int, double>, std::shared_ptr<const SineMappedCollocationRows>> cache;
    static std::mutex m;
    return detail::shared_cached(cache, m, std::make_pair(n, beta), [&] {
        return std::make_shared<const SineMappedCollocationRows>(derivative_rows(n, beta));
    });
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
