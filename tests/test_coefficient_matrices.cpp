// Coefficient matrices of section 4, checked against brute-force quadrature and exact identities.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectral/bases/chebyshev.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "spectral/bases/windowed_log.hpp"
#include "spectral/detail/fast_dct.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cstdio>
#include <utility>

using namespace punchkit;

namespace {
double u(int n, double t) { return std::sqrt(2 / M_PI) * std::sin(n * t); }
double v(int m, double p) { return m == 0 ? 1 / std::sqrt(M_PI) : std::sqrt(2 / M_PI) * std::cos(m * p); }
// int_0^pi f by 64-point Gauss–Legendre (f smooth)
template <class F>
double gl(F f) {
    const QuadratureRule& r = gauss_legendre(64);
    double s = 0;
    for (std::size_t i = 0; i < r.node.size(); ++i) s += r.weight[i] * f(0.5 * M_PI * (1 + r.node[i]));
    return 0.5 * M_PI * s;
}
}  // namespace

TEST(CoefficientMatrices, TwoDimensionalTransformMatchesDoubleQuadrature) {
    auto k = [](double w) { return std::exp(0.7 * w) + w * w * w; };
    const PairKernel pk = [&](double a) { return KernelTable::Pair{k(a), k(-a)}; };
    const Eigen::MatrixXd C = kernel_coefficient_matrix(pk, 6, 6, 80);
    for (int m = 0; m < 6; ++m)
        for (int n = 1; n <= 6; ++n) {
            const double ref = gl([&](double p) {
                return gl([&](double t) { return k(std::cos(t) - std::cos(p)) * std::sin(t) * u(n, t); }) * v(m, p);
            });
            EXPECT_NEAR(C(m, n - 1), ref, 5e-14) << m << "," << n;  // rounding of a 2-D sum of |k| <= 12 data
        }
}

TEST(CoefficientMatrices, LogMatrixMatchesRelation35) {
    // int phi sin ln|(cos t - cos p)/s| dt = -pi sum (a phi)_m v_m(p), checked for phi = u_n at a few p
    // against the closed form of relation (3.5) applied to sin(n t) sin t = (cos(n-1)t - cos(n+1)t)/2.
    const double scale = 3.0;
    const Eigen::MatrixXd a = log_coefficient_matrix(8, 6, scale);
    auto C = [scale](int s, double p) { return s == 0 ? -M_PI * std::log(2 * scale) : -M_PI * std::cos(s * p) / s; };
    for (int n = 1; n <= 5; ++n)
        for (double p : {0.3, 1.4, 2.9}) {
            const double exact = std::sqrt(2 / M_PI) * 0.5 * (C(n - 1, p) - C(n + 1, p));
            double via = 0;
            for (int m = 0; m < 8; ++m) via += -M_PI * a(m, n - 1) * v(m, p);
            EXPECT_NEAR(via, exact, 1e-14) << "n=" << n;
        }
}

TEST(CoefficientMatrices, ExponentialMultipliersMatchQuadrature) {
    const double z = 0.8;
    const Eigen::MatrixXd E = sine_exponential_multiplier(10, 4, z), Ep = cosine_exponential_multiplier(10, 4, z);
    for (int j = 1; j <= 10; ++j)
        for (int n = 1; n <= 4; ++n)
            EXPECT_NEAR(E(j - 1, n - 1), gl([&](double t) { return std::exp(z * std::cos(t)) * u(n, t) * u(j, t); }), 1e-14);
    for (int j = 0; j < 10; ++j)
        for (int m = 0; m < 4; ++m)
            EXPECT_NEAR(Ep(j, m), gl([&](double p) { return std::exp(-z * std::cos(p)) * v(m, p) * v(j, p); }), 1e-14);
    const std::vector<double> b = exponential_chebyshev_coefficients(20, z);
    for (double x : {-0.9, 0.1, 0.7}) {
        double s = b[0];
        for (int m = 1; m < 20; ++m) s += b[m] * std::cos(m * std::acos(x));
        EXPECT_NEAR(s, std::exp(-z * x), 1e-15);
    }
}

TEST(Chebyshev, CoefficientsAndLogOperator) {
    // interpolant coefficients of x^3 = (3 T_1 + T_3)/4 on 8 zeros of T_8
    std::vector<double> vals;
    for (double x : chebyshev_nodes(8)) vals.push_back(x * x * x);
    const std::vector<double> c = chebyshev_coefficients(vals);
    EXPECT_NEAR(c[1], 0.75, 1e-15);
    EXPECT_NEAR(c[3], 0.25, 1e-15);
    EXPECT_NEAR(c[0], 0.0, 1e-15);
    EXPECT_NEAR(chebyshev_evaluate(c, 0.3), 0.027, 1e-15);
    // log operator: for Phi = T_2, -int_0^pi cos(2 psi) ln|cos psi - cos theta_k| dpsi = (pi/2) cos(2 theta_k)
    const int n = 12;
    const Eigen::MatrixXd L = log_operator_matrix(n);
    const std::vector<double> th = chebyshev_angles(n);
    for (int k = 0; k < n; ++k) {
        double s = 0;
        for (int j = 0; j < n; ++j) s += L(k, j) * std::cos(2 * th[j]);
        EXPECT_NEAR(M_PI / n * s, M_PI / 2 * std::cos(2 * th[k]), 1e-14);
    }
}

TEST(Chebyshev, DctByRealFftMatchesTheDefiningSums) {
    // detail::Dct (from fft_min_n on: Makhoul's permutation and one real FFT; below and for odd n: FFTW's r2r) against
    // the defining sums of FFTW's REDFT10 / REDFT01 in long double (an independent O(n^2) evaluation, the angles
    // pi r/(2n) reduced exactly and tabulated), for both paths, powers of two and not (5120 = 5 x 1024, 4098 = 2 x 2049);
    // the error must be rounding-sized (relative to the largest output) and no larger than FFTW's own r2r's plus 1e-16.
    const long double pi = 3.14159265358979323846264338327950288L;
    ASSERT_EQ(detail::Dct::fft_min_n, 4096);
    for (int n : {1, 2, 3, 63, 64, 256, 4095, 4096, 4098, 5120, 8192}) {
        std::vector<long double> cosine(4 * static_cast<std::size_t>(n));  // cos(pi r/(2n)), r < 4n
        for (std::size_t r = 0; r < cosine.size(); ++r) cosine[r] = std::cos(pi * static_cast<long double>(r) / (2.0L * n));
        for (fftw_r2r_kind kind : {FFTW_REDFT10, FFTW_REDFT01}) {
            std::vector<double> x(n), fast(n), fftw(n);
            for (int j = 0; j < n; ++j) x[j] = std::sin(1.7 * j * j + 0.3) + 0.1 * std::cos(0.2 * j);
            const std::vector<double> kept = x;
            detail::Dct(n, kind, x.data(), fast.data()).execute();
            fftw_plan plan = fftw_plan_r2r_1d(n, x.data(), fftw.data(), kind, FFTW_ESTIMATE);
            fftw_execute(plan);
            fftw_destroy_plan(plan);
            EXPECT_EQ(x, kept) << "the input is left unchanged";
            double fast_error = 0, fftw_error = 0, scale = 0;
            for (int k = 0; k < n; ++k) {
                long double sum = 0;
                for (int j = 0; j < n; ++j) {  // the angle pi i (2 l + 1)/(2n), i (2 l + 1) reduced modulo 4n
                    const long long i = kind == FFTW_REDFT10 ? k : j, l = kind == FFTW_REDFT10 ? j : k;
                    const long double weight = kind == FFTW_REDFT10 || j > 0 ? 2.0L : 1.0L;
                    sum += weight * x[j] * cosine[static_cast<std::size_t>(i * (2 * l + 1) % (4LL * n))];
                }
                fast_error = std::max(fast_error, static_cast<double>(std::fabs(fast[k] - sum)));
                fftw_error = std::max(fftw_error, static_cast<double>(std::fabs(fftw[k] - sum)));
                scale = std::max(scale, static_cast<double>(std::fabs(sum)));
            }
            if (n >= 4096 && n % 1024 == 0)
                std::printf("  n = %d, %s: error %.1e (FFTW's r2r %.1e) of the largest output\n", n,
                            kind == FFTW_REDFT10 ? "REDFT10" : "REDFT01", fast_error / scale, fftw_error / scale);
            EXPECT_LE(fast_error, 2e-15 * scale) << n;
            EXPECT_LE(fast_error, 2.0 * fftw_error + 1e-16 * scale) << n;
        }
    }
    // in place (in == out): the fast path reads all of in before it writes out
    std::vector<double> y(8192), z(8192);
    for (int j = 0; j < 8192; ++j) y[j] = std::cos(0.01 * j * j);
    detail::Dct(8192, FFTW_REDFT10, y.data(), z.data()).execute();
    detail::Dct(8192, FFTW_REDFT10, y.data(), y.data()).execute();
    EXPECT_EQ(y, z);
    EXPECT_THROW(detail::Dct(0, FFTW_REDFT10, nullptr, nullptr), std::invalid_argument);
    EXPECT_THROW(detail::Dct(4, FFTW_RODFT10, nullptr, nullptr), std::invalid_argument);
}

TEST(Chebyshev, UpsamplingReproducesTheInterpolant) {
    // Exact for a polynomial of degree < from (closed form: T_13 at the new nodes), and for a smooth function the
    // interpolant's values agree with the function to its interpolation error (e^x: below 1e-15 from 24 nodes).
    const int from = 24, to = 80;
    ChebyshevUpsampling up(from, to);
    std::vector<double> v, out(to);
    for (double t : chebyshev_angles(from)) v.push_back(std::cos(13 * t) + 0.5 * std::cos(t));  // T_13 + T_1/2
    up.apply(v.data(), out.data());
    const std::vector<double> tf = chebyshev_angles(to), xf = chebyshev_nodes(to);
    // cos(13 t) carries ~13 ulps of its argument, and interpolation multiplies that by its Lebesgue constant (~3)
    for (int q = 0; q < to; ++q) EXPECT_NEAR(out[q], std::cos(13 * tf[q]) + 0.5 * xf[q], 3e-14) << q;
    v.clear();
    for (double x : chebyshev_nodes(from)) v.push_back(std::exp(x));
    up.apply(v.data(), out.data());
    for (int q = 0; q < to; ++q) EXPECT_NEAR(out[q], std::exp(xf[q]), 2e-15) << q;
    EXPECT_THROW(ChebyshevUpsampling(8, 4), std::invalid_argument);
}

TEST(Chebyshev, TransposedUpsamplingIsTheAdjoint) {
    // <U x, y> = <x, U^T y> for pseudo-random x, y (the defining identity of the transpose), and apply() still exact
    // after apply_transpose (which shares the padded buffer); sizes as in the assembly (quarter octaves) and odd ones.
    for (auto [from, to] : {std::pair{24, 80}, std::pair{1280, 4096}, std::pair{1722, 6889}, std::pair{7, 7}}) {
        ChebyshevUpsampling up(from, to);
        std::vector<double> x(from), y(to), ux(to), uty(from);
        for (int j = 0; j < from; ++j) x[j] = std::sin(1.3 * j + 0.2);
        for (int q = 0; q < to; ++q) y[q] = std::cos(0.7 * q * q + 0.1);
        up.apply_transpose(y.data(), uty.data());
        up.apply(x.data(), ux.data());
        double left = 0, right = 0, scale = 0;
        for (int q = 0; q < to; ++q) left += ux[q] * y[q], scale += std::fabs(ux[q] * y[q]);
        for (int j = 0; j < from; ++j) right += x[j] * uty[j];
        EXPECT_NEAR(left, right, 1e-13 * scale) << from << " -> " << to;
        std::vector<double> ones(from, 1.0), out(to);
        up.apply(ones.data(), out.data());
        for (int q = 0; q < to; ++q) EXPECT_NEAR(out[q], 1.0, 1e-14) << q;  // constants: the padding is zero again
    }
}

// A windowed log row with its support given (h evaluated only where the window can be non-zero) equals the full row
// value for value (outside the support +0 where the full row has -0 for negative log weights): there h = chi(w/mu) e^{w/mu}
// vanishes exactly (|w/mu| > 3).
TEST(WindowedLog, RowWithSupportIsTheFullRow) {
    for (double mu : {0.5, 0.1, 0.013}) {
        WindowedLogRow full(1024), windowed(1024);
        auto h = [mu](double w) { return windowed_exp(w / mu); };
        for (double theta : {0.001, 0.4, M_PI / 2, 2.9, M_PI - 1e-4}) {
            const std::vector<double> a = full.row(theta, h);
            const std::vector<double>& b = windowed.row(theta, h, log_window_support * mu);
            int nonzero = 0;
            for (int q = 0; q < 1024; ++q) {
                ASSERT_EQ(a[q], b[q]) << "mu " << mu << " theta " << theta << " q " << q;
                nonzero += a[q] != 0.0;
            }
            EXPECT_GT(nonzero, 0);
        }
    }
}

// Gauss–Legendre (Newton in long double) against GSL's precomputed tables (gsl_integration_glfixed: n = 2 ... 20, 32, 64,
// 96, 100, 128, 256, 512, 1024; its other orders are computed less accurately: weights off by 1e-9 ... 5e-7 at n = 191
// ... 1000, against mpmath), to an ulp in the nodes and 1e-14 in the weights; and exactness at n = 383 (the parabolic
// punch's collocation points at N = 256): the rule integrates P_j P_k exactly for j + k <= 2n - 1.
TEST(GaussRules, LegendreMatchesGslsTables) {
    double worst_node = 0.0, worst_weight = 0.0;
    for (int n : {2, 3, 8, 20, 32, 64, 96, 100, 128, 256, 512, 1024}) {
        const QuadratureRule& r = gauss_legendre(n);
        ASSERT_EQ(static_cast<int>(r.node.size()), n);
        gsl_integration_glfixed_table* t = gsl_integration_glfixed_table_alloc(n);
        std::vector<std::pair<double, double>> ref(n);
        for (int i = 0; i < n; ++i) gsl_integration_glfixed_point(-1.0, 1.0, i, &ref[i].first, &ref[i].second, t);
        gsl_integration_glfixed_table_free(t);
        std::sort(ref.begin(), ref.end());
        for (int i = 0; i < n; ++i) {
            EXPECT_LT(r.node[i], i + 1 < n ? r.node[i + 1] : 2.0) << n;  // ascending
            worst_node = std::max(worst_node, std::fabs(r.node[i] - ref[i].first));
            worst_weight = std::max(worst_weight, std::fabs(r.weight[i] / ref[i].second - 1.0));
        }
    }
    std::printf("Gauss-Legendre against GSL: nodes %.1e, weights %.1e (relative)\n", worst_node, worst_weight);
    EXPECT_LT(worst_node, 1e-15);
    EXPECT_LT(worst_weight, 1e-14);  // measured 2.7e-15 (the edge weights: theta known to ~eps/sin theta there)
    const int n = 383;
    const QuadratureRule& r = gauss_legendre(n);
    double worst = 0.0;
    for (int j : {0, 1, 50, 200, 382})
        for (int k : {0, 3, 100, 383}) {
            if (j + k > 2 * n - 1) continue;
            double s = 0.0;
            for (int i = 0; i < n; ++i) s += r.weight[i] * std::legendre(j, r.node[i]) * std::legendre(k, r.node[i]);
            worst = std::max(worst, std::fabs(s - (j == k ? 2.0 / (2 * j + 1) : 0.0)));
        }
    EXPECT_LT(worst, 1e-13) << "orthogonality of P_j, P_k";
}
