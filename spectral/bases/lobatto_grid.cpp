#include "spectral/bases/lobatto_grid.hpp"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <mutex>

#include "punchkit/errors.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/detail/huge_pages.hpp"
#include "spectral/detail/parallel_policy.hpp"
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

// Barycentric weights 1/prod_{i != j} (c_j - c_i) of the (rounded, exactly symmetric) nodes, scaled by their largest
// magnitude: products in extended precision renormalized by frexp every 16 factors (they over- and underflow for n in
// the hundreds), the half j < n/2 (w_{n-1-j} = (-1)^{n-1} w_j). In double, as sums of logarithms, they had carried
// ~1e-13 of relative rounding at n = 256, and rows of the interpolation at mirrored points differed by up to 2.5e-13
// (computed from these, 4e-16). The closed form 1/P_{n-1}(c_j) of the exact nodes is no substitute: next to an edge the rounding of the
// nodes (1e-16 on a spacing of 5/n^2) moves the weights by ~1e-12.
std::vector<double> barycentric_weights(const std::vector<double>& c) {
    const int n = static_cast<int>(c.size()), half = (n + 1) / 2;
    std::vector<long double> mantissa(half);
    std::vector<int> exponent(half);
    for (int j = 0; j < half; ++j) {
        long double p = 1.0L;
        int e = 0;
        for (int i = 0, factors = 0; i < n; ++i) {
            if (i == j) continue;
            p *= static_cast<long double>(c[j]) - c[i];
            if (++factors % 16 == 0) {
                int k = 0;
                p = std::frexp(p, &k), e += k;
            }
        }
        int k = 0;
        p = std::frexp(p, &k), e += k;  // prod = p 2^e, |p| in [1/2, 1)
        mantissa[j] = 1.0L / p, exponent[j] = -e;
    }
    const int top = *std::max_element(exponent.begin(), exponent.end());
    std::vector<double> w(n);
    for (int j = 0; j < half; ++j) {
        w[j] = static_cast<double>(std::ldexp(mantissa[j], exponent[j] - top));
        w[n - 1 - j] = (n - 1) % 2 ? -w[j] : w[j];
    }
    return w;
}

// Gauss–Lobatto–Legendre: +-1 and the zeros of P'_{n-1} (eigenvalues of the Jacobi(1,1) matrix, refined);
// weights 2/(n (n-1) P_{n-1}(c)^2).
SineMappedGrid lobatto_grid(int n, double beta) {
    SineMappedGrid g{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), Eigen::MatrixXd(n, n),
                     EdgeMap{beta}, std::vector<double>(n), {}};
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
    g.barycentric = barycentric_weights(g.c);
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
// Row q <= (m - 1)/2 of the interpolation (ell_j(x_q), j < n) into r; one_minus[j] = 1 - c_j (the rows beyond are
// these reversed: interpolation_at_chebyshev_zeros).
void interpolation_row(const std::vector<double>& one_minus, const EdgeMap& map, const std::vector<double>& lambda, int m,
                       int q, double* r) {
    const int n = static_cast<int>(lambda.size());
    // lambda_j / (c_q - c_j), then scaled: one division per entry. h(c_q) = 1 - 2 theta_q/pi; c_q - c_j from the
    // distance s of c_q to the edge +1, the nearer one, to full relative accuracy (ell_j varies on the node spacing
    // ~1e-4 there: rounding c_q itself would cost ~1e-12): c_q - c_j = (1 - c_j) - s
    const double s = map.one_minus_c(2.0 * (q + 0.5) / m);
    const double* e = one_minus.data();
    constexpr int lanes = 4;  // independent partial sums: the divisions and additions vectorize
    double den[lanes] = {};
    bool exact = false;
    int j = 0;
    for (; j + lanes <= n; j += lanes)
        for (int i = 0; i < lanes; ++i) {
            const double d = e[j + i] - s;
            exact |= d == 0.0;
            r[j + i] = lambda[j + i] / d, den[i] += r[j + i];
        }
    for (; j < n; ++j) {
        const double d = e[j] - s;
        exact |= d == 0.0;
        r[j] = lambda[j] / d, den[0] += r[j];
    }
    if (exact) {  // x_q is a node
        for (j = 0; j < n; ++j) r[j] = e[j] - s == 0.0 ? 1.0 : 0.0;
        return;
    }
    const double scale = 1.0 / ((den[0] + den[1]) + (den[2] + den[3]));
    for (j = 0; j < n; ++j) r[j] *= scale;
}

// The rows in blocks of 128, each computed contiguously and written folded (CentrosymmetricMatrix), 1 KiB per column:
// a whole-matrix transpose of the row-major result (123 ms at m = 12288, n = 256, measured) and blocks of 8 rows (60
// ms: a TLB miss per store) cost more than the divisions. The rows q < m/2 only (the middle one too, m odd): the row at
// the mirrored point m-1-q is row q reversed (the nodes, the zeros and the weights are exactly symmetric; computed,
// the two had agreed to 4e-16), so the matrix is exactly centrosymmetric, and its halves are even(q, j) = (r_j +
// r_{n-1-j})/2 and odd(m/2-1-q, j) = (r_j - r_{n-1-j})/2 of row q's r. Only the folded matrix is kept: the unfolded one
// beside it had been 2/3 of the memory (and of the fresh pages) of a cold slow-motion solve.
CentrosymmetricMatrix interpolation_at_chebyshev_zeros(const SineMappedGrid& g, int m) {
    const int n = static_cast<int>(g.c.size()), top = (m + 1) / 2, half = m / 2;
    const std::vector<double>& lambda = g.barycentric;
    std::vector<double> one_minus(n);
    for (int j = 0; j < n; ++j) one_minus[j] = 1.0 - g.c[j];
    constexpr int block = 128;
    CentrosymmetricMatrix I = CentrosymmetricMatrix::of_size(m, n);
    const int ne = static_cast<int>(I.even.cols()), no = static_cast<int>(I.odd.cols());
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int q0 = 0; q0 < top; q0 += block) {
        const int b = std::min(block, top - q0);
        std::vector<double> rows(static_cast<std::size_t>(b) * n);
        for (int i = 0; i < b; ++i) interpolation_row(one_minus, g.map, lambda, m, q0 + i, rows.data() + static_cast<std::size_t>(i) * n);
        for (int j = 0; j < ne; ++j)
            for (int i = 0; i < b; ++i) {
                const double* r = rows.data() + static_cast<std::size_t>(i) * n;
                const int q = q0 + i;
                I.even(q, j) = 0.5 * (r[j] + r[n - 1 - j]);
                if (q < half && j < no) I.odd(half - 1 - q, j) = 0.5 * (r[j] - r[n - 1 - j]);
            }
    }
    return I;
}
}  // namespace

Eigen::MatrixXd lobatto_interpolation_at_chebyshev_zeros(int n, double beta, int m) {
    return folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m)->unfolded();
}

std::shared_ptr<const CentrosymmetricMatrix> folded_lobatto_interpolation_at_chebyshev_zeros(int n, double beta, int m) {
    if (m < 1) throw InvalidParameter("m", m, ">= 1");
    const std::shared_ptr<const SineMappedGrid> g = sine_mapped_grid(n, beta);
    static std::map<std::tuple<int, double, int>, std::shared_ptr<const CentrosymmetricMatrix>> cache;
    static std::mutex mutex;
    return detail::shared_cached(cache, mutex, std::make_tuple(n, beta, m),
                                 [&] { return std::make_shared<const CentrosymmetricMatrix>(interpolation_at_chebyshev_zeros(*g, m)); },
                                 detail::mapped_cache_entries);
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

}  // namespace

std::shared_ptr<const Eigen::MatrixXd> lobatto_transform(const SineMappedGrid& g) {
    static std::map<int, std::shared_ptr<const Eigen::MatrixXd>> cache;  // depends on n only
    static std::mutex m;
    return detail::shared_cached(cache, m, static_cast<int>(g.c.size()),
                                 [&] { return std::make_shared<const Eigen::MatrixXd>(corrected_transform_of(g)); },
                                 detail::mapped_cache_entries);
}

namespace {
// Per (n, beta): the derivative rows' coarse sizes on their fine grid (up to six quarter octaves,
// split_derivative_row_sample_size) and the indentation rows' one on theirs; the estimate and --tol solve several n
// (six in a --tol run to 256: ~42 entries; 8 had cleared the cache every solve). Each entry is coarse x n / 2 doubles
// (5.2 MB at coarse = 5120, n = 256).
constexpr std::size_t upsampled_cache_entries = 48;
}  // namespace

std::shared_ptr<const CentrosymmetricMatrix> upsampled_lobatto_interpolation(int n, double beta, int m, int coarse) {
    if (coarse < 1 || coarse > m) throw InvalidParameter("coarse", coarse, "in [1, m]");
    const std::shared_ptr<const CentrosymmetricMatrix> I = folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    static std::map<std::tuple<int, double, int, int>, std::shared_ptr<const CentrosymmetricMatrix>> cache;
    static std::mutex mutex;
    return detail::shared_cached(cache, mutex, std::make_tuple(n, beta, m, coarse), [&] {
        const int half = (n + 1) / 2;  // the left half's columns (CentrosymmetricMatrix)
        Eigen::MatrixXd P(coarse, half);
        detail::advise_huge_pages(P.data(), P.size());
        const bool parallel = n >= detail::parallel_min_build_n;
        std::vector<std::unique_ptr<ChebyshevUpsampling>> u(parallel ? omp_get_max_threads() : 1);
        std::vector<std::vector<double>> column(u.size(), std::vector<double>(m));  // I's column j, unfolded
        for (std::size_t t = 0; t < u.size(); ++t) {  // per thread, planned here: a failed plan throws outside the parallel region
            u[t] = std::make_unique<ChebyshevUpsampling>(coarse, m);
            I->column(0, column[t].data());
            u[t]->apply_transpose(column[t].data(), P.col(0).data());  // plans the transposed transforms too
        }
#pragma omp parallel for schedule(static) if (parallel)
        for (int j = 0; j < half; ++j) {
            const int t = omp_get_thread_num();
            I->column(j, column[t].data());
            u[t]->apply_transpose(column[t].data(), P.col(j).data());
        }
        return std::make_shared<const CentrosymmetricMatrix>(P, n);
    }, upsampled_cache_entries);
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
