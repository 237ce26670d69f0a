// The edge-clustered (sine-mapped) log quadrature, checked against GSL adaptive quadrature.
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "punchkit/sine_map.hpp"

using namespace punchkit;

namespace {

using Fn = std::function<double(double)>;

double call(double t, void* p) { return (*static_cast<const Fn*>(p))(t); }

// int_a^b f(t) dt by GSL QAGS (adaptive, extrapolating: handles near-singular endpoints).
// Status 18 (round-off limits the tolerance) is accepted when the error estimate is still < 2e-14.
double qags(const Fn& f, double a, double b) {
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(4000);
    gsl_function g{&call, const_cast<Fn*>(&f)};
    double r = 0, err = 0;
    const int status = gsl_integration_qags(&g, a, b, 0, 1e-13, 4000, w, &r, &err);
    gsl_integration_workspace_free(w);
    EXPECT_TRUE(status == 0 || err < 2e-14) << "QAGS status " << status << " error " << err;
    return r;
}

// int_{-1}^{1} f(t) ln|z - t| dt with the logarithm as an exact QAWS weight when |z| < 1.
double log_integral(const Fn& f, double z) {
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
    EXPECT_TRUE((s1 == 0 && s2 == 0) || e1 + e2 < 2e-14) << "QAWS status " << s1 << "," << s2 << " error " << e1 + e2;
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

TEST(SineMap, LogMatrixIntegratesSmoothDensitiesSpectrally) {
    // int f(c') ln|sin(pi c'/2) - sin(pi c_k/2)| dc' for an entire f, against GSL; the error must fall
    // geometrically with n (here: below 1e-13 at n = 48, from ~1e-4 at n = 8).
    auto f = [](double c) { return std::exp(0.7 * c) * std::cos(3 * c); };
    double previous = 1;
    for (int n : {8, 16, 48}) {
        const SineMappedGrid& g = sine_mapped_grid(n);
        const Eigen::MatrixXd& L = *sine_mapped_log_matrix(n);
        double worst = 0;
        for (int k = 1; k < n - 1; k += std::max(1, n / 6)) {  // interior rows; the edge rows below
            double s = 0;
            for (int j = 0; j < n; ++j) s += L(k, j) * f(g.c[j]);
            const double xk = g.x[k];
            // ln|sin(pi c/2) - x_k| = ln|c - c_k| + h(c), h smooth on [-1, 1] (nearly singular at 1 only).
            const double ck = g.c[k];
            auto h = [&](double c) {
                return c == ck ? std::log(0.5 * M_PI * std::cos(0.5 * M_PI * c))
                               : std::log(std::fabs((std::sin(M_PI * c / 2) - xk) / (c - ck)));
            };
            const double ref = log_integral(f, ck) + qags([&](double c) { return f(c) * h(c); }, -1, 1);
            worst = std::max(worst, std::fabs(s - ref));
        }
        // Edge row c_0 = -1: ln(1 + sin(pi c/2)) = 2 ln(1 + c) + ln((1 + sin(pi c/2))/(1 + c)^2), smooth rest.
        double edge = 0;
        for (int j = 0; j < n; ++j) edge += L(0, j) * f(g.c[j]);
        auto rest = [](double c) {
            const double u = 0.25 * M_PI * (1 + c);  // 1 + sin(pi c/2) = 2 sin^2(u)
            return c == -1 ? std::log(M_PI * M_PI / 8) : std::log(2 * std::sin(u) * std::sin(u) / ((1 + c) * (1 + c)));
        };
        const double edge_ref = 2 * log_integral(f, -1.0) + qags([&](double c) { return f(c) * rest(c); }, -1, 1);
        worst = std::max(worst, std::fabs(edge - edge_ref));
        std::printf("n = %d: max error %.2e\n", n, worst);
        EXPECT_LT(worst, previous);
        previous = worst;
    }
    EXPECT_LT(previous, 1e-13);
}
