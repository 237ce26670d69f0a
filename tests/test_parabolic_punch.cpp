// Parabolic punch (section 4): Hertz and elastic limits, an independent collocation method,
// convergence, and the paper's table.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>
#include <utility>
#include <vector>

#include "convergence_checks.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/extended_parabolic_system.hpp"
#include "spectral/assembly/parabolic_system.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "solvers/src/dense_lu.hpp"
#include "solvers/src/gmres.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/parabolic_punch.hpp"

using namespace punchkit;

namespace {

ParabolicPunchSolution solve(const LayerParameters& p, int n, Variant v = Variant::spectral) {
    return solve_parabolic_punch(KernelTable(p), {n, v, true, true});
}

// Independent discretization: collocation of the undifferentiated eq (4.1),
// int phi K(xi - x) dxi = pi (g0 + gamma x - x^2/2), with phi = sqrt(1-x^2) sum_k c_k U_k(x),
// unknowns c_0..c_{N-1}, gamma, g0 at N+2 Chebyshev points. Log part exact
// (-int sqrt(1-xi^2) U_k ln|xi-x| = (C_k - C_{k+2})/2, C_0 = pi ln 2, C_s = pi T_s/s), the
// regular part of F by Gauss–Chebyshev (second kind) quadrature, the separable
// kl (e^{w/mu} - 1) ln|w| through the sine multiplier E.
struct Collocated {
    double a, gamma, e, g;
};
Collocated collocation(const KernelTable& k, int n, int quad) {
    const LayerParameters& p = k.parameters();
    const int rows = n + 2, pad = 40;
    auto C = [](int s, double x) { return s == 0 ? M_PI * std::log(2.0) : M_PI * std::cos(s * std::acos(x)) / s; };
    auto Log = [&](int kk, double x) { return 0.5 * (C(kk, x) - C(kk + 2, x)); };
    const Eigen::MatrixXd E = p.viscous() ? sine_exponential_multiplier(n + pad, n, 1.0 / p.mu) : Eigen::MatrixXd();
    const std::vector<double> xc = chebyshev_nodes(rows);
    Eigen::MatrixXd A(rows, rows);
    Eigen::VectorXd b(rows);
    for (int j = 0; j < rows; ++j) {
        const double x = xc[j];
        std::vector<double> freg(quad);
        for (int i = 1; i <= quad; ++i) {
            const double xi = std::cos(i * M_PI / (quad + 1)), w = xi - x;
            const KernelTable::Pair r = k.regular_pair(std::fabs(w));
            freg[i - 1] = (w >= 0 ? r.plus : r.minus) - std::log(p.eps);
        }
        for (int kk = 0; kk < n; ++kk) {
            double v = Log(kk, x) + (kk == 0 ? M_PI / 2 * std::log(p.eps) : 0.0);
            for (int i = 1; i <= quad; ++i) {
                const double t = i * M_PI / (quad + 1);
                v += M_PI / (quad + 1) * std::sin(t) * std::sin((kk + 1) * t) * freg[i - 1];
            }
            if (p.viscous()) {
                double s = 0;
                for (int jj = 1; jj <= n + pad; ++jj) s += E(jj - 1, kk) * Log(jj - 1, x);
                v += p.kl * (-std::exp(-x / p.mu) * s + Log(kk, x));
            }
            A(j, kk) = v;
        }
        A(j, n) = -M_PI * x;  // gamma
        A(j, n + 1) = -M_PI;  // g0
        b(j) = -M_PI * x * x / 2;
    }
    const Eigen::VectorXd c = A.partialPivLu().solve(b);
    const double P = M_PI / 2 * c(0), r = std::sqrt(P);
    return {1 / r, c(n) / r, M_PI / 4 * c(1) / P / r, c(n + 1) / r};
}

}  // namespace

TEST(ParabolicPunch, HertzLimitOfAThickElasticLayer) {
    // kl = 0, eps -> infinity: F1(w/eps) -> constant, which leaves phi = sqrt(1-x^2)/rho (Hertz):
    // a sqrt(Theta_f/(P R)) = sqrt(2/pi), gamma = e = 0, p = (2/pi) sqrt(1-x^2).
    double prev = 1.0;  // |a - sqrt(2/pi)| at the previous eps
    for (double eps : {10.0, 100.0, 1000.0}) {
        const ParabolicPunchSolution s = solve({1.8, eps, 1.0, 0.0}, 32);
        const double d = std::fabs(s.a - std::sqrt(2 / M_PI));
        std::printf("  eps=%g: |a - sqrt(2/pi)| = %.3e (times eps^2: %.3f)\n", eps, d, d * eps * eps);
        EXPECT_LT(d * eps * eps, 1.0);  // the first correction of F1 is O((w/eps)^2)
        EXPECT_LT(d, prev / 50);        // falls like 1/eps^2
        prev = d;
        EXPECT_NEAR(s.gamma, 0.0, 1e-14);
        EXPECT_NEAR(s.e, 0.0, 1e-14);
        for (double x : {-0.7, 0.0, 0.4}) EXPECT_NEAR(s.pressure(x), 2 / M_PI * std::sqrt(1 - x * x), 2.0 / (eps * eps));
    }
}

TEST(ParabolicPunch, ElasticLayerIsSymmetric) {
    for (double eps : {0.25, 1.0, 8.0}) {
        const ParabolicPunchSolution s = solve({1.8, eps, 1.0, 0.0}, 48);
        EXPECT_NEAR(s.gamma, 0.0, 1e-14);
        EXPECT_NEAR(s.e, 0.0, 1e-14);
        EXPECT_NEAR(s.pressure(0.6), s.pressure(-0.6), 1e-14);
        // gamma = e = 0: the estimate must not turn their rounding-level changes into relative errors ~1
        EXPECT_LT(s.error_estimate, 1e-12) << "eps = " << eps;
    }
}

TEST(ParabolicPunch, MatchesAnIndependentCollocationMethod) {
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 600, 1000}, LayerParameters{1.8, 8, 600, 1000},
                                     LayerParameters{2.5, 1.0, 3.0, 50}, LayerParameters{1.2, 0.5, 1.0, 0.0}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 64, .variant = Variant::spectral, .error_estimate = false, .indentation = true});
        const Collocated c = collocation(k, 48, 400);
        auto close = [](double x, double y) { return std::fabs(x - y) <= 1e-10 * std::max(1.0, std::fabs(y)); };
        EXPECT_TRUE(close(s.a, c.a)) << p.describe() << " a " << s.a << " vs " << c.a;
        EXPECT_TRUE(close(s.gamma, c.gamma)) << p.describe() << " gamma " << s.gamma << " vs " << c.gamma;
        EXPECT_TRUE(close(s.e, c.e)) << p.describe() << " e " << s.e << " vs " << c.e;
        EXPECT_TRUE(close(s.g, c.g)) << p.describe() << " g " << s.g << " vs " << c.g;
    }
}

// g from the samples the assembly keeps equals g from the moment's own lookups, bit for bit (the same points:
// |cos theta_i - cos psi_j| = x_j - x_i on the same angles), and the matrix does not depend on keeping them.
TEST(ParabolicPunch, ForceKernelSamplesFromTheAssemblyGiveTheSameMoment) {
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 600, 1000}, LayerParameters{1.8, 0.01, 10, 1000},
                                     LayerParameters{2.5, 8, 1.0, 50}, LayerParameters{1.2, 0.5, 1.0, 0.0}}) {
        const KernelTable k(p);
        for (int n : {5, 32, 64}) {
            ForceKernelSamples force;
            const Eigen::MatrixXd M = parabolic_system_matrix(k, n, Variant::spectral, &force);
            ASSERT_GT(force.q(), 0) << p.describe();
            EXPECT_TRUE(M == parabolic_system_matrix(k, n, Variant::spectral)) << p.describe();
            const Eigen::VectorXd phi = Eigen::VectorXd::LinSpaced(n, 1.0, -0.5);
            const double kept = parabolic_force_kernel_moment(k, phi, Variant::spectral, &force);
            const double looked_up = parabolic_force_kernel_moment(k, phi, Variant::spectral);
            EXPECT_EQ(std::memcmp(&kept, &looked_up, sizeof kept), 0) << p.describe() << " n=" << n;
        }
    }
}

TEST(ParabolicPunch, MuLimitsGiveInstantaneousAndRelaxedLayers) {
    const ParabolicPunchSolution el = solve({1.8, 0.5, 1.0, 0.0}, 64);
    // mu -> infinity: instantaneous modulus (the kl = 0 solution)
    const ParabolicPunchSolution fast = solve({1.8, 0.5, 1e7, 10.0}, 64);
    EXPECT_NEAR(fast.a / el.a, 1.0, 1e-5);
    // mu -> 0: relaxed modulus Theta_f/(1 + kl): phi scales by 1/(1+kl), so a, g scale by sqrt(1+kl)
    double prev = 1.0;
    for (double mu : {0.03, 0.01}) {
        const ParabolicPunchSolution slow = solve({1.8, 0.5, mu, 1.0}, 256);
        const double d = std::fabs(slow.a / (el.a * std::sqrt(2.0)) - 1);
        EXPECT_LT(d, 2 * mu) << "mu=" << mu;
        EXPECT_LT(d, prev);
        prev = d;
    }
}

TEST(ParabolicPunch, SpectralConvergesGeometricallyPaperAlgebraically) {
    const KernelTable k({1.8, 0.25, 600, 1000});
    std::vector<double> s, p;
    for (int n : {4, 8, 16, 24}) s.push_back(solve_parabolic_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true, .indentation = true}).error_estimate);
    for (int n : {32, 64, 128, 256}) p.push_back(solve_parabolic_punch(k, {.n = n, .variant = Variant::paper, .error_estimate = true, .indentation = true}).error_estimate);
    const double rate = (std::log(s[3]) - std::log(s[0])) / 20.0;
    std::printf("  spectral estimates n=4..24: %.2e %.2e %.2e %.2e, rate %.3f per mode\n", s[0], s[1], s[2], s[3], rate);
    EXPECT_LT(rate, -0.5);
    test_support::expect_algebraic_orders(p, 32);
    const ParabolicPunchSolution a = solve_parabolic_punch(k, {.n = 64, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
    const ParabolicPunchSolution b = solve_parabolic_punch(k, {.n = 1024, .variant = Variant::paper, .error_estimate = true, .indentation = true});
    for (auto [x, y] : {std::pair{a.a, b.a}, {a.gamma, b.gamma}, {a.e, b.e}, {a.g, b.g}})
        EXPECT_NEAR(x, y, b.error_estimate * std::fabs(y));
}

TEST(ParabolicPunch, TwelveDigitsAtN128OnThePapersCases) {
    for (double eps : {0.25, 8.0})
        for (double mu : {600.0, 800.0, 1000.0}) {
            const KernelTable k({1.8, eps, mu, 1000});
            const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
            const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false, .indentation = true});
            for (auto [x, y] : {std::pair{s.a, r.a}, {s.gamma, r.gamma}, {s.e, r.e}, {s.g, r.g}})
                EXPECT_NEAR(x, y, 1e-12 * std::fabs(y)) << eps << " " << mu;
            EXPECT_LT(s.error_estimate, 1e-12);
        }
}

TEST(ParabolicPunch, PapersTableRowsThatMatchEveryPrintedDigit) {
    // Section 5, kappa = 1.8, eps = 8, mu = 600, 800, 1000 (the header "mu x 10^-2 = 6, 8, 10"), with
    // k lambda = lambda/beta = 1001: a, gamma, e x 10^2 match every printed digit (+-1 in the last).
    // The g row and the eps = 0.25 column do not; they are documented in docs/paper-table.md.
    const double mus[] = {600, 800, 1000};
    const double a[] = {90.94, 86.34, 83.98}, gamma[] = {131.27, 103.80, 85.42}, e[] = {-16.89, -12.56, -9.98};
    for (int i = 0; i < 3; ++i) {
        const ParabolicPunchSolution s = solve({1.8, 8.0, mus[i], 1001}, 64);
        EXPECT_NEAR(100 * s.a, a[i], 0.01 + 5e-12) << "mu=" << mus[i];
        EXPECT_NEAR(100 * s.gamma, gamma[i], 0.01 + 5e-12) << "mu=" << mus[i];
        EXPECT_NEAR(100 * s.e, e[i], 0.01 + 5e-12) << "mu=" << mus[i];
    }
}

TEST(ParabolicPunch, TheOtherMuReadingGivesTheRelaxedContactWidth) {
    // Reading the header as mu = 0.06..0.10 gives a ~ 11 (x 10^2: ~1100), nowhere near the printed 41.31.
    const ParabolicPunchSolution s = solve({1.8, 0.25, 0.1, 1000}, 256, Variant::paper);
    EXPECT_GT(100 * s.a, 1000.0);
}

TEST(ParabolicPunch, RejectsBadInput) {
    const KernelTable k({1.8, 0.25, 600, 1000});
    EXPECT_THROW(solve_parabolic_punch(k, {.n = 1, .variant = Variant::spectral, .error_estimate = true, .indentation = true}), InvalidParameter);
    EXPECT_THROW(solve_parabolic_punch(k, {.n = ParabolicPunchOptions::max_n + 1, .variant = Variant::spectral, .error_estimate = true, .indentation = true}),
                 InvalidParameter);
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 16, .variant = Variant::spectral, .error_estimate = false, .indentation = false});
    EXPECT_TRUE(std::isnan(s.g));
    EXPECT_THROW(s.pressure(1.2), InvalidParameter);
}

TEST(ParabolicPunch, WindowedSplitBelowMuOneAgreesWithThePaperScheme) {
    const KernelTable k({1.8, 0.25, 0.5, 1000});
    const ParabolicPunchSolution w = solve_parabolic_punch(k, {.n = 512, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
    const ParabolicPunchSolution pp = solve_parabolic_punch(k, {.n = 1024, .variant = Variant::paper, .error_estimate = false, .indentation = true});
    std::printf("  mu=0.5: windowed a=%.15g (est %.1e), paper n=1024 a=%.15g\n", w.a, w.error_estimate, pp.a);
    EXPECT_LT(w.error_estimate, 1e-10);
    for (auto [x, y] : {std::pair{w.a, pp.a}, {w.gamma, pp.gamma}, {w.e, pp.e}, {w.g, pp.g}})
        EXPECT_NEAR(x, y, 1e-7 * std::fabs(y));
}

TEST(ParabolicPunch, SineMappedCollocationCrossChecksTheOrthogonalPolynomialMethod) {
    // Sine-mapped collocation of the differentiated equation (forced where the automatic choice is the
    // orthogonal-polynomial method) against the orthogonal-polynomial method in x: a second discretization
    // with different unknowns, nodes, treatment of gamma (a column, not the solvability row) and of g0
    // (a nodal average of the undifferentiated equation, not eq 4.7).
    struct Case { LayerParameters p; int n_mapped, n_reference; double tol; };
    for (const Case& c : {Case{{1.8, 8, 1000, 1000}, 128, 128, 1e-12}, Case{{1.8, 0.25, 600, 1000}, 128, 128, 1e-12},
                          Case{{1.8, 8, 10, 3000}, 256, 2048, 1e-12}, Case{{1.8, 1, 1, 0}, 64, 64, 1e-13}}) {
        const KernelTable k(c.p);
        const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = c.n_mapped, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = Nodes::sine_mapped});
        const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = c.n_reference, .variant = Variant::spectral, .error_estimate = false, .indentation = true});
        ASSERT_TRUE((std::string(m.scheme) == "sine-mapped"));
        ASSERT_FALSE((std::string(r.scheme) == "sine-mapped"));
        auto rel = [](double x, double y) { return std::fabs(x - y) / std::max(1e-3, std::fabs(y)); };
        const double worst = std::max({rel(m.a, r.a), rel(m.gamma, r.gamma), rel(m.e, r.e), rel(m.g, r.g)});
        std::printf("  %s: worst relative difference %.1e\n", c.p.describe().c_str(), worst);
        EXPECT_LT(worst, c.tol);
        for (double x : {-0.9, 0.0, 0.6}) EXPECT_NEAR(m.pressure(x), r.pressure(x), 1e-11);
        EXPECT_EQ(m.pressure(1.0), 0.0);
    }
}

TEST(ParabolicPunch, SineMappedNodesResolveTheEdgeLayer) {
    // The edge layer (width ~mu/kl) at large kl/mu: the automatic (sine-mapped) scheme at modest n against
    // the independent orthogonal-polynomial method (Chebyshev nodes in x) at n = 2048, where it has converged
    // (its own N vs N/2 estimate is printed). Relative difference of the worst of a, gamma, e, g.
    // The issue's target: 12 digits at N <= 128 (with square collocation instead of the oversampled least
    // squares, N = 128 gave 1.6e-10 at kl/mu = 1e4; docs/method.md §4).
    struct Case { LayerParameters p; int n; double tol; };
    for (const Case& c : {Case{{1.8, 0.25, 1, 700}, 128, 1e-12}, Case{{1.8, 8, 1, 1000}, 128, 1e-12},
                          Case{{1.8, 1, 5, 10000}, 128, 1e-12}, Case{{1.8, 0.25, 1, 10000}, 128, 1e-12},
                          Case{{1.8, 1, 1, 1000}, 129, 1e-12}}) {  // odd n: c = 0 is a node and a collocation point
        const KernelTable k(c.p);
        ParabolicPunchOptions fine{.n = 2048, .variant = Variant::spectral, .error_estimate = true, .indentation = true, .nodes = Nodes::chebyshev};
        const ParabolicPunchSolution r = solve_parabolic_punch(k, fine);
        const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = c.n, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
        const ParabolicPunchSolution coarse = solve_parabolic_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = Nodes::chebyshev});
        ASSERT_TRUE((std::string(m.scheme) == "sine-mapped"));
        auto worst = [&r](const ParabolicPunchSolution& s) {
            auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
            return std::max({rel(s.a, r.a), rel(s.gamma, r.gamma), rel(s.e, r.e), rel(s.g, r.g)});
        };
        std::printf("  %s: sine-mapped n = %d: %.1e, its estimate %.1e (Chebyshev nodes n = 128: %.1e; reference "
                    "estimate %.1e)\n", c.p.describe().c_str(), c.n, worst(m), m.error_estimate, worst(coarse), r.error_estimate);
        EXPECT_LE(r.error_estimate, parabolic_rounding_floor);
        EXPECT_LT(worst(m), c.tol);
        EXPECT_GT(m.error_estimate, worst(m));  // honest: not below the error
        EXPECT_LT(m.error_estimate, 1e-9);  // and useful (N vs N/2 alone: up to 1e-4 here)
    }
}

TEST(ParabolicPunch, WindowedSplitOnSineMappedNodesResolvesTheEdgeLayer) {
    // mu < 1 with an edge layer (kl/mu >= 3000): the mapped scheme with the windowed split on the fine grid (before,
    // automatic Chebyshev nodes at n = 256 gave 3.5e-9 and 3.3e-10 here, 1.5e-3 at mu = 0.1, kl = 1000). Reference: the
    // independent orthogonal-polynomial method at n = 2048 (its own estimate ~1e-13; n = 1024 differs by up to 1.3e-13).
    for (const LayerParameters& p : {LayerParameters{1.8, 1, 0.3, 1000}, LayerParameters{2.4, 0.25, 0.1, 300}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution r = solve_parabolic_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = Nodes::chebyshev});
        const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
        ASSERT_STREQ(m.scheme, "sine-mapped") << p.describe();
        auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
        const double worst = std::max({rel(m.a, r.a), rel(m.gamma, r.gamma), rel(m.e, r.e), rel(m.g, r.g)});
        std::printf("  %s: sine-mapped n = 128: %.1e, its estimate %.1e\n", p.describe().c_str(), worst, m.error_estimate);
        EXPECT_LT(worst, 1e-12) << p.describe();  // measured 8.9e-14 (estimate 7.6e-13), 4.2e-14 (4.8e-14)
        EXPECT_GT(m.error_estimate, std::min(worst, 1e-13)) << p.describe();  // honest above the reference's own ~1e-13
        EXPECT_LT(m.error_estimate, 1e-10) << p.describe();
    }
}

namespace {
// The automatic scheme's solution at n (sine-mapped, checked) and its largest error in a, gamma, e, g against the
// orthogonal-polynomial method at n = 2048 on Chebyshev nodes (issue 13's measures), printed.
std::pair<ParabolicPunchSolution, double> sine_mapped_against_chebyshev_2048(const LayerParameters& p, int n) {
    const KernelTable k(p);
    const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 2048, .error_estimate = false, .nodes = Nodes::chebyshev});
    const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = n});
    EXPECT_STREQ(m.scheme, "sine-mapped") << p.describe();
    auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * r.a); };
    const double worst = std::max({rel(m.a, r.a), rel(m.gamma, r.gamma), rel(m.e, r.e), rel(m.g, r.g)});
    std::printf("  %s: n = %d: %.1e from the n = 2048 reference, estimate %.1e\n", p.describe().c_str(), n, worst,
                m.error_estimate);
    return {m, worst};
}
}  // namespace

TEST(ParabolicPunch, LighterOversamplingAboveN224KeepsTwelveDigits) {
    // Above n = 224 the least-squares rows oversample by 1.25 instead of 1.5 (mapped_derivative_rows.hpp). The hard
    // region at n = 256 must keep 12 digits with an honest estimate. Reference: the orthogonal-polynomial method at
    // n = 2048 (Chebyshev nodes, independent; it agrees with n = 4096 to 5e-14 and 7e-14). Measured 2.5e-13 and
    // 1.2e-13 (1.6e-13 and 8.4e-14 with 1.5 rows; the second 1.1e-13 with round 16's exact edge windows): a guard
    // against a regression, not a test of 1.25 against 1.5.
    EXPECT_EQ(sine_mapped_collocation_points(224), 335);  // ceil(1.5 x 223)
    EXPECT_EQ(sine_mapped_collocation_points(256), 319);  // ceil(1.25 x 255)
    for (const LayerParameters& p : {LayerParameters{1.8, 1.0, 0.03, 1000}, LayerParameters{1.8, 0.25, 0.1, 1e4}}) {
        const auto [m, worst] = sine_mapped_against_chebyshev_2048(p, 256);
        EXPECT_LT(worst, 1e-12) << p.describe();
        EXPECT_GE(m.error_estimate, worst) << p.describe();
        EXPECT_LE(m.error_estimate, 100.0 * std::max(worst, 1e-14)) << p.describe();
    }
}

TEST(ParabolicPunch, ExactEdgeWindowsGiveTwelveDigitsAtN128) {
    // From kl/mu = 5e4 the derivative rows whose window meets an edge take its log part exact in c
    // (derivative_rows_exact_edges); on the fine grid in x it converged only algebraically there. Reference: the
    // orthogonal-polynomial method at n = 2048 (Chebyshev nodes, independent; it agrees with the sine-mapped n = 256 to
    // 1.2e-13, 8e-14 and 3e-15 here, though its own estimates are ~1e-9). At n = 128 the fine grid's rows erred 1.2e-12
    // (under their estimate of 5e-13: issue 13's target 4), 1.7e-12 and 9.7e-13; these 3.5e-13, 2.4e-13, 1.9e-13.
    for (const LayerParameters& p : {LayerParameters{1.0, 0.25, 0.2, 1e4}, LayerParameters{2.5, 0.5, 0.15, 8000},
                                     LayerParameters{1.8, 1.0, 0.2, 1e4}}) {
        EXPECT_TRUE(derivative_rows_exact_edges(p)) << p.describe();
        const auto [m, worst] = sine_mapped_against_chebyshev_2048(p, 128);
        EXPECT_LT(worst, 5e-13) << p.describe();
        EXPECT_GE(m.error_estimate, worst) << p.describe();
    }
    EXPECT_FALSE(derivative_rows_exact_edges({1.8, 1.0, 0.1, 1000}));  // kl/mu = 1e4: the fine grid's rows
}

TEST(ParabolicPunch, SlowMotionBelowTheChebyshevGridsTakesTheMappedNodes) {
    // mu < 1/32: the Chebyshev-node windowed split samples the scale mu on at most 2048 points; at n = 256 (where the
    // edge-layer rule alone would pick Chebyshev nodes at kl/mu = 1000) it gave 7.7e-3 here, with an honest estimate.
    // Reference: the orthogonal-polynomial method at n = 2048 (Chebyshev nodes, its own estimate ~1e-12 here; its error
    // ~1e-11: the mapped n = 128, 192, 256 agree to 5e-16).
    const LayerParameters p{1.8, 1.0, 0.01, 10};
    const KernelTable k(p);
    const ParabolicPunchSolution r = solve_parabolic_punch(
        k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = Nodes::chebyshev});
    const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false, .indentation = true});
    EXPECT_STREQ(m.scheme, "sine-mapped");
    auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
    const double worst = std::max({rel(m.a, r.a), rel(m.gamma, r.gamma), rel(m.e, r.e), rel(m.g, r.g)});
    std::printf("  %s: automatic nodes, n = 256: %.1e from the n = 2048 reference\n", p.describe().c_str(), worst);
    EXPECT_LT(worst, 1e-10);  // measured 9.1e-12 at n = 128 (reference-limited)
    // and at n = 1024 (a --tol doubling step), where the Chebyshev nodes' estimate was 3.6e-4 at eps = mu = 0.01
    EXPECT_TRUE(parabolic_uses_sine_map(Variant::spectral, p, Nodes::automatic, 2 * parabolic_sine_map_max_n));
    EXPECT_FALSE(parabolic_uses_sine_map(Variant::spectral, p, Nodes::automatic, 4 * parabolic_sine_map_max_n));
    EXPECT_FALSE(parabolic_uses_sine_map(Variant::spectral, LayerParameters{1.8, 1.0, 0.1, 1000}, Nodes::automatic, 1024));
}

TEST(ParabolicPunch, ThinLayerMatchesTheIndependentCollocationAtN256) {
    // eps < 0.2: coefficient grids of 16/eps points. Reference: the collocation method above with a 3000-point
    // rule on the regular part. Before: 3e-4 (kl = 0) and 7e-4 (kl = 10) at eps = 0.01, N = 256.
    for (const LayerParameters& p : {LayerParameters{1.8, 0.01, 1.0, 0.0}, LayerParameters{3.0, 0.03, 1.0, 0.0},
                                     LayerParameters{1.8, 0.01, 100.0, 10.0}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false, .indentation = true});
        const Collocated c = collocation(k, 192, 3600);  // its own spread (n 160..192, quad 2400..3600) ~1e-11 in a, g
        const double err = std::max(std::fabs(s.a / c.a - 1), std::fabs(s.g / c.g - 1));
        const double derr = std::max(std::fabs(s.gamma - c.gamma), std::fabs(s.e - c.e)) / s.a;  // collocation noise ~1e-12
        std::printf("  %s: a %.15g (collocation %.15g), a and g %.1e, gamma and e %.1e of a\n", p.describe().c_str(), s.a,
                    c.a, err, derr);
        EXPECT_LT(err, 2e-11) << p.describe();
        EXPECT_LT(derr, 1e-10) << p.describe();
    }
}

// The solver's GMRES (n >= 256, eps >= 0.2, separable split) against the dense LU (an independent solver) on the
// assembled system (4.14): within its policy it must converge in its 20 iterations (else the solver falls back to the
// LU: slower, not wrong) and agree to rounding. Thinner layers (outside the policy) printed with a larger budget.
TEST(ParabolicPunch, GmresAgreesWithTheDenseLUOverTheBox) {
    struct Case {
        double kappa, eps, mu, kl;
    };
    double worst = 0.0;
    for (Case c : {Case{1.8, 0.25, 600, 1000}, Case{1.2, 100, 1.0, 1e4}, Case{2.5, 8, 30, 1e4}, Case{1.8, 1.0, 1e3, 1e4},
                   Case{3.0, 0.2, 1.0, 1e3}, Case{1.0, 0.25, 1e6, 10}, Case{1.8, 0.05, 3.0, 300}, Case{3.0, 0.01, 1e6, 10}})
        for (int n : {256, 512}) {
            const LayerParameters p{c.kappa, c.eps, c.mu, c.kl};
            const KernelTable k(p);
            const Eigen::MatrixXd M = parabolic_system_matrix(k, n, Variant::spectral);
            const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - M.bottomRows(n);
            Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
            b(0) = std::sqrt(M_PI / 2.0);
            const auto L = separable_log_part(p, n, Variant::spectral);
            ASSERT_TRUE(L) << p.describe();
            Eigen::SparseMatrix<double> P(n, n);
            P.setIdentity();
            P -= (c.kl / c.mu) * Eigen::SparseMatrix<double>(L->bottomRows(n));
            const bool in_policy = c.eps >= 0.2;
            const auto r = in_policy ? detail::preconditioned_gmres(A, b, P) : detail::preconditioned_gmres(A, b, P, 1e-14, 400);
            if (!in_policy && !r) {
                std::printf("%s n=%d: no convergence in 400 iterations\n", p.describe().c_str(), n);
                continue;
            }
            ASSERT_TRUE(r) << "GMRES did not converge in 20 iterations: " << p.describe() << " n=" << n;
            const Eigen::VectorXd x = detail::DenseLU(A).solve(b);
            const double d = (r->x - x).cwiseAbs().maxCoeff() / x.cwiseAbs().maxCoeff();
            EXPECT_LT(d, 1e-13) << p.describe() << " n=" << n;
            worst = std::max(worst, d);
            std::printf("%s n=%d: %d iterations, GMRES - LU %.1e\n", p.describe().c_str(), n, r->iterations, d);
        }
    std::printf("worst difference from the LU %.1e\n", worst);
}

TEST(ParabolicPunch, SlowMotionEstimateIsHonestWhereTheConvergenceStalls) {
    // eps = 0.25, mu = 0.1, kl = 1e3 on sine-mapped nodes: the error stalls between n = 64 and 72 (1.3e-8, 1.1e-8,
    // then 2.9e-10 at 80), where the geometric extrapolation 10 d(3n/4)^2/d(n/2) gave 1.6e-9, 4.6e-10, 5.3e-12 (below
    // the error). The estimate (estimate_levels.hpp: from 64 to 127 twice the change from 3n/4, from 128 three times
    // that from 7n/8) stays above it. Reference: the independent orthogonal-polynomial method at n = 2048 (Chebyshev
    // nodes; its own estimate 4e-16 here).
    const LayerParameters p{1.8, 0.25, 0.1, 1000};
    const KernelTable k(p);
    const ParabolicPunchSolution r = solve_parabolic_punch(
        k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = Nodes::chebyshev});
    for (int n : {64, 72, 80, 128}) {
        const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
        ASSERT_STREQ(m.scheme, "sine-mapped");
        auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
        const double worst = std::max({rel(m.a, r.a), rel(m.gamma, r.gamma), rel(m.e, r.e), rel(m.g, r.g)});
        std::printf("  n = %d: error %.1e, estimate %.1e\n", n, worst, m.error_estimate);
        EXPECT_GT(m.error_estimate, worst) << n;
    }
}

TEST(ParabolicPunch, EstimateIsHonestAndTightOverTheBox) {
    // Issue 13's target 4 on a sample of the box: at N = 128 and 256 the estimate at least the true error and at most
    // 100 max(error, 1e-14). Reference: the orthogonal-polynomial method on Chebyshev nodes at N = 2048 (independent
    // of the sine-mapped scheme the automatic policy takes for slow motion; its own estimate printed). Before the 7n/8
    // rule: eps = 0.01, mu = 3.16 erred by 7e-14 at N = 128 under an estimate of 1.1e-6 (the change from n/2). Before
    // the extrapolated 7n/8 level (estimate_levels.hpp): kappa 1.3, eps 2, mu 0.3, kl 6000 at N = 128 had 1.0e-11 for
    // an error of 8.1e-14 (120x; 2.0e-12 now).
    for (const LayerParameters& p : {LayerParameters{1.8, 0.01, 3.16, 1000}, LayerParameters{1.8, 1, 0.1, 1000},
                                     LayerParameters{3.0, 0.25, 0.3, 1000}, LayerParameters{1.2, 100, 1e6, 1000},
                                     LayerParameters{2.6, 3.16, 10, 10}, LayerParameters{1.3, 2.0, 0.3, 6000}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution r = solve_parabolic_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = true, .indentation = true, .nodes = Nodes::chebyshev});
        for (int n : {128, 256}) {
            const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n});
            const double t = std::max(std::fabs(r.gamma), 1e-3 * r.a), u = std::max(std::fabs(r.e), 1e-3 * r.a);
            const double error = std::max({std::fabs(s.a / r.a - 1), std::fabs(s.g / r.g - 1), std::fabs(s.gamma - r.gamma) / t,
                                           std::fabs(s.e - r.e) / u});
            std::printf("  %s, N = %d (%s): error %.1e, estimate %.1e (reference's %.1e)\n", p.describe().c_str(), n,
                        s.scheme, error, s.error_estimate, r.error_estimate);
            EXPECT_GE(s.error_estimate, error) << p.describe() << " n = " << n;
            EXPECT_LE(s.error_estimate, 100 * std::max(error, 1e-14)) << p.describe() << " n = " << n;
        }
    }
}

TEST(ParabolicPunch, EstimateIsHonestAtEveryNAroundTheRuleChange) {
    // eps = 0.25, mu = 1, kl = 1e3 on sine-mapped nodes: the error is not monotone in n (1.1e-8, 2.9e-9, 1.0e-8,
    // 1.25e-8 at n = 56, 63, 64, 65), so three times the change from 7n/8 alone gave 6.8e-9 at n = 65 (found by review);
    // below n = 128 the estimate takes twice the change from 3n/4 instead. Every n from 56 to 136, odd ones included,
    // against the orthogonal-polynomial method on Chebyshev nodes at n = 2048 (independent; its estimate 3e-13).
    const KernelTable k({1.8, 0.25, 1.0, 1000});
    const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 2048, .error_estimate = false, .nodes = Nodes::chebyshev});
    double worst = 0.0;
    for (int n = 56; n <= 136; ++n) {
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n});
        const double t = std::max(std::fabs(r.gamma), 1e-3 * r.a), u = std::max(std::fabs(r.e), 1e-3 * r.a);
        const double error = std::max({std::fabs(s.a / r.a - 1), std::fabs(s.g / r.g - 1), std::fabs(s.gamma - r.gamma) / t,
                                       std::fabs(s.e - r.e) / u});
        EXPECT_GE(s.error_estimate, error) << "n = " << n << " (" << s.scheme << ")";
        worst = std::max(worst, error / s.error_estimate);
    }
    std::printf("  largest error / estimate over n = 56 ... 136: %.2f\n", worst);
}

TEST(ParabolicPunch, IndentationEstimateCoversItsRounding) {
    // A thin stiff layer (kappa = 1, eps = 0.01, kl = 10, mu = 100): g0 = (P ln(2 eps) + pi/4 + ...)/pi cancels terms
    // ~5e5 x g, so g wandered with rounding alone (by 9e-10 between n = 256 and 512 with the moment's sums in double;
    // in round 22, in extended precision, by 1.1e-10 over n = 256 ... 512, the double sum of P ln(2 eps) and the moment)
    // while the solves at n and 7n/8 agree to 1e-16. Since round 23 the constant joins the extended sums
    // (parabolic_indentation_kernel_sum): g's spread over n is below 1e-13; since round 25 (the system and g's kernel in
    // long double) every quantity's is ~1e-14 (double: 4e-10). Independent check: the estimate at n = 256 is at least
    // the spread of a, gamma, e, g (the issue's measures) over n = 256 ... 512 (discretizations of one converged
    // solution) and over eps and kl moved by 1 ... 3 ulps (a rounding measure), and within 100x of max(it, 1e-14); the
    // double solution at n = 1024 agrees within the two estimates.
    const LayerParameters p{1.0, 0.01, 100, 10};
    const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable(p), {.n = 256});
    auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * s.a); };
    double g_over_n = 0.0, spread = 0.0;
    auto add = [&](const ParabolicPunchSolution& h) {
        spread = std::max({spread, std::fabs(h.a / s.a - 1), rel(h.gamma, s.gamma), rel(h.e, s.e), std::fabs(h.g / s.g - 1)});
    };
    for (int n : {320, 384, 448, 512}) {
        const ParabolicPunchSolution h = solve_parabolic_punch(KernelTable(p), {.n = n, .error_estimate = false});
        g_over_n = std::max(g_over_n, std::fabs(h.g / s.g - 1));
        add(h);
    }
    // n = 1024 in double (above extended_parabolic_max_n): within its own estimate of the long double solution
    const ParabolicPunchSolution d = solve_parabolic_punch(KernelTable(p), {.n = 1024});
    const double d_error = std::max({std::fabs(d.a / s.a - 1), rel(d.gamma, s.gamma), rel(d.e, s.e), std::fabs(d.g / s.g - 1)});
    std::printf("  n = 1024 (double) differs by %.1e, its estimate %.1e\n", d_error, d.error_estimate);
    EXPECT_LE(d_error, d.error_estimate + s.error_estimate);
    for (double LayerParameters::*field : {&LayerParameters::eps, &LayerParameters::kl})
        for (const double toward : {HUGE_VAL, 0.0}) {
            LayerParameters q = p;
            for (int i = 0; i < 3; ++i) {
                q.*field = std::nextafter(q.*field, toward);
                add(solve_parabolic_punch(KernelTable(q), {.n = 256, .error_estimate = false}));
            }
        }
    std::printf("  g's spread over n %.1e; every quantity's over n and last bits %.1e, estimate %.1e\n", g_over_n, spread,
                s.error_estimate);
    EXPECT_LT(g_over_n, 1e-13);  // 1.1e-10 with the double sum
    EXPECT_LT(spread, 2e-13);    // 4e-10 in double
    EXPECT_GE(s.error_estimate, spread);
    EXPECT_LE(s.error_estimate, 100 * std::max(spread, 1e-14));
}

// g0's moment sums q = 16/eps terms of size ~|ln eps| per angle into a cancellation ~|ln 2eps|/(pi a g) (here 940):
// in double those sums moved g by 4.1e-13 under last-bit changes of kl (round 21), in extended precision by 1.1e-16.
// Reference: the same quantity at inputs one to three ulps apart (a rounding measure, independent of the values).
TEST(ParabolicPunch, IndentationMomentSumsKeepGsRoundingBelowTheCancellation) {
    const double kl = 1000.0;
    double g0 = 0.0, spread = 0.0;
    for (int d = 0; d <= 3; ++d)
        for (const double toward : {HUGE_VAL, 0.0}) {
            if (d == 0 && toward == 0.0) continue;
            double k = kl;
            for (int i = 0; i < d; ++i) k = std::nextafter(k, toward);
            const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable({1.2, 0.01, 1e4, k}), {.n = 256, .error_estimate = false});
            if (d == 0) g0 = s.g;
            else spread = std::max(spread, std::fabs(s.g / g0 - 1));
        }
    std::printf("  g's spread over kl +- 1 ... 3 ulps: %.1e\n", spread);
    EXPECT_LT(spread, 3e-14);
}

// On an elastic layer gamma and e vanish by symmetry (an exact reference): what the solver returns is rounding, which
// the issue measures relative to 1e-3 a. On a thin incompressible layer it reached 8.3e-12 at eps = 0.05, n = 384,
// above the values' floor 8.1e-12 (round 21); the estimate covers it since round 22 (1.5 a/max(|v|, 3e-2 a) times
// the kernel's cancellation rounding) and stays within 100x of it.
TEST(ParabolicPunch, ElasticThinLayerEstimateCoversGammaAndEsRounding) {
    for (const double eps : {0.05, 0.08})
        for (const int n : {256, 320, 384, 448, 512}) {
            const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable({1.0, eps, 1.0, 0.0}), {.n = n});
            const double err = std::max(std::fabs(s.gamma), std::fabs(s.e)) / (1e-3 * s.a);
            EXPECT_GE(s.error_estimate, err) << "eps " << eps << " n " << n;
            EXPECT_LE(s.error_estimate, 100 * std::max(err, 1e-14)) << "eps " << eps << " n " << n;
        }
}

TEST(ParabolicPunch, ToleranceReusesThePreviousNAsItsEstimatesCoarseSolve) {
    // solve_parabolic_punch_to_tolerance hands each n's solution to the next doubling as the n/2 solve of its
    // estimate (the screen, estimate_levels.hpp). Independent check: every n of the doubling solved afresh by
    // solve_parabolic_punch (which solves n/2 itself) gives the very same estimate where the estimate is the n/2
    // change alone (the paper variant, forced Chebyshev nodes), and the last n the same outputs. With the automatic
    // scheme the doubling skips the finer levels far above the tolerance, so its estimates are at least the fresh ones.
    struct Case {
        LayerParameters p;
        Variant variant;
        Nodes nodes;
    };
    for (const Case& c : {Case{{1.8, 0.25, 0.3, 1e3}, Variant::spectral, Nodes::chebyshev},
                          Case{{1.8, 1.0, 10.0, 100.0}, Variant::paper, Nodes::automatic},
                          Case{{1.8, 0.25, 0.3, 1e3}, Variant::spectral, Nodes::automatic}}) {
        const KernelTable k(c.p);
        std::vector<std::pair<int, double>> steps;
        ParabolicPunchOptions o{.n = 16, .variant = c.variant, .nodes = c.nodes};
        o.progress = [&](int n, double estimate) { steps.emplace_back(n, estimate); };
        const ParabolicPunchSolution t = solve_parabolic_punch_to_tolerance(k, 1e-10, o, 256);
        ASSERT_GE(steps.size(), 3u) << "the doubling went through previous n's";
        ParabolicPunchOptions fresh = o;
        fresh.progress = nullptr;
        const bool screen_only = c.variant == Variant::paper || c.nodes == Nodes::chebyshev;
        for (const auto& [n, estimate] : steps) {
            fresh.n = n;
            const double e = solve_parabolic_punch(k, fresh).error_estimate;
            if (screen_only) EXPECT_EQ(estimate, e) << "mu = " << c.p.mu << ", n = " << n;
            else EXPECT_GE(estimate, e) << "mu = " << c.p.mu << ", n = " << n;
        }
        fresh.n = t.n;
        const ParabolicPunchSolution r = solve_parabolic_punch(k, fresh);
        EXPECT_EQ(t.a, r.a);
        EXPECT_EQ(t.gamma, r.gamma);
        EXPECT_EQ(t.g, r.g);
        EXPECT_STREQ(t.scheme, r.scheme);
    }
}

TEST(ParabolicPunch, ThinSlowCornerEstimateCoversTheScatterOverN) {
    // eps = mu = 0.01, kl = 1e3 (kl/mu = 1e5, the box's corner): the sine-mapped solutions stop converging at the
    // rounding of gamma and e (no reference resolves them further: Chebyshev nodes still move by 1e-10 from n = 2048
    // to 4096). The estimate at n = 512 must cover the scatter of the solutions around it (measured 2.2e-12 over
    // n = 448 ... 1024; 3.1e-12 over 448 ... 544; 1.2e-12 since the derivative rows take dF/dw by its terms), not only
    // its own change from n/2 (8.7e-13 there, before the slow-motion floor of estimate_floors, now 1.5e-11 here).
    const KernelTable k({1.8, 0.01, 0.01, 1000});
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 512});
    ASSERT_STREQ(s.scheme, "sine-mapped");
    auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * s.a); };
    double scatter = 0.0;
    for (int n : {448, 480, 544}) {
        const ParabolicPunchSolution o = solve_parabolic_punch(k, {.n = n, .error_estimate = false});
        scatter = std::max({scatter, std::fabs(o.a / s.a - 1), rel(o.gamma, s.gamma), rel(o.e, s.e)});
    }
    std::printf("  eps = mu = 0.01, kl = 1e3, n = 512: estimate %.1e, scatter over n = 448 ... 544 %.1e\n", s.error_estimate, scatter);
    EXPECT_GE(s.error_estimate, scatter);
}

// A thin incompressible layer in slow motion (kappa 1, eps 0.03, mu 0.05, kl 1e3): the kernel's cancellation moves
// gamma as much as a in absolute terms, so relative to gamma (gamma/a = 0.024) 42 times more. Two independent
// discretizations disagree by that much: the sine-mapped solutions scatter by 1.2e-10 in gamma over n = 256 ... 512,
// and Chebyshev nodes at n = 2048 give a gamma 1.4e-10 above their median (against n = 512: 1.3 of the kernel's
// rounding scale in units of a; 4096: 1.4). The estimate at n = 512 must cover both (it was 3.6e-11 before the floor
// of gamma and e in units of a, 5.2e-10 with it) and stay within 100x of them (issue 13, target 4).
TEST(ParabolicPunch, ThinIncompressibleSlowEstimateCoversTheSchemesDisagreementInGamma) {
    const KernelTable k({1.0, 0.03, 0.05, 1000.0});
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 512, .indentation = false});
    ASSERT_STREQ(s.scheme, "sine-mapped");
    std::vector<double> gammas;
    for (int n : {256, 320, 384, 448})
        gammas.push_back(solve_parabolic_punch(k, {.n = n, .error_estimate = false, .indentation = false}).gamma);
    gammas.push_back(s.gamma);
    std::sort(gammas.begin(), gammas.end());
    const double median = gammas[2], scale = std::max(std::fabs(median), 1e-3 * s.a);
    const double scatter = std::max(median - gammas.front(), gammas.back() - median) / scale;
    const ParabolicPunchSolution c =
        solve_parabolic_punch(k, {.n = 2048, .error_estimate = false, .indentation = false, .nodes = Nodes::chebyshev});
    const double disagreement = std::fabs(c.gamma - median) / scale;
    std::printf("  kappa 1, eps 0.03, mu 0.05, kl 1e3, n = 512: estimate %.1e, gamma's scatter over n = 256 ... 512 %.1e, "
                "Chebyshev n = 2048 against their median %.1e\n", s.error_estimate, scatter, disagreement);
    EXPECT_GT(disagreement, 3e-11);  // the disagreement is there to be covered
    EXPECT_GE(s.error_estimate, scatter);
    EXPECT_GE(s.error_estimate, disagreement);
    EXPECT_LE(s.error_estimate, 100.0 * std::max(scatter, disagreement));
}

namespace {
// The largest change of a, gamma, e (the estimate's measures) at n = 256 when kl moves by one to four ulps (eight
// solves: the largest of four had varied by 1.6x between builds whose samples round differently), and the solution at
// kl itself (with its estimate).
std::pair<ParabolicPunchSolution, double> last_bit_spread(double eps, double mu, double kl, Nodes nodes = Nodes::automatic) {
    ParabolicPunchSolution s = solve_parabolic_punch(KernelTable({1.8, eps, mu, kl}), {.n = 256, .nodes = nodes});
    auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * s.a); };
    double spread = 0.0;
    double up = kl, down = kl;
    for (int ulps = 1; ulps <= 4; ++ulps) {
        up = std::nextafter(up, 2 * kl), down = std::nextafter(down, 0.0);
        for (double k : {up, down}) {
            const ParabolicPunchSolution o =
                solve_parabolic_punch(KernelTable({1.8, eps, mu, k}), {.n = 256, .error_estimate = false, .nodes = nodes});
            spread = std::max({spread, std::fabs(o.a / s.a - 1), rel(o.gamma, s.gamma), rel(o.e, s.e)});
        }
    }
    std::printf("  eps = %g, mu = %g, kl = %g +- 4 ulps, n = 256 (%s): estimate %.1e, spread %.1e\n", eps, mu, kl, s.scheme,
                s.error_estimate, spread);
    return {std::move(s), spread};
}
}  // namespace

// In slow motion the solutions carry rounding noise that is nearly the same at every n, so the changes over n do not
// see it: kl moved by one to four ulps must not move a, gamma, e by more than the estimate (and the estimate not be far
// above it: issue 13, target 4). Sine-mapped, eps = 0.01, mu = 0.03, kl = 1e3: spread 9.5e-13 (1.0e-12 with the kernel's
// own samples in the derivative rows; over +-2 ulps 4.7e-13, 115x under the estimate 5.4e-11, and 7.5e-13), the floor
// 1.5e-13/min(eps, 1) of estimate_floors 1.5e-11 (until the derivative rows took dF/dw by its terms: spread 4e-11 against a floor of 1.7e-10).
// Chebyshev nodes (the windowed split; automatic only above n = 512 with mu < 1), eps = 0.01, mu = 0.2, kl = 10: spread
// ~9e-13 ... 1.6e-12, the estimate 4.1e-13 before the floor 6e-15/(min(eps, 1) mu) (3e-12 with it; against Chebyshev
// nodes at N = 2048 it erred 2.5e-12, the reference's own noise included).
TEST(ParabolicPunch, EstimateCoversTheNoiseOfLastBitChangesInSlowMotion) {
    for (auto [eps, mu, kl, nodes, scheme] : {std::tuple{0.01, 0.03, 1e3, Nodes::automatic, "sine-mapped"},
                                              std::tuple{0.01, 0.2, 10.0, Nodes::chebyshev, "windowed"}}) {
        const auto [s, spread] = last_bit_spread(eps, mu, kl, nodes);
        EXPECT_STREQ(s.scheme, scheme);
        EXPECT_GT(spread, 0.0);
        EXPECT_GE(s.error_estimate, spread) << "eps " << eps << " mu " << mu;
        EXPECT_LE(s.error_estimate, 100.0 * std::max(spread, 1e-14)) << "eps " << eps << " mu " << mu;
    }
}

// The derivative rows' rounding on sine-mapped nodes (issue 13, the parabolic punch in slow motion): kl moved by one or
// two ulps moved a, gamma, e at the corner eps = mu = 0.01, kl = 1e3 by 4.3e-10 (2.4e-11 at eps = 0.25, mu = 0.01, 1.8e-12
// at mu = 0.03) while the rows took dF/dw as -G + (kl/mu) ln|v/mu| (the rounding of (kl/mu) ln|v/mu| where dF/dw ~ 1/v)
// and the window's kl (1/mu) differed from the kernel's kl/mu in the last bit (a log singularity left in the smooth part,
// nearly constant in the row, which gamma absorbs); then 4.8e-13 and 4.4e-14 (KernelTable::dFdw_pairs). Over one to four
// ulps (last_bit_spread): 1.1e-12 and 2.8e-14 with the rows' smooth part from a table (4.3e-13 and 2.9e-14 from the
// kernel at every sample; the table's largest is at +-1 ulp, 4.0e-13 ... 5.7e-13 at +-2 ... 4).
TEST(ParabolicPunch, SlowMotionRoundingOnSineMappedNodesIsSmall) {
    for (auto [eps, mu, bound] : {std::tuple{0.01, 0.01, 2e-12}, std::tuple{0.25, 0.03, 2e-13}}) {
        const auto [s, spread] = last_bit_spread(eps, mu, 1e3);
        EXPECT_STREQ(s.scheme, "sine-mapped");
        EXPECT_LT(spread, bound) << "eps " << eps << " mu " << mu;
    }
}

// The windowed split on Chebyshev nodes (mu < 1: automatic above n = 512, or forced) cancels its exact log part against
// its remainder (row 0 at eps = 0.01, mu = 0.05, kl = 100: parts of 1.2e5 for rho gamma = 0.024), with a rounding of
// (3.5 ... 7.7)e-16 of the parts that has one sign and repeats at n = 1024, 2048, 4096: a bias the changes over n do not
// see (here gamma 6.4e-12 off, relative, under a previous estimate of 3.4e-12). Reference: the sine-mapped scheme at
// n = 512, an independent discretization (its n = 256, 512 and doubled fine grids agree to 5e-16 here; the
// undifferentiated equation fitted to either density gives its gamma to 1e-12, the Chebyshev one's to 1e-10:
// docs/method.md section 6, round 11). Below mu = 1/32 the Chebyshev kernel grid is capped under the scale mu until
// n ~ 64/mu: no bound there (gamma 6e-11 off at n = 256 ... 1024 while those solutions agree to 1e-16).
TEST(ParabolicPunch, ChebyshevWindowedEstimateCoversItsCancellation) {
    const LayerParameters p{1.0, 0.1, 0.05, 100};
    const KernelTable k(p);
    const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 512, .error_estimate = false, .indentation = false, .nodes = Nodes::sine_mapped});
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 1024, .indentation = false, .nodes = Nodes::chebyshev});
    EXPECT_STREQ(s.scheme, "windowed");
    const double v = 1e-3 * r.a;
    const double error = std::max({std::fabs(s.a / r.a - 1), std::fabs(s.gamma - r.gamma) / std::max(std::fabs(r.gamma), v),
                                   std::fabs(s.e - r.e) / std::max(std::fabs(r.e), v)});
    std::printf("  %s, Chebyshev n = 1024: error %.1e, estimate %.1e (its split's rounding %.1e)\n", p.describe().c_str(),
                error, s.error_estimate, s.error_floor);
    EXPECT_GT(error, 1e-12);  // the bias is there to be covered
    EXPECT_GE(s.error_estimate, error);
    EXPECT_LE(s.error_estimate, 100.0 * error);
    const LayerParameters q{2.835, 0.06545, 0.01357, 16.92};
    const KernelTable kq(q);
    const ParabolicPunchSolution c = solve_parabolic_punch(kq, {.n = 256, .indentation = false, .nodes = Nodes::chebyshev});
    EXPECT_TRUE(std::isinf(c.error_estimate)) << c.error_estimate;
    EXPECT_FALSE(c.resolved());
    const ParabolicPunchSolution m = solve_parabolic_punch(kq, {.n = 256, .indentation = false});
    EXPECT_STREQ(m.scheme, "sine-mapped");
    EXPECT_LT(m.error_estimate, 1e-11);
}

// The parabolic punch on a thin incompressible layer (as FlatPunch.ThinIncompressibleLayerEstimateCoversItsKernelsRounding):
// without g (whose own floor is larger there), the estimate of a, gamma, e was 3e-13 for a spread of 1.4e-10 under
// last-bit changes of eps (in gamma, which vanishes here, relative to 1e-3 a as the estimate measures it). Since round
// 23 gamma and e of an elastic layer are exact zeros (the symmetric contact) and a's floor is its own (2.3e-12 here);
// since round 25 the system is solved in long double (extended_parabolic_system.hpp): the spread is ~1e-15.
TEST(ParabolicPunch, ThinIncompressibleLayerEstimateCoversItsKernelsRounding) {
    const double eps = 0.0101;
    const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable({1.0, eps, 1.0, 0.0}), {.n = 256, .indentation = false});
    auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * s.a); };
    const double spread = test_support::largest_change_over_last_bits_of_eps({1.0, eps, 1.0, 0.0}, [&](const LayerParameters& q) {
        const ParabolicPunchSolution o = solve_parabolic_punch(KernelTable(q), {.n = 256, .error_estimate = false, .indentation = false});
        return std::max({std::fabs(o.a / s.a - 1), rel(o.gamma, s.gamma), rel(o.e, s.e)});
    });
    std::printf("  kappa = 1, eps = %g +- 3 ulps, n = 256 (%s): estimate %.1e, spread %.1e\n", eps, s.scheme, s.error_estimate,
                spread);
    EXPECT_LT(spread, 1e-13);  // in long double since round 25 (double: 1.4e-10)
    EXPECT_EQ(s.gamma, 0.0);
    EXPECT_EQ(s.e, 0.0);
    EXPECT_GE(s.error_estimate, spread);
    EXPECT_LE(s.error_estimate, 100.0 * std::max(spread, 1e-14));
}

// The long double system (extended_parabolic_system.hpp) is the double assembly's in more digits: entry by entry the
// two agree to the double one's rounding (H ~ 1/eps near w = 0, the log part ~ kl/mu), and so do g's kernel sums of
// one density; at n and at 2n the matrix at n is the same leading block (one shared transform).
TEST(ParabolicPunch, ExtendedSystemAgreesWithTheDoubleAssembly) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended assembly here (long double not wider than double, or built without fftw3l)";
    for (const LayerParameters& p : {LayerParameters{1.8, 0.05, 1.0, 0.0}, LayerParameters{1.0, 0.03, 3.0, 100.0},
                                     LayerParameters{3.0, 0.15, 1e4, 1e3},
                                     LayerParameters::with_spectrum(1.0, 0.03, {{100.0, 3.0}, {10.0, 1e3}})}) {
        const KernelTable k(p);
        const int n = 64;
        const Eigen::MatrixXd d = parabolic_system_matrix(k, n, Variant::spectral);
        const Eigen::MatrixXd e = extended_parabolic_system_matrix(k, n).cast<double>();
        const double worst = (d - e).cwiseAbs().maxCoeff();
        double parts = 1.0 / p.eps;
        for (const ViscousTerm& t : p.terms()) parts += t.kl / t.mu * std::exp(2.0 / t.mu);
        const double bound = 2.0 * std::numeric_limits<double>::epsilon() * parts;
        Eigen::VectorXd phi(n);  // a density with the decay of a solution's
        for (int i = 0; i < n; ++i) phi(i) = std::pow(0.7, i) / (1.0 + i);
        const double sum_d = parabolic_indentation_kernel_sum(k, phi, Variant::spectral);
        const double sum_e = extended_parabolic_indentation_kernel_sum(k, phi.cast<long double>());
        const double sum_bound = 2.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::fabs(std::log(p.eps))) * (1.0 + p.total_kl());
        std::printf("  %s: largest entry difference %.1e (bound %.1e), kernel sums %.1e apart (bound %.1e)\n",
                    p.describe().c_str(), worst, bound, std::fabs(sum_d - sum_e), sum_bound);
        EXPECT_LT(worst, bound);
        EXPECT_LT(std::fabs(sum_d - sum_e), sum_bound);
        const ExtendedMatrix twice = extended_parabolic_system_matrix(k, 2 * n);
        EXPECT_TRUE((twice.topLeftCorner(n + 1, n) - extended_parabolic_system_matrix(k, n)).cwiseAbs().maxCoeff() == 0.0L ||
                    p.viscous());  // the log part is formed per n (its Bessel band ends alike: equal to rounding)
    }
    EXPECT_FALSE(parabolic_system_is_extended({1.8, 0.25, 10.0, 100.0}, Variant::spectral, 64));   // not thin
    EXPECT_FALSE(parabolic_system_is_extended({1.8, 0.05, 0.5, 100.0}, Variant::spectral, 64));    // windowed
    EXPECT_FALSE(parabolic_system_is_extended({1.8, 0.05, 10.0, 100.0}, Variant::paper, 64));
    EXPECT_FALSE(parabolic_system_is_extended({1.8, 0.05, 10.0, 100.0}, Variant::spectral, 1024));  // the LU's n^3
    EXPECT_THROW(extended_parabolic_system_matrix(KernelTable({1.8, 0.05, 0.5, 100.0}), 64), NumericalFailure);
}

// Round 25: thin layers with every mu_i >= 1 (one term, a spectrum, or none) in long double. On a thin incompressible layer the double
// system's rounding moved gamma by 2.5e-10 and g by 2.4e-10 (kappa 1, eps 0.0101, mu 10, kl 100: the largest change under
// eps moved by 1 ... 3 ulps), where the estimate said 3.1e-9. Each case: that spread below 2e-13, the change to n = 512
// below 1e-13, the estimate at least both and at most 1e-12, and the sine-mapped nodes (an independent discretization,
// in double) within their own estimate. At kappa 1.8, mu 1e4, kl 1e3 the double Chebyshev solution's g had been 5.7e-12
// off (the same at every grid q; the mapped nodes and the long double system agree to 2e-14).
TEST(ParabolicPunch, ThinLayerInLongDoubleKeepsTwelveDigits) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended assembly here (long double not wider than double, or built without fftw3l)";
    for (const LayerParameters& p : {LayerParameters{1.0, 0.0101, 10.0, 100.0}, LayerParameters{1.0, 0.0101, 1.0, 0.0},
                                     LayerParameters{1.0, 0.0101, 1e3, 1e3}, LayerParameters{1.8, 0.0101, 1e4, 1e3},
                                     LayerParameters::with_spectrum(1.0, 0.0101, {{100.0, 3.0}, {30.0, 30.0}, {10.0, 1e3}})}) {
        const KernelTable k(p);
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 256, .nodes = Nodes::chebyshev});
        const double v = 1e-3 * s.a;
        auto error_of = [&](const ParabolicPunchSolution& o) {
            return std::max({std::fabs(o.a / s.a - 1), std::fabs(o.g / s.g - 1), std::fabs(o.gamma - s.gamma) / std::max(std::fabs(s.gamma), v),
                             std::fabs(o.e - s.e) / std::max(std::fabs(s.e), v)});
        };
        const double spread = test_support::largest_change_over_last_bits_of_eps(p, [&](const LayerParameters& q) {
            return error_of(solve_parabolic_punch(KernelTable(q), {.n = 256, .error_estimate = false, .nodes = Nodes::chebyshev}));
        });
        const double change = error_of(solve_parabolic_punch(k, {.n = 512, .error_estimate = false, .nodes = Nodes::chebyshev}));
        const ParabolicPunchSolution mapped = solve_parabolic_punch(k, {.n = 512, .nodes = Nodes::sine_mapped});
        const double independent = error_of(mapped);
        std::printf("  %s, n = 256 (%s): estimate %.1e, spread over eps +- 3 ulps %.1e, change to n = 512 %.1e; sine-mapped "
                    "(double, n = 512) differs by %.1e (its estimate %.1e)\n",
                    p.describe().c_str(), s.scheme, s.error_estimate, spread, change, independent, mapped.error_estimate);
        EXPECT_LT(spread, 2e-13);
        EXPECT_LT(change, 1e-13);
        EXPECT_GE(s.error_estimate, std::max(spread, change));
        EXPECT_LE(s.error_estimate, 1e-12);
        EXPECT_LE(independent, mapped.error_estimate + s.error_estimate);
        if (p.kappa > 1.0) {
            EXPECT_LT(std::fabs(mapped.g / s.g - 1), 1e-13);  // the double Chebyshev g: 5.7e-12 off
        }
    }
    // One transform serves every n: the solve at n = 128 is the same before and after one at 256 (and the estimate's
    // coarse solves read it too).
    const KernelTable fresh({1.2, 0.0303, 30.0, 10.0});
    const ParabolicPunchSolution before = solve_parabolic_punch(fresh, {.n = 128, .error_estimate = false});
    solve_parabolic_punch(fresh, {.n = 256, .error_estimate = false});
    const ParabolicPunchSolution after = solve_parabolic_punch(fresh, {.n = 128, .error_estimate = false});
    EXPECT_EQ(before.a, after.a);
    EXPECT_EQ(before.gamma, after.gamma);
    EXPECT_EQ(before.g, after.g);
}

// g's kernel term of a wake, kl [pi ln 2 - pi e^{x/mu} L(x)] (wake_log_potential): as written, its two ~pi ln 2 terms
// cancel into ~x/mu, and their rounding, kl pi ln 2 u, had put g off by 6.8e-13 at eps 0.25, mu 3162, kl 1e3 and
// 1.6e-12 at eps 0.1 (against the sine-mapped nodes and, at eps 0.1, the long double system, which agree to 1e-14;
// Chebyshev nodes at every N share the term). The function against the written form in long double, and g on
// Chebyshev nodes against the sine-mapped nodes (an independent discretization whose g comes from its own rows).
TEST(ParabolicPunch, WakeTermOfTheIndentationKeepsItsDigits) {
    for (const double mu : {1.0, 30.0, 3162.0, 1e6}) {
        const double z = 1.0 / mu;
        const std::vector<double> b = exponential_chebyshev_coefficients(60, z);
        const std::vector<long double> bl = exponential_chebyshev_coefficients_extended(60, z);
        for (const double x : {-0.999, -0.3, 0.01, 0.5, 0.98}) {
            double S = 0.0, t0 = 1.0, t1 = x;  // T_m(x) by the recurrence (T_1 = x exactly)
            long double L = bl[0] * logl(2.0L), u0 = 1.0L, u1 = x;
            for (int m = 1; m < 60; ++m) {
                S += b[m] * t1 / m;
                L += bl[m] * u1 / m;
                const double t2 = 2.0 * x * t1 - t0;
                const long double u2 = 2.0L * x * u1 - u0;
                t0 = t1, t1 = t2, u0 = u1, u1 = u2;
            }
            const long double written = 3.141592653589793238L * (logl(2.0L) - expl(x * static_cast<long double>(z)) * L);
            const double v = wake_log_potential(x, z, bessel_i0_minus_one(z), S);
            // the rounding of its parts (S ~ z; the written form's own in long double: ~pi ln 2 2^-64)
            const double parts = M_PI * (std::log(2.0) * (std::fabs(std::expm1(x * z)) + std::exp(x * z) * bessel_i0_minus_one(z)) +
                                         std::exp(x * z) * std::fabs(S));
            EXPECT_LT(std::fabs(v - static_cast<double>(written)), 8.0 * std::numeric_limits<double>::epsilon() * parts + 1e-18)
                << "mu " << mu << " x " << x;  // the written form in double: ~5e-16
        }
    }
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 3162.0, 1e3}, LayerParameters{1.8, 1.0, 1e5, 1e4},
                                     LayerParameters{1.8, 0.25, 100.0, 1e4}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution c = solve_parabolic_punch(k, {.n = 256, .error_estimate = false, .nodes = Nodes::chebyshev});
        const ParabolicPunchSolution m = solve_parabolic_punch(k, {.n = 256, .error_estimate = false, .nodes = Nodes::sine_mapped});
        std::printf("  %s: g on Chebyshev against sine-mapped nodes %.1e\n", p.describe().c_str(), std::fabs(c.g / m.g - 1));
        EXPECT_LT(std::fabs(c.g / m.g - 1), 1e-13);
    }
}

// Round 25's gamma and e floors from kappa = 1.2 (parabolic_punch.cpp, folded_gamma_e_floor), on thin layers with mu >= 1:
// at kappa 1.8, eps 0.0101, mu 100, kl 10 e changed by 0.15 r under last-bit changes of eps against a floor of 12 r,
// so --tol 1e-12 stopped at exit 4. Each case: the estimate (n = 600) at least the spread of a, gamma, e under eps
// moved by 1 ... 3 ulps (the rounding it must cover), and within 100x of max(spread, the error against Chebyshev
// nodes at N = 1024, 1e-14); the first also reaches 1e-12 by doubling n. mu = 1 keeps gamma's larger coefficient.
// Those floors are the double assembly's: from round 25 thin layers are solved in long double up to n = 512, so the
// cases are solved at n = 600 (and the doubling reaches 1e-12 in long double).
TEST(ParabolicPunch, ThinLayerGammaAndEFloorsCoverTheirRoundingFromKappaOnePointTwo) {
    for (const LayerParameters& p : {LayerParameters{1.8, 0.0101, 100.0, 10.0}, LayerParameters{1.2, 0.0101, 1.0, 10.0},
                                     LayerParameters{3.0, 0.02, 1e4, 1e3}}) {
        const KernelTable k(p);
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 600, .indentation = false});
        ASSERT_STREQ(s.scheme, "separable");
        auto rel = [&](double x, double y) { return std::fabs(x - y) / std::max(std::fabs(y), 1e-3 * s.a); };
        auto error_of = [&](const ParabolicPunchSolution& o) {
            return std::max({std::fabs(o.a / s.a - 1), rel(o.gamma, s.gamma), rel(o.e, s.e)});
        };
        const double spread = test_support::largest_change_over_last_bits_of_eps(p, [&](const LayerParameters& q) {
            return error_of(solve_parabolic_punch(KernelTable(q), {.n = 600, .error_estimate = false, .indentation = false}));
        });
        const double error = error_of(solve_parabolic_punch(
            k, {.n = 1024, .error_estimate = false, .indentation = false, .nodes = Nodes::chebyshev}));
        std::printf("  kappa %g eps %g mu %g kl %g, n = 600: estimate %.1e, spread %.1e, against N = 1024 %.1e\n", p.kappa, p.eps, p.mu,
                    p.kl, s.error_estimate, spread, error);
        EXPECT_GE(s.error_estimate, spread);
        EXPECT_GE(s.error_estimate, error);
        EXPECT_LE(s.error_estimate, 100.0 * std::max({spread, error, 1e-14}));
    }
    const ParabolicPunchSolution t = solve_parabolic_punch_to_tolerance(KernelTable({1.8, 0.0101, 100.0, 10.0}), 1e-12, {.n = 64});
    EXPECT_LE(t.error_estimate, 1e-12) << t.n;
    EXPECT_LE(t.n, 512);
}

// Issue 13's measure of a parabolic solution's error against a reference: a, g relative, gamma and e relative to
// max(|v|, 1e-3 a).
namespace {
double issue13_error(const ParabolicPunchSolution& s, const ParabolicPunchSolution& r) {
    const double v = 1e-3 * r.a;
    return std::max({std::fabs(s.a / r.a - 1), std::fabs(s.g / r.g - 1), std::fabs(s.gamma - r.gamma) / std::max(std::fabs(r.gamma), v),
                     std::fabs(s.e - r.e) / std::max(std::fabs(r.e), v)});
}
// The automatic solve at n, which must be sine-mapped with an estimate at least its error, against Chebyshev nodes at
// N = 2048 (the orthogonal-polynomial method): the error (issue13_error), the estimate into *estimate.
double mapped_error_against_chebyshev(const LayerParameters& p, int n, double* estimate) {
    const KernelTable k(p);
    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n});
    const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 2048, .error_estimate = false, .nodes = Nodes::chebyshev});
    const double err = issue13_error(s, r);
    std::printf("  %s n = %d: error %.1e, estimate %.1e\n", s.scheme, n, err, s.error_estimate);
    EXPECT_STREQ(s.scheme, "sine-mapped");
    EXPECT_GE(s.error_estimate, err);
    *estimate = s.error_estimate;
    return err;
}
}  // namespace

// The same region for the parabolic punch (mu >= 1, kl/mu > 300 on a thin layer beyond kl/mu = 3000: sine-mapped):
// the derivative rows' separable split on the n nodes had erred 10.7 (relative, its estimate 2.2) at N = 256 here;
// with the fine grid 12 digits. Reference: Chebyshev nodes at N = 2048 (the orthogonal-polynomial method).
TEST(ParabolicPunch, ThinLayerAboveMuOneOnSineMappedNodesUsesTheFineGrid) {
    double estimate = 0.0;
    EXPECT_LT(mapped_error_against_chebyshev({1.181, 0.01117, 1.088, 3641.0}, 256, &estimate), 1e-11);
    EXPECT_LE(estimate, 1e-10);
}

// Below n eps = 32 the mapped nodes do not resolve the scale eps in the contact's middle (sparser there than Chebyshev
// nodes): at eps = 0.08, mu = 1, kl = 1e4, N = 128 the n-node separable split erred 4.9e-4 (estimate 1.4e-2); with the
// fine grid 12 digits (mapped_separable_uses_fine_grid). Reference: Chebyshev nodes at N = 2048.
TEST(ParabolicPunch, MappedNodesTakeTheFineGridBelowThirtyTwoNodesPerUnitEps) {
    double estimate = 0.0;
    EXPECT_LT(mapped_error_against_chebyshev({1.4, 0.08, 1.0, 1e4}, 128, &estimate), 1e-11);
}

// As the flat punch's test: eps = 0.01, kl/mu = 1e3 takes the mapped nodes below n = 6 sqrt(kl/mu) (Chebyshev nodes
// erred 9.8e-8 at N = 128 here), Chebyshev nodes from there. Reference: Chebyshev nodes at N = 2048 (double; from round 25
// n = 256 is solved in long double, whose error against it is mostly the reference's rounding).
TEST(ParabolicPunch, ThinLayerWithAnEdgeLayerTakesTheNodesThatResolveIt) {
    const KernelTable k({1.8, 0.01, 1.0, 1000.0});
    const ParabolicPunchSolution r = solve_parabolic_punch(k, {.n = 2048, .nodes = Nodes::chebyshev});  // its estimate: 7e-13
    for (const int n : {128, 256}) {
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n});
        const double err = issue13_error(s, r);
        std::printf("  %s n = %d: error %.1e, estimate %.1e (the reference's %.1e)\n", s.scheme, n, err, s.error_estimate,
                    r.error_estimate);
        EXPECT_STREQ(s.scheme, n == 128 ? "sine-mapped" : "separable");
        EXPECT_LT(err, 1e-12);
        EXPECT_GE(s.error_estimate + r.error_estimate, err);  // the reference is in double: its rounding is the larger
        EXPECT_LE(s.error_estimate, 1e-11);
    }
    const ParabolicPunchSolution c = solve_parabolic_punch(k, {.n = 128, .error_estimate = false, .nodes = Nodes::chebyshev});
    EXPECT_GT(issue13_error(c, r), 1e-10);  // the case needs the choice
}
