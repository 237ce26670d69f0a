#include "spectral/bases/lobatto_grid.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <map>
#include <tuple>
#include <mutex>

#include "punchkit/errors.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/detail/shared_cache.hpp"

namespace punchkit {

namespace {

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

std::shared_ptr<const SineMappedGrid> sine_mapped_grid(int n, double beta) {
    if (n < 3) throw InvalidParameter("n", n, ">= 3 for the sine-mapped (Gauss–Lobatto) grid");
    require_in_range("beta", beta, 0.0, 5.0);
    static std::map<std::pair<int, double>, std::shared_ptr<const SineMappedGrid>> cache;
    static std::mutex m;
    return detail::shared_cached(cache, m, std::make_pair(n, beta),
                                 [&] { return std::make_shared<const SineMappedGrid>(lobatto_grid(n, beta)); },
                                 detail::mapped_cache_entries);
}

namespace {
// Barycentric weights 1/prod_{i != j} (c_j - c_i), scaled by their largest magnitude (through logarithms: the
// products over- and underflow for n in the hundreds).
std::vector<double> barycentric_weights(const std::vector<double>& c) {
    const int n = static_cast<int>(c.size());
    std::vector<double> log_w(n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            if (i != j) log_w[j] -= std::log(std::fabs(c[j] - c[i]));
    const double top = *std::max_element(log_w.begin(), log_w.end());
    std::vector<double> w(n);
    for (int j = 0; j < n; ++j) w[j] = ((n - 1 - j) % 2 ? -1.0 : 1.0) * std::exp(log_w[j] - top);
    return w;
}

Eigen::MatrixXd interpolation_at_chebyshev_zeros(const SineMappedGrid& g, int m) {
    const int n = static_cast<int>(g.c.size());
    const std::vector<double> lambda = barycentric_weights(g.c);
    Eigen::MatrixXd T(n, m);  // I^T: column q (the row of fine point q) contiguous while it is written
    for (int q = 0; q < m; ++q) {
        double* r = T.col(q).data();  // lambda_j / (c_q - c_j), then scaled: one division per entry
        // h(c_q) = 1 - 2 theta_q/pi; c_q - c_j from the distance s of c_q to its nearer edge, to full relative
        // accuracy (ell_j varies on the node spacing ~1e-4 there: rounding c_q itself would cost ~1e-12)
        const int side = 2 * q < m ? 1 : -1;
        const double s = g.map.one_minus_c(2.0 * (side > 0 ? q + 0.5 : m - q - 0.5) / m);
        int exact = -1;
        double den = 0.0;
        for (int j = 0; j < n; ++j) {
            const double d = side > 0 ? (1.0 - g.c[j]) - s : s - (1.0 + g.c[j]);  // c_q - c_j
            if (d == 0.0) exact = j;
            else r[j] = lambda[j] / d, den += r[j];
        }
        if (exact >= 0) {
            T.col(q).setZero();
            r[exact] = 1.0;
            continue;
        }
        const double scale = 1.0 / den;
        for (int j = 0; j < n; ++j) r[j] *= scale;
    }
    return T.transpose();
}
}  // namespace

std::shared_ptr<const Eigen::MatrixXd> lobatto_interpolation_at_chebyshev_zeros(int n, double beta, int m) {
    if (m < 1) throw InvalidParameter("m", m, ">= 1");
    const std::shared_ptr<const SineMappedGrid> g = sine_mapped_grid(n, beta);
    static std::map<std::tuple<int, double, int>, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex mutex;
    return detail::shared_cached(cache, mutex, std::make_tuple(n, beta, m),
                                 [&] { return std::make_shared<const Eigen::MatrixXd>(interpolation_at_chebyshev_zeros(*g, m)); },
                                 detail::mapped_cache_entries);
}

std::shared_ptr<const Eigen::MatrixXd> upsampled_lobatto_interpolation(int n, double beta, int m, int coarse) {
    if (coarse < 1 || coarse > m) throw InvalidParameter("coarse", coarse, "in [1, m]");
    const std::shared_ptr<const Eigen::MatrixXd> I = lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    static std::map<std::tuple<int, double, int, int>, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex mutex;
    return detail::shared_cached(cache, mutex, std::make_tuple(n, beta, m, coarse), [&] {
        auto P = std::make_shared<Eigen::MatrixXd>(coarse, n);
        ChebyshevUpsampling u(coarse, m);
        for (int j = 0; j < n; ++j) u.apply_transpose(I->col(j).data(), P->col(j).data());
        return std::shared_ptr<const Eigen::MatrixXd>(std::move(P));
    }, detail::mapped_cache_entries);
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

std::vector<double> chebyshev_coefficients_of_legendre_interpolant(const SineMappedGrid& grid,
                                                                    const Eigen::VectorXd& values) {
    const std::vector<double> a = legendre_coefficients(grid, values), t = chebyshev_nodes(static_cast<int>(a.size()));
    std::vector<double> v(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) v[i] = legendre_evaluate(a, t[i]);
    return chebyshev_coefficients(v);
}

}  // namespace punchkit
