#include "spectral/bases/mapped_derivative_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "spectral/bases/gauss_rules.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/detail/parallel_policy.hpp"

namespace punchkit {

namespace {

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
    const std::shared_ptr<const Eigen::MatrixXd> T = lobatto_transform(g);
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
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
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
        std::vector<long double> log = legendre_log_moments_extended(c, n);
        std::vector<Point> poles;
        for (int side : {1, -1}) {
            const double star = images[k][side > 0 ? 0 : 1];
            if (std::isnan(star)) continue;
            const std::vector<long double> b = legendre_log_moments_extended(star, n);
            for (int m = 0; m < n; ++m) log[m] += b[m];
            poles.push_back(image_point(side, image_beyond(g.map, c, side)));
        }
        if (poles.size() == 2 && std::fabs(poles[1].z - c) < std::fabs(poles[0].z - c)) std::swap(poles[0], poles[1]);
        moments[k] = std::move(log);
        moments[rows + k] = cauchy_moments(c, poles, n);
        refine[rows + k] = !poles.empty() && std::fabs(poles[0].z) < 1.25L;  // an image within 0.25 of an edge
    }
    const Eigen::MatrixXd w = exact_weights(g, moments, refine);
    std::vector<MappedPoint> nodes(n);  // the map's shared pieces, once per node and row (sine_map_log_remainder)
    for (int j = 0; j < n; ++j) nodes[j] = g.map.point(g.c[j]);
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int k = 0; k < rows; ++k) {
        const MappedPoint at = g.map.point(r.c[k]);
        const std::array<MappedPoint, 2> star{g.map.point(images[k][0]), g.map.point(images[k][1])};
        for (int j = 0; j < n; ++j) {
            const double a = sine_map_log_remainder(g.map, at, nodes[j], star);
            r.log(k, j) = w(k, j) + g.weight[j] * a;
            r.cauchy(k, j) = w(rows + k, j) / cauchy_factor(a, images[k]);
        }
    }
    return r;
}

}  // namespace

int sine_mapped_collocation_points(int n) {
    return static_cast<int>(std::ceil((n <= oversampling_drop_n ? 1.5 : 1.25) * (n - 1)));
}

std::shared_ptr<const SineMappedCollocationRows> sine_mapped_derivative_rows(int n, double beta) {
    static std::map<std::pair<int, double>, std::shared_ptr<const SineMappedCollocationRows>> cache;
    static std::mutex m;
    return detail::shared_cached(cache, m, std::make_pair(n, beta), [&] {
        return std::make_shared<const SineMappedCollocationRows>(derivative_rows(n, beta));
    }, detail::mapped_cache_entries);
}

}  // namespace punchkit
