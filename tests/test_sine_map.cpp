// The edge-clustered (sine-mapped) log quadrature, checked against GSL adaptive quadrature.
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <tuple>
#include <vector>

#include "punchkit/errors.hpp"
#include "spectral/bases/centrosymmetric_matrix.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/detail/gsl_calls.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "spectral/bases/mapped_log_matrix.hpp"
#include "spectral/bases/mapped_window_rows.hpp"
#include "spectral/bases/windowed_log.hpp"

using namespace punchkit;

namespace {

using Fn = std::function<double(double)>;

double call(double t, void* p) { return (*static_cast<const Fn*>(p))(t); }

// int_a^b f(t) dt by GSL QAGS (adaptive, extrapolating: handles near-singular endpoints).
// A round-off status (18, 21, 22) is accepted when the error estimate is still < 2e-12.
double qags(const Fn& f, double a, double b) {
    const detail::QuietGsl quiet;  // statuses are checked here
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
    gsl_function g{&call, const_cast<Fn*>(&f)};
    double r = 0, err = 0;
    const int status = gsl_integration_qags(&g, a, b, 0, 1e-13, 4000, w, &r, &err);
    gsl_integration_workspace_free(w);
    EXPECT_TRUE(status == 0 || err < 2e-12) << "QAGS status " << status << " error " << err;
    return r;
}

// int_{-1}^{1} f(t) ln|z - t| dt with the logarithm as an exact QAWS weight when |z| < 1; a round-off status is
// accepted when GSL's error estimate is below `accept`.
double log_integral(const Fn& f, double z, double accept = 2e-14) {
    const detail::QuietGsl quiet;  // statuses are checked here
    if (std::fabs(z) == 1) {  // ln(1 + t) or ln(1 - t): one QAWS endpoint weight
        gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
        gsl_integration_qaws_table* t = gsl_integration_qaws_table_alloc(0, 0, z < 0, z > 0);
        gsl_function g{&call, const_cast<Fn*>(&f)};
        double r = 0, e = 0;
        const int st = gsl_integration_qaws(&g, -1, 1, t, 0, 1e-13, 4000, w, &r, &e);
        EXPECT_TRUE(st == 0 || e < 2e-14) << "QAWS status " << st << " error " << e;
        gsl_integration_qaws_table_free(t);
        gsl_integration_workspace_free(w);
        return r;
    }
    if (!(std::fabs(z) < 1)) return qags([&](double t) { return f(t) * std::log(std::fabs(z - t)); }, -1, 1);
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
    gsl_integration_qaws_table* left = gsl_integration_qaws_table_alloc(0, 0, 0, 1);   // ln(z - t) on [-1, z]
    gsl_integration_qaws_table* right = gsl_integration_qaws_table_alloc(0, 0, 1, 0);  // ln(t - z) on [z, 1]
    gsl_function g{&call, const_cast<Fn*>(&f)};
    double r1 = 0, r2 = 0, e1 = 0, e2 = 0;
    const int s1 = gsl_integration_qaws(&g, -1, z, left, 0, 1e-13, 4000, w, &r1, &e1);
    const int s2 = gsl_integration_qaws(&g, z, 1, right, 0, 1e-13, 4000, w, &r2, &e2);
    EXPECT_TRUE((s1 == 0 && s2 == 0) || e1 + e2 < accept) << "QAWS status " << s1 << "," << s2 << " error " << e1 + e2;
    gsl_integration_qaws_table_free(left);
    gsl_integration_qaws_table_free(right);
    gsl_integration_workspace_free(w);
    return r1 + r2;
}

double legendre(int m, double t) {
    double p0 = 1, p1 = t;
    if (m == 0) return 1;
    for (int k = 1; k < m; ++k) {
        const double p2 = ((2.0 * k + 1) * t * p1 - k * p0) / (k + 1);
        p0 = p1, p1 = p2;
    }
    return p1;
}

}  // namespace

TEST(SineMap, LegendreLogMomentsMatchQuadrature) {
    for (double z : {-2.9, -1.0000031, -0.99999, -0.3, 0.0, 0.71, 0.999987, 1.0000019, 1.2, 2.5}) {
        const std::vector<double> mu = legendre_log_moments(z, 40);
        for (int m : {0, 1, 2, 3, 7, 20, 39}) {
            const double ref = log_integral([&](double t) { return legendre(m, t); }, z);
            EXPECT_NEAR(mu[m], ref, 2e-14) << "z=" << z << " m=" << m;
        }
    }
}

TEST(SineMap, RemainderIsTheAnalyticPartOfTheMappedLog) {
    // Closed form against the definition away from its removable points, and continuity at them.
    for (double c : {-0.9, -0.2, 0.4, 0.97})
        for (double cp : {-0.95, -0.1, 0.33, 0.9}) {
            if (c == cp) continue;
            const double direct = std::log(std::fabs(std::sin(M_PI * cp / 2) - std::sin(M_PI * c / 2))) -
                                  std::log(std::fabs(cp - c)) - std::log(std::fabs(2 - c - cp)) -
                                  std::log(std::fabs(2 + c + cp));
            EXPECT_NEAR(sine_map_log_remainder(c, cp), direct, 1e-14);
        }
    EXPECT_NEAR(sine_map_log_remainder(0.3, 0.3), sine_map_log_remainder(0.3, 0.3 + 1e-9), 1e-9);
    EXPECT_NEAR(sine_map_log_remainder(1.0, 1.0), sine_map_log_remainder(1.0 - 1e-9, 1.0 - 1e-9), 1e-8);
}

// max over sampled rows of |sum_j L_kj f(c_j) - int f(c') ln|x(c') - x(c_k)| dc'| (GSL reference).
double log_matrix_error(int n, double beta, const Fn& f) {
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    const Eigen::MatrixXd& L = *sine_mapped_log_matrix(n, beta);
    const EdgeMap& map = g.map;
    double worst = 0;
    // Interior rows from k = 2 (at beta = 2 node 1 is within ~1e-9 of the edge, where GSL's reference
    // reports round-off ~1e-11; the flat-punch tests cover those rows end to end), and the edge row.
    for (int k = 2; k < n - 1; k += std::max(1, n / 6)) {
        double s = 0;
        for (int j = 0; j < n; ++j) s += L(k, j) * f(g.c[j]);
        // ln|x(c) - x_k| = ln|c - c_k| + h(c), h smooth on [-1, 1] (nearly singular at the edges only).
        const double ck = g.c[k], xk = g.x[k];
        auto h = [&](double c) {
            return c == ck ? std::log(0.5 * M_PI * std::cos(0.5 * M_PI * map.h(c)) * map.dh(c))
                           : std::log(std::fabs((map.x(c) - xk) / (c - ck)));
        };
        // h is nearly singular next to the edges (the images of c_k): separate pieces help QAGS there.
        const Fn fh = [&](double c) { return f(c) * h(c); };
        const double ref = log_integral(f, ck) + qags(fh, -1, -0.99) + qags(fh, -0.99, 0.99) + qags(fh, 0.99, 1);
        worst = std::max(worst, std::fabs(s - ref));
    }
    // Edge row c_0 = -1: 1 + x(c) = 2 sin^2(pi (1 + h(c))/4) = (1 + c)^2 times a smooth positive factor.
    double edge = 0;
    for (int j = 0; j < n; ++j) edge += L(0, j) * f(g.c[j]);
    auto rest = [&](double c) {
        if (c == -1) return std::log(M_PI * M_PI / 8 * map.dh(-1.0) * map.dh(-1.0));
        const double u = 0.25 * M_PI * map.one_plus_h(c);
        return std::log(2 * std::sin(u) * std::sin(u) / ((1 + c) * (1 + c)));
    };
    const double edge_ref = 2 * log_integral(f, -1.0) + qags([&](double c) { return f(c) * rest(c); }, -1, 1);
    return std::max(worst, std::fabs(edge - edge_ref));
}

TEST(SineMap, LogMatrixIntegratesSmoothDensitiesSpectrally) {
    // int f(c') ln|x(c') - x(c_k)| dc' for an entire f, against GSL, for the plain sine map and two
    // tanh stretchings (beta <= 2 covers kl/mu <= 1e4); the error must fall geometrically with n
    // (below 1e-12 at n = 96; the GSL reference itself is good to a few 1e-13 near the edges).
    auto f = [](double c) { return std::exp(0.7 * c) * std::cos(3 * c); };
    for (double beta : {0.0, 1.5, 2.0}) {
        const double e8 = log_matrix_error(8, beta, f), e24 = log_matrix_error(24, beta, f), e96 = log_matrix_error(96, beta, f);
        std::printf("beta = %.1f: max error n = 8 %.2e, n = 24 %.2e, n = 96 %.2e\n", beta, e8, e24, e96);
        EXPECT_LT(e24, 1e-3 * e8);
        EXPECT_LT(e96, 1e-12) << "beta = " << beta;
    }
}

TEST(SineMap, EdgeMapIsConsistent) {
    // The inverse, the accurate 1 -+ h forms, the images (h(c*) = 2 - h(c)) and h' against differences.
    for (double beta : {0.0, 0.7, 2.0}) {
        const EdgeMap m{beta};
        for (double c : {-1.0, -0.999, -0.3, 0.0, 0.62, 0.9999, 1.0}) {
            // (the inverse is ill-conditioned at the edges, dc/dx ~ (1 - x)^(-1/2): 4e-12 at c = 0.9999)
            EXPECT_NEAR(m.c_of_x(m.x(c)), c, 1e-10) << beta << " " << c;
            EXPECT_NEAR(m.one_minus_h(c), 1 - m.h(c), 1e-15);
            EXPECT_NEAR(m.one_plus_h(c), 1 + m.h(c), 1e-15);
            EXPECT_NEAR(m.dh(c), (m.h(c + 1e-6) - m.h(c - 1e-6)) / 2e-6, 1e-7 * std::max(1.0, m.dh(c)));
            const double star = m.image(c, 1);
            if (!std::isnan(star)) {
                EXPECT_GE(star, 1.0);
                EXPECT_NEAR(beta == 0 ? star : std::tanh(beta * star) / std::tanh(beta), 2 - m.h(c), 1e-13);
            }
        }
        EXPECT_EQ(m.image(1.0, 1), 1.0);
        EXPECT_EQ(m.image(-1.0, -1), -1.0);
    }
}

TEST(SineMap, MappedPointFunctionsAreTheSameValues) {
    // EdgeMap::point keeps h(c) and cosh(beta c) for the functions at a point; they promise the same bits as the
    // double-argument functions, which compute cosh(beta c) themselves (the exact edge rows and the set-ups use the
    // points). sine_map_log_remainder's double form is built on the points' (its values: RemainderIsTheAnalyticPart...).
    for (double beta : {0.0, 0.7, 2.6875, 5.0}) {
        const EdgeMap m{beta};
        const std::vector<double> cs{-1.0, -0.9999999, -0.62, -0.0, 0.0, 0.3, 0.999, 1.0};
        for (double c : cs) {
            const MappedPoint p = m.point(c);
            EXPECT_EQ(p.h, m.h(c));
            EXPECT_EQ(m.dh(p), m.dh(c)) << beta << " " << c;
            EXPECT_EQ(m.one_minus_h(p), m.one_minus_h(c)) << beta << " " << c;
            EXPECT_EQ(m.one_plus_h(p), m.one_plus_h(c)) << beta << " " << c;
            for (double cp : cs)
                EXPECT_EQ(m.log_divided_difference(p, m.point(cp)), m.log_divided_difference(c, cp)) << beta << " " << c << " " << cp;
        }
    }
}

TEST(SineMap, DerivativeRowsReproduceClosedFormsUpToTheEdges) {
    // phi = sqrt(1 - xi^2) U_{K-1}(xi): PV int phi/(xi - x) dxi = -pi T_K(x) and
    // int phi ln|xi - x| dxi = (pi/2)(T_{K+1}/(K+1) - T_{K-1}/(K-1)) (K >= 2), (pi/2)(T_2/2 - ln 2) (K = 1)
    // (closed forms of the finite Hilbert transform). In c: phi dxi = (pi/2) Phi h' dc with Phi = (1 - x^2) U_{K-1}.
    // Checked at every collocation point, including the first, 2e-10 from an edge at beta = 2, n = 192.
    for (double beta : {0.0, 1.0, 2.0, 2.5}) {
        for (int n : {64, 192}) {
            if (beta >= 2.0 && n < 128) continue;  // the test functions are not resolved there
            const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
            const SineMappedGrid& g = *grid;
            const auto rows = sine_mapped_derivative_rows(n, beta);
            double worst_c = 0, worst_l = 0;
            for (int K : {1, 2, 3, 7}) {
                for (int k = 0; k < static_cast<int>(rows->c.size()); ++k) {
                    double sc = 0, sl = 0;
                    for (int j = 0; j < n; ++j) {
                        const double c = g.c[j], s = std::sin(0.5 * M_PI * (c >= 0 ? g.map.one_minus_h(c) : g.map.one_plus_h(c)));
                        const double th = std::acos(g.x[j]);
                        const double U = (j == 0 || j == n - 1) ? (c > 0 || K % 2 ? K : -K) : std::sin(K * th) / std::sin(th);
                        const double f = 0.5 * M_PI * s * s * U * g.dh[j];
                        sc += rows->cauchy(k, j) * f;
                        sl += rows->log(k, j) * f;
                    }
                    const double t = std::acos(rows->x[k]);
                    const double lc = K == 1 ? 0.5 * M_PI * (0.5 * std::cos(2 * t) - std::log(2.0))
                                             : 0.5 * M_PI * (std::cos((K + 1) * t) / (K + 1) - std::cos((K - 1) * t) / (K - 1));
                    worst_c = std::max(worst_c, std::fabs(sc + M_PI * std::cos(K * t)));
                    worst_l = std::max(worst_l, std::fabs(sl - lc));
                }
            }
            std::printf("  beta = %.1f, n = %d: Cauchy rows %.1e, log rows %.1e (first point 1 + x = %.1e)\n", beta, n,
                        worst_c, worst_l, 1.0 + rows->x[0]);
            EXPECT_LT(worst_c, 5e-13);
            EXPECT_LT(worst_l, 1e-14);
        }
    }
}

TEST(SineMap, UpsampledLobattoInterpolationIsTheProductOfItsFactors) {
    // U^T I from the transposed upsampling of I's columns against the explicit product: U column by column from the
    // forward upsampling of unit vectors, times I (Eigen).
    for (auto [n, beta, m, coarse] : {std::tuple{16, 0.0, 256, 64}, std::tuple{33, 1.5, 487, 100}}) {
        const Eigen::MatrixXd I = lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
        ChebyshevUpsampling up(coarse, m);
        Eigen::MatrixXd U(m, coarse);
        std::vector<double> e(coarse, 0.0);
        for (int j = 0; j < coarse; ++j) {
            e[j] = 1.0;
            up.apply(e.data(), U.col(j).data());
            e[j] = 0.0;
        }
        const Eigen::MatrixXd expected = U.transpose() * I;
        const Eigen::MatrixXd P = upsampled_lobatto_interpolation(n, beta, m, coarse)->unfolded();
        EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff()) << n << " " << m;
    }
    EXPECT_THROW(upsampled_lobatto_interpolation(16, 0.0, 64, 65), InvalidParameter);
}

TEST(SineMap, InterpolationAtChebyshevZerosIsTheLagrangeBasisToRounding) {
    // Rows of lobatto_interpolation_at_chebyshev_zeros against the Lagrange basis prod_{i != j} (c - c_i)/(c_j - c_i) in
    // extended precision at the same points (c_q - c_j from the distance s of c_q to its nearer edge, as the rows take
    // it), and the rows at mirrored points against each other (the folded products assume it): with the barycentric
    // weights' logarithms summed in double they differed by up to 2.5e-13 (n = 256).
    const int n = 256, m = 8192;
    const double beta = 2.6875;
    const Eigen::MatrixXd I = lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    const std::shared_ptr<const SineMappedGrid> g = sine_mapped_grid(n, beta);
    double worst = 0.0, mirror = 0.0;
    for (int q : {0, 1, 37, 1210, 2665, 4095, 4096, 6000, 8191}) {
        const int side = 2 * q < m ? 1 : -1;
        const long double s = g->map.one_minus_c(2.0 * (side > 0 ? q + 0.5 : m - q - 0.5) / m);
        for (int j = 0; j < n; j += 7) {
            long double ell = 1.0L;
            for (int i = 0; i < n; ++i) {
                if (i == j) continue;
                const long double ci = side > 0 ? 1.0L - g->c[i] : 1.0L + g->c[i], cj = side > 0 ? 1.0L - g->c[j] : 1.0L + g->c[j];
                ell *= (ci - s) / (ci - cj);  // (c_q - c_i)/(c_j - c_i), both from the edge's side
            }
            worst = std::max(worst, static_cast<double>(std::fabs(I(q, j) - ell)));
            mirror = std::max(mirror, std::fabs(I(q, j) - I(m - 1 - q, n - 1 - j)));
        }
    }
    std::printf("  n = %d, m = %d: largest deviation from the Lagrange basis %.1e, between mirrored rows %.1e\n", n, m, worst, mirror);
    EXPECT_LT(worst, 1e-14);
    EXPECT_LT(mirror, 1e-14);
}

TEST(CentrosymmetricMatrix, FoldedProductIsThePlainProduct) {
    // X^T P by the even-odd halves against Eigen's plain product of the unfolded matrix, for even and odd sizes (middle
    // rows and columns), a = 1 (no odd part), by dgemm and by Eigen; the products over a few rows, and the columns; the upsampled Lobatto interpolation's left half
    // against its unfolded right half (the symmetry the folding assumes, checked on the explicit product above).
    for (auto [a, n] : {std::pair{8, 6}, std::pair{7, 6}, std::pair{8, 5}, std::pair{7, 5}, std::pair{1, 3}, std::pair{300, 255}}) {
        const Eigen::MatrixXd R = Eigen::MatrixXd::Random(a, n);
        const Eigen::MatrixXd P = 0.5 * (R + R.colwise().reverse().rowwise().reverse());  // P(a-1-q, n-1-j) = P(q, j)
        const CentrosymmetricMatrix F(P.leftCols((n + 1) / 2), n);
        EXPECT_LT((F.unfolded() - P).cwiseAbs().maxCoeff(), 1e-15) << a << " " << n;
        const Eigen::MatrixXd X = Eigen::MatrixXd::Random(a, 21);
        const Eigen::MatrixXd expected = 0.75 * X.transpose() * P;
        for (bool blas : {false, true}) {
            Eigen::MatrixXd out(23, n);
            out.setConstant(7.0);
            Eigen::MatrixXd folded = X;  // overwritten by the fold
            product_transposed(0.75, folded, F, out.middleRows(1, 21), blas);
            EXPECT_LT((out.middleRows(1, 21) - expected).cwiseAbs().maxCoeff(), 1e-13 * expected.cwiseAbs().maxCoeff())
                << a << " " << n << " " << blas;
            EXPECT_EQ(out(0, 0), 7.0);  // outside the block: untouched
            EXPECT_EQ(out(22, n - 1), 7.0);
            // a few rows [lo, lo + h): above the middle, across it, below it, all of them
            for (auto [lo, h] : {std::pair{0, 1}, std::pair{0, a}, std::pair{a / 3, a - a / 3}, std::pair{a / 2, (a + 1) / 2},
                                 std::pair{(a - 1) / 2, 1}, std::pair{a - 1, 1}, std::pair{a / 4, a / 2}}) {
                if (h < 1) continue;
                const Eigen::MatrixXd W = X.topRows(h);
                const Eigen::MatrixXd rows = 0.75 * W.transpose() * P.middleRows(lo, h);
                out.setConstant(7.0);
                add_rows_product_transposed(0.75, W, lo, F, out.middleRows(1, 21), blas);
                EXPECT_LT((out.middleRows(1, 21).array() - 7.0 - rows.array()).abs().maxCoeff(), 1e-13 * (1.0 + rows.cwiseAbs().maxCoeff()))
                    << a << " " << n << " rows " << lo << " + " << h << " " << blas;
                EXPECT_EQ(out(0, 0), 7.0);
            }
        }
        Eigen::VectorXd column(a);
        for (int j = 0; j < n; ++j) {
            F.column(j, column.data());
            EXPECT_LT((column - P.col(j)).cwiseAbs().maxCoeff(), 1e-15) << a << " " << n << " column " << j;
        }
        Eigen::MatrixXd sink(21, n);
        EXPECT_THROW(add_rows_product_transposed(1.0, X.topRows(1), a, F, sink, false), std::invalid_argument);  // past the end
    }
    const Eigen::MatrixXd U = upsampled_lobatto_interpolation(64, 1.5, 1024, 400)->unfolded();
    ChebyshevUpsampling up(400, 1024);
    const Eigen::MatrixXd I = lobatto_interpolation_at_chebyshev_zeros(64, 1.5, 1024);
    Eigen::VectorXd column(400);
    up.apply_transpose(I.col(50).data(), column.data());  // column 50 of U^T I: in the right half, from the left's
    EXPECT_LT((U.col(50) - column).cwiseAbs().maxCoeff(), 1e-14 * column.cwiseAbs().maxCoeff());
}

TEST(SineMap, ExactWindowRowsIntegrateTheWindowedLogInC) {
    // R Phi = (1/2) int H(x(t) - x_k) ln|x(t) - x_k| Phi(t) h'(t) dt (mapped_window_rows.hpp) for Phi = e^t and the
    // derivative rows' window H(v) = d/ds[chi_12(s) expm1(s)], s = v/mu, against GSL: ln|t - c_k| as a QAWS weight and
    // the rest, ln|x(t) - x_k| - ln|t - c_k| = ln|2 cos(pi (h(t) + h(c))/4)| + ln|sin(pi (h(t) - h(c))/4)/(t - c)|, by
    // QAGS (its near-singularity at the edge, ln of 1 - h(t) + 1 - h(c), written with 1 - h to full accuracy). Rows
    // whose window meets an edge, down to 1 - c = 1e-6.
    for (double beta : {0.0, 2.5}) {
        for (double mu : {0.2, 0.03}) {
            const int n = 128;
            const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
            const SineMappedGrid& g = *grid;
            const EdgeMap& map = g.map;
            const auto H = [mu](double v) { return windowed_expm1_derivative_pair(v / mu, 12).plus; };
            const WindowCoefficient h = [&](const std::vector<double>& v, std::vector<double>& out, std::vector<double>* r) {
                out.resize(v.size());
                for (std::size_t q = 0; q < v.size(); ++q) out[q] = H(v[q]);
                if (r) r->clear();
            };
            const auto one_minus_h = [&](double t) {
                return beta == 0 ? 1.0 - t : std::sinh(beta * (1.0 - t)) / (std::sinh(beta) * std::cosh(beta * t));
            };
            double worst = 0.0;
            for (double c : {0.5, 0.9, 0.999, 1.0 - 1e-6, -0.95}) {
                const double x = map.x(c), reach = 2.5 * mu;
                if (!window_meets_edge(x, reach)) continue;
                std::vector<double> moments(n);
                exact_window_log_moments(g, c, reach, mu, h, moments.data());
                const Eigen::RowVectorXd row = Eigen::Map<const Eigen::RowVectorXd>(moments.data(), n) * *lobatto_transform(g);
                double value = 0.0;
                for (int j = 0; j < n; ++j) value += row[j] * std::exp(g.c[j]);
                const Fn G = [&](double t) { return 0.5 * H(map.x(t) - x) * std::exp(t) * map.dh(t); };
                const Fn rest = [&](double t) {
                    const double sum_gap = c > 0 ? one_minus_h(t) + one_minus_h(c) : 4.0 - one_minus_h(t) - one_minus_h(c);
                    const double d = map.h(t) - map.h(c);
                    const double ratio = t == c ? 0.25 * M_PI * map.dh(c) : std::sin(0.25 * M_PI * d) / (t - c);
                    return G(t) * (std::log(std::fabs(2.0 * std::sin(0.25 * M_PI * sum_gap))) + std::log(std::fabs(ratio)));
                };
                const double expected = log_integral(G, c, 1e-13) + qags(rest, -1.0, c) + qags(rest, c, 1.0);
                worst = std::max(worst, std::fabs(value - expected) / std::max(1.0, std::fabs(expected)));
            }
            std::printf("  beta = %.1f, mu = %.2f: exact window rows against GSL %.1e\n", beta, mu, worst);
            EXPECT_LT(worst, 1e-13);
            // The mirror image from the same points (H(-v) and P_m(-t) = (-1)^m P_m(t)) against the row at -c itself.
            const WindowCoefficient uneven = [&](const std::vector<double>& v, std::vector<double>& out, std::vector<double>* r) {
                out.resize(v.size());
                for (std::size_t q = 0; q < v.size(); ++q) out[q] = H(v[q]) * (1.0 + v[q]);
                if (!r) return;
                r->resize(v.size());
                for (std::size_t q = 0; q < v.size(); ++q) (*r)[q] = H(-v[q]) * (1.0 - v[q]);
            };
            std::vector<double> own(n), mirrored(n), direct(n);
            exact_window_log_moments(g, 0.9, 2.5 * mu, mu, uneven, own.data(), mirrored.data());
            exact_window_log_moments(g, -0.9, 2.5 * mu, mu, uneven, direct.data());
            double mirror_error = 0.0, size = 0.0;
            for (int m = 0; m < n; ++m) mirror_error = std::max(mirror_error, std::fabs(mirrored[m] - direct[m])), size = std::max(size, std::fabs(direct[m]));
            EXPECT_LT(mirror_error, 1e-14 * size) << "beta " << beta << " mu " << mu;
        }
    }
}
