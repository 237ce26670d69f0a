// Flat punch (section 3): limits, an independent Galerkin discretization, convergence, errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>

#include "convergence_checks.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/windowed_log.hpp"
#include "spectral/assembly/extended_flat_matrix.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"
#include "spectral/kernel/extended_grid.hpp"
#include "spectral/kernel/extended_viscous_table.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"

using namespace punchkit;

namespace {
// Issue 13's measure of a flat-punch solution's error against a reference: P relative, e absolute.
double issue13_error(const FlatPunchSolution& s, const FlatPunchSolution& r) {
    return std::max(std::fabs(s.P_per_g / r.P_per_g - 1), std::fabs(s.e_over_a - r.e_over_a));
}
}  // namespace

namespace {

FlatPunchSolution solve(const LayerParameters& p, int n, Variant v = Variant::spectral) {
    return solve_flat_punch(KernelTable(p), {n, v, true});
}

// Independent discretization for kl = 0: Galerkin in T_j(x)/sqrt(1-x^2), j < m, with the log
// operator exact (relation 3.5: -int T_j ln|xi-x| / sqrt(1-xi^2) = pi T_j(x)/j, pi ln 2 for j = 0)
// and the F1 part by a q-point tensor Gauss–Chebyshev rule. Returns P/(Theta_f a g) = pi a_0.
double galerkin_elastic_force(const KernelTable& k, int m, int q) {
    const double eps = k.parameters().eps;
    const std::vector<double> x = chebyshev_nodes(q), th = chebyshev_angles(q);
    Eigen::MatrixXd T(m, q);  // T_i(x_a)
    for (int i = 0; i < m; ++i)
        for (int a = 0; a < q; ++a) T(i, a) = std::cos(i * th[a]);
    Eigen::MatrixXd F(q, q);
    for (int a = 0; a < q; ++a)
        for (int b = 0; b < q; ++b) F(a, b) = k.F1((x[b] - x[a]) / eps);
    Eigen::MatrixXd G = (M_PI / q) * (M_PI / q) * (T * F * T.transpose());
    G(0, 0) += M_PI * M_PI * std::log(2 * eps);
    for (int i = 1; i < m; ++i) G(i, i) += M_PI * M_PI / (2.0 * i);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
    rhs(0) = M_PI * M_PI;
    const Eigen::VectorXd a = G.partialPivLu().solve(rhs);
    return M_PI * a(0);
}

}  // namespace

TEST(FlatPunch, HalfSpaceLimitForAThickElasticLayer) {
    // kl = 0, eps -> infinity: F1(w/eps) -> F1(0), so Phi is constant, p = 1/(pi sqrt(1-x^2)) and
    // P/(Theta_f a g) = pi/(ln(2 eps) + F1(0)) (paper's normalization, eq 4.7 with F = F1(0)).
    double prev = 1.0;
    for (double eps : {10.0, 100.0, 1000.0}) {  // prev: rel * eps^2 of the previous eps
        const KernelTable k({1.8, eps, 1.0, 0.0});
        const FlatPunchSolution s = solve_flat_punch(k, {.n = 32, .variant = Variant::spectral, .error_estimate = true});
        const double limit = M_PI / (std::log(2 * eps) + k.F1(0.0));
        const double rel = std::fabs(s.P_per_g / limit - 1);
        // the next term of F1 is F1''(0) w^2/(2 eps^2), so rel * eps^2 stays bounded (it falls like 1/ln eps)
        std::printf("  eps=%g: relative difference %.3e, times eps^2 %.3f\n", eps, rel, rel * eps * eps);
        EXPECT_LT(rel * eps * eps, 0.5) << "eps=" << eps;
        EXPECT_LT(rel * eps * eps, prev);
        prev = rel * eps * eps;
        for (double x : {-0.8, 0.0, 0.6}) EXPECT_NEAR(s.pressure(x), 1 / (M_PI * std::sqrt(1 - x * x)), 0.3 / (eps * eps));
    }
}

TEST(FlatPunch, ElasticLayerIsSymmetricAndMatchesGalerkin) {
    for (double eps : {0.25, 1.0, 8.0}) {
        for (double kappa : {1.0, 1.8, 3.0}) {
            const KernelTable k({kappa, eps, 1.0, 0.0});
            const FlatPunchSolution s = solve_flat_punch(k, {.n = 96, .variant = Variant::spectral, .error_estimate = true});
            EXPECT_NEAR(s.e_over_a, 0.0, 1e-14);
            EXPECT_NEAR(s.Phi(0.7), s.Phi(-0.7), 1e-13);
            EXPECT_NEAR(s.sif_left, s.sif_right, 1e-13);
            const double galerkin = galerkin_elastic_force(k, 48, 160);
            EXPECT_NEAR(s.P_per_g, galerkin, 1e-10 * galerkin) << "eps=" << eps << " kappa=" << kappa;
        }
    }
}

TEST(FlatPunch, LargeMuGivesTheInstantaneousElasticLayer) {
    // mu -> infinity: K2 -> 0 like ln(mu)/mu, the solution tends to kl = 0.
    const double elastic = solve({1.8, 0.5, 1.0, 0.0}, 64).P_per_g;
    double prev = 1.0;
    for (double mu : {1e4, 1e6, 1e8}) {
        const double d = std::fabs(solve({1.8, 0.5, mu, 10.0}, 64).P_per_g / elastic - 1);
        EXPECT_LT(d, 20.0 / mu);
        EXPECT_LT(d, prev);
        prev = d;
    }
}

TEST(FlatPunch, SmallMuGivesTheRelaxedElasticLayer) {
    // mu -> 0: the kernel tends to (1 + kl) K1: P tends to P_elastic / (1 + kl) (relaxed modulus).
    const double elastic = solve({1.8, 0.5, 1.0, 0.0}, 64).P_per_g;
    double prev = 1.0;
    for (double mu : {0.1, 0.03, 0.01}) {
        const FlatPunchSolution s = solve({1.8, 0.5, mu, 1.0}, 1024);
        const double d = std::fabs(s.P_per_g * 2.0 / elastic - 1);
        EXPECT_LT(d, 0.3 * mu + 5 * s.error_estimate) << "mu=" << mu;
        EXPECT_LT(d, prev);
        prev = d;
    }
}

TEST(FlatPunch, SpectralConvergesGeometricallyPaperAlgebraically) {
    const KernelTable k({1.8, 0.25, 600, 1000});
    std::vector<double> spectral, paper;
    for (int n : {8, 16, 32, 64}) spectral.push_back(solve_flat_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true}).error_estimate);
    for (int n : {64, 128, 256, 512}) paper.push_back(solve_flat_punch(k, {.n = n, .variant = Variant::paper, .error_estimate = true}).error_estimate);
    // geometric: log(error) falls at least linearly in n (fitted rate over 8..64 below -0.25 per point)
    const double rate = (std::log(spectral[3]) - std::log(spectral[0])) / (64 - 8);
    std::printf("  spectral estimates n=8..64: %.2e %.2e %.2e %.2e, rate %.3f per point\n", spectral[0], spectral[1],
                spectral[2], spectral[3], rate);
    EXPECT_LT(rate, -0.25);
    test_support::expect_algebraic_orders(paper, 64);
    // both agree where converged: the paper variant at n = 1024 within its own estimate
    const FlatPunchSolution a = solve_flat_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = true});
    const FlatPunchSolution b = solve_flat_punch(k, {.n = 1024, .variant = Variant::paper, .error_estimate = true});
    EXPECT_NEAR(a.P_per_g, b.P_per_g, b.error_estimate * b.P_per_g);
    EXPECT_NEAR(a.e_over_a, b.e_over_a, b.error_estimate);
}

TEST(FlatPunch, TwelveDigitsAtN128AtThePapersCases) {
    for (double eps : {0.25, 8.0})
        for (double mu : {600.0, 800.0, 1000.0}) {
            const KernelTable k({1.8, eps, mu, 1000});
            const FlatPunchSolution s = solve_flat_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = true});
            const FlatPunchSolution r = solve_flat_punch(k, {.n = 512, .variant = Variant::spectral, .error_estimate = false});
            EXPECT_NEAR(s.P_per_g, r.P_per_g, 1e-12 * std::fabs(r.P_per_g)) << eps << " " << mu;
            EXPECT_NEAR(s.e_over_a, r.e_over_a, 1e-12 * std::fabs(r.e_over_a)) << eps << " " << mu;
            // the estimate is honest: it bounds the difference to the n = 512 solution
            EXPECT_LE(std::fabs(s.P_per_g / r.P_per_g - 1), std::max(s.error_estimate, 1e-14));
        }
}

TEST(FlatPunch, ThickLayerAtThePapersSpeedsHasTension) {
    // eps = 8, mu = 600: the linear solution's pressure turns negative over the trailing part.
    const FlatPunchSolution s = solve({1.8, 8.0, 600, 1000}, 64);
    EXPECT_LT(s.min_Phi, 0.0);
    EXPECT_GT(s.Phi(-0.9), 0.0);
    EXPECT_LT(s.Phi(0.5), 0.0);
}

TEST(FlatPunch, RejectsBadInput) {
    const KernelTable k({1.8, 0.25, 600, 1000});
    EXPECT_THROW(solve_flat_punch(k, {.n = 1, .variant = Variant::spectral, .error_estimate = true}), InvalidParameter);
    EXPECT_THROW(solve_flat_punch(k, {.n = FlatPunchOptions::max_n + 1, .variant = Variant::spectral, .error_estimate = true}), InvalidParameter);
    const KernelTable narrow({1.8, 0.25, 600, 1000}, {.w_max = 1.0});
    EXPECT_THROW(solve_flat_punch(narrow, {.n = 16, .variant = Variant::spectral, .error_estimate = true}), InvalidParameter);
    const FlatPunchSolution s = solve_flat_punch(k, {.n = 16, .variant = Variant::spectral, .error_estimate = false});
    EXPECT_THROW(s.Phi(1.5), InvalidParameter);
    EXPECT_THROW(s.pressure(1.0), InvalidParameter);
    EXPECT_THROW(parse_variant("fast"), InvalidParameter);
}

TEST(FlatPunch, WindowedSplitBelowMuOneConvergesAndAgreesWithThePaperScheme) {
    // mu < 1: the spectral variant splits off only a windowed singular part (windowed_log.hpp).
    // Reference: the paper's scheme (3.7) at n = 2048 (algebraic, error ~1e-8 here), and the
    // windowed scheme's own convergence between n = 512 and 1024.
    const KernelTable k({1.8, 0.25, 0.5, 1000});
    const FlatPunchSolution w = solve_flat_punch(k, {.n = 1024, .variant = Variant::spectral, .error_estimate = false});
    EXPECT_STREQ(w.scheme, "windowed");  // n >= 8 sqrt(kl/mu): Chebyshev nodes
    const FlatPunchSolution w2 = solve_flat_punch(k, {.n = 512, .variant = Variant::spectral, .error_estimate = false});
    const FlatPunchSolution pp = solve_flat_punch(k, {.n = 2048, .variant = Variant::paper, .error_estimate = false});
    EXPECT_NEAR(w.P_per_g, w2.P_per_g, 1e-10 * w.P_per_g);
    EXPECT_NEAR(w.e_over_a, w2.e_over_a, 1e-10);
    EXPECT_NEAR(w.P_per_g, pp.P_per_g, 1e-7 * w.P_per_g);
    EXPECT_NEAR(w.e_over_a, pp.e_over_a, 1e-7);
}

TEST(FlatPunch, EightDigitsAtMuPointOneWithN1024) {
    const KernelTable k({1.8, 1.0, 0.1, 100});
    const FlatPunchSolution a = solve_flat_punch(k, {.n = 512, .variant = Variant::spectral, .error_estimate = false});
    const FlatPunchSolution b = solve_flat_punch(k, {.n = 1024, .variant = Variant::spectral, .error_estimate = true});
    std::printf("  mu=0.1: P %.15g vs %.15g, estimate %.2e\n", a.P_per_g, b.P_per_g, b.error_estimate);
    EXPECT_NEAR(a.P_per_g, b.P_per_g, 1e-8 * b.P_per_g);
    EXPECT_NEAR(a.e_over_a, b.e_over_a, 1e-8);
}

TEST(FlatPunch, ToleranceDrivenNResolvesTheEdgeLayer) {
    // kl/mu = 1e4: an edge layer of width ~1e-4 that even the sine-mapped nodes resolve to 12 digits only
    // from N ~ 200 (docs/method.md); doubling N until the estimate meets 1e-12 must end with 12 correct
    // digits (checked at 2N).
    const KernelTable k({1.8, 0.25, 1.0, 1e4});
    const FlatPunchSolution s = solve_flat_punch_to_tolerance(k, 1e-12, {.n = 32, .variant = Variant::spectral, .error_estimate = true});
    const FlatPunchSolution r = solve_flat_punch(k, {.n = 2 * s.n, .variant = Variant::spectral, .error_estimate = false});
    std::printf("  tolerance 1e-12 reached at n = %d (error_P %.1e)\n", s.n, s.error_P);
    EXPECT_TRUE((std::string(s.scheme) == "sine-mapped"));
    EXPECT_LE(s.n, 4096);
    EXPECT_LE(std::max(s.error_P, s.error_e), 1e-12);
    EXPECT_NEAR(s.P_per_g, r.P_per_g, 1e-12 * r.P_per_g);
    EXPECT_NEAR(s.e_over_a, r.e_over_a, 1e-12);
}

TEST(FlatPunch, SineMappedNodesResolveTheEdgeLayerAtN128) {
    // Large kl/mu, up to the issue's corner kl/mu = 1e4: the (tanh-stretched) sine-mapped collocation at
    // N = 128 against the independent Chebyshev-node discretization (different nodes, log operator and
    // quadrature) at N = 2048, which resolves the layer by brute force (it needs N ~ 16 sqrt(kl/mu); at
    // kl/mu = 1e4 it agrees with N = 3072 to 2e-13).
    struct Case { double eps, mu, kl; };
    for (Case c : {Case{0.25, 1, 1000}, Case{8, 1, 1000}, Case{0.25, 10, 1e4}, Case{0.25, 1, 1e4}, Case{8, 1, 1e4}}) {
        const KernelTable k({1.8, c.eps, c.mu, c.kl});
        EXPECT_STREQ(singular_scheme(Variant::spectral, k.parameters()), "sine-mapped");
        const FlatPunchSolution m = solve_flat_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = false});
        const FlatPunchSolution r = solve_flat_punch(k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        const FlatPunchSolution old = solve_flat_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        std::printf("  eps=%g mu=%g kl=%g: |dP|/P sine-mapped N=128 %.1e, Chebyshev N=128 %.1e\n", c.eps, c.mu, c.kl,
                    std::fabs(m.P_per_g - r.P_per_g) / r.P_per_g, std::fabs(old.P_per_g - r.P_per_g) / r.P_per_g);
        EXPECT_TRUE((std::string(m.scheme) == "sine-mapped"));
        EXPECT_NEAR(m.P_per_g, r.P_per_g, 1e-12 * r.P_per_g);
        EXPECT_NEAR(m.e_over_a, r.e_over_a, 1e-12);
        // Pointwise Phi relative to its largest value (the edge layer: |Phi(-1)| = 80–210 here); the
        // Chebyshev reference's own pointwise error is ~1e-9 in the last case (its N vs N/2 estimate).
        const double scale = std::max({1.0, std::fabs(r.sif_left), std::fabs(r.sif_right)});
        EXPECT_NEAR(m.Phi(0.3), r.Phi(0.3), 3e-11 * scale) << "scale " << scale;
    }
}

TEST(FlatPunch, SchemeSelection) {
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 600, 1000}), "separable");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 1, 149}), "separable");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 1, 150}), "sine-mapped");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 1, 1000}, 0.1), "separable");  // short zone
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 0.5, 500}), "windowed");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 0.5, 1000}), "sine-mapped");  // kl/mu >= 2000
    EXPECT_FALSE(uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 1000}, 1.0, Nodes::automatic, 512));  // 8 sqrt(2000) = 358
    EXPECT_TRUE(uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 1000}, 1.0, Nodes::automatic, 256));
    EXPECT_STREQ(singular_scheme(Variant::paper, {1.8, 0.25, 1, 1000}), "paper");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 600, 0}, 1.0, Nodes::sine_mapped), "sine-mapped");
    EXPECT_STREQ(singular_scheme(Variant::spectral, {1.8, 0.25, 0.5, 1000}, 1.0, Nodes::sine_mapped), "sine-mapped");
    EXPECT_TRUE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 1000}, Nodes::automatic, 256));
    // the parabolic punch with mu < 1: the mapped nodes at every n up to parabolic_sine_map_max_n (scheme_policy.hpp)
    EXPECT_TRUE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 1000}, Nodes::automatic, 512));
    EXPECT_TRUE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 10}, Nodes::automatic, 256));
    EXPECT_FALSE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.25, 0.5, 1000}, Nodes::automatic, 513));
    // thin layers up to kl/mu = 3000: Chebyshev nodes from n = 6 sqrt(kl/mu) (190 at 1e3), without n at any n
    EXPECT_TRUE(uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 1000}, 1.0, Nodes::automatic, 189));
    EXPECT_FALSE(uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 1000}, 1.0, Nodes::automatic, 190));
    EXPECT_FALSE(uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 1000}));
    EXPECT_TRUE(uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 3001}, 1.0, Nodes::automatic, 4096));
    EXPECT_TRUE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 1000}, Nodes::automatic, 128));
    EXPECT_FALSE(parabolic_uses_sine_map(Variant::spectral, {1.8, 0.01, 1, 1000}, Nodes::automatic, 256));
    EXPECT_THROW(parse_nodes("gauss"), InvalidParameter);
}

TEST(FlatPunch, SineMappedElasticLayerMatchesGalerkin) {
    // kl = 0 with forced sine-mapped nodes against the independent Galerkin solution above.
    const KernelTable k({1.8, 0.5, 1, 0});
    const FlatPunchSolution s = solve_flat_punch(k, {.n = 64, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::sine_mapped});
    const double galerkin = galerkin_elastic_force(k, 48, 160);
    EXPECT_NEAR(s.P_per_g, galerkin, 1e-10 * galerkin);
    EXPECT_NEAR(s.e_over_a, 0.0, 1e-13);
    EXPECT_NEAR(s.sif_left, s.sif_right, 1e-9);
}

TEST(FlatPunch, ThinLayerMatchesGalerkinAtN256) {
    // eps < 0.2: the regular part (scale eps) on the fine grid. Reference: the Galerkin method above with a
    // 2048-point tensor rule on F1 (no fine-grid code). Before the fine grid: 9e-4 at eps = 0.01, N = 256.
    for (double eps : {0.01, 0.03})
        for (double kappa : {1.2, 3.0}) {
            const KernelTable k({kappa, eps, 1.0, 0.0});
            const FlatPunchSolution s = solve_flat_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false});
            const double galerkin = galerkin_elastic_force(k, 256, 2048);
            std::printf("  eps=%g kappa=%g: P %.15g, Galerkin %.15g, rel %.1e\n", eps, kappa, s.P_per_g, galerkin,
                        std::fabs(s.P_per_g / galerkin - 1));
            EXPECT_NEAR(s.P_per_g, galerkin, 1e-12 * galerkin) << "eps=" << eps << " kappa=" << kappa;
        }
}

TEST(FlatPunch, ThinLayerTendsToTheLocalLimit) {
    // eps -> 0 (kl = 0): int phi K1((xi - x)/eps) dxi -> eps phi(x) int K1 = pi eps phi(x) 4(kappa-1)/(kappa+1)^2,
    // so P/g -> (kappa+1)^2/(2 (kappa-1) eps); the edges correct it by O(eps) (measured rate printed).
    double prev = 0;
    for (double eps : {0.04, 0.02, 0.01}) {
        const double kappa = 1.8, limit = (kappa + 1) * (kappa + 1) / (2 * (kappa - 1) * eps);
        const FlatPunchSolution s = solve_flat_punch(KernelTable({kappa, eps, 1.0, 0.0}), {256, Variant::spectral, false});
        const double d = s.P_per_g / limit - 1;
        std::printf("  eps=%g: P/limit - 1 = %.4e (/eps %.4f)\n", eps, d, d / eps);
        EXPECT_GT(d, 0.0);
        EXPECT_LT(d, 0.5 * eps);
        if (prev > 0) {
            EXPECT_NEAR(prev / d, 2.0, 0.2) << "first order in eps";
        }
        prev = d;
    }
}

TEST(FlatPunch, WindowedSplitTwelveDigitsAtN256) {
    // mu < 1, kl/mu <= 1000: the windowed remainder on the fine grid (96/mu points). Reference: Chebyshev nodes at
    // N = 2048. Before: 2e-2 (mu = 0.01) and 1e-10 (mu = 0.1) at N = 256.
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 0.01, 10}, LayerParameters{2.5, 1.0, 0.1, 10},
                                     LayerParameters{1.2, 0.05, 0.03, 3}}) {
        const KernelTable k(p);
        const FlatPunchSolution s = solve_flat_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false});
        const FlatPunchSolution r = solve_flat_punch(k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false});
        const double dP = std::fabs(s.P_per_g / r.P_per_g - 1), de = std::fabs(s.e_over_a - r.e_over_a);
        std::printf("  %s: |dP|/P %.1e, |de| %.1e\n", p.describe().c_str(), dP, de);
        EXPECT_LT(dP, 1e-12) << p.describe();
        EXPECT_LT(de, 1e-12) << p.describe();
    }
}

TEST(FlatPunch, WindowedSplitOnSineMappedNodesResolvesTheEdgeLayer) {
    // mu < 1 and kl/mu >= 3000: the edge layer of width mu/kl, which Chebyshev nodes resolve only from N ~ 8 sqrt(kl/mu)
    // (at N = 256 before: 6.6e-5 at kl/mu = 1e4, 4.3e-10 at 3.3e3). Automatic nodes are now sine-mapped with the windowed
    // split on a fine grid in x. Reference: the independent Chebyshev-node scheme at N = 2048 (converged there: N = 4096
    // agrees to 6e-16 in P at kl/mu = 1e4, measured).
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 0.1, 1000}, LayerParameters{1.8, 1.0, 0.3, 1000},
                                     LayerParameters{2.6, 0.25, 0.1, 300}}) {
        const KernelTable k(p);
        const FlatPunchSolution s = solve_flat_punch(k, {.n = 256, .variant = Variant::spectral, .error_estimate = false});
        EXPECT_STREQ(s.scheme, "sine-mapped") << p.describe();
        const FlatPunchSolution r = solve_flat_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        const FlatPunchSolution c = solve_flat_punch(
            k, {.n = 256, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        const double dP = std::fabs(s.P_per_g / r.P_per_g - 1), de = std::fabs(s.e_over_a - r.e_over_a);
        std::printf("  %s: |dP|/P %.1e, |de| %.1e (Chebyshev nodes at N = 256: %.1e, %.1e)\n", p.describe().c_str(), dP,
                    de, std::fabs(c.P_per_g / r.P_per_g - 1), std::fabs(c.e_over_a - r.e_over_a));
        // measured 9e-15 ... 3.8e-14; 2e-13 ... 5e-12 (a floor ~1e-15 kl) while the force and moment took the Lobatto rule
        // instead of the fine grid's integral of the interpolant the matrix integrates (sine_mapped_flat_punch_quadrature)
        EXPECT_LT(dP, 2e-13) << p.describe();
        EXPECT_LT(de, 2e-13) << p.describe();
    }
}

TEST(FlatPunch, InterpolatedKernelSamplesKeepTheirRoundingAtLargeKl) {
    // The mapped windowed rows' samples are kl-sized with relative rounding; the rows' integrals average it over the
    // fine points, so from kl ~ 3e3 every fine point is sampled (mapped_kernel_sample_size), from a table of the smooth
    // part (SmoothPartTable). Reference: the independent Chebyshev-node scheme at N = 2048 (it resolves the layer there:
    // N >= 8 sqrt(kl/mu) = 1789; N = 4096 agrees to 1.6e-14 in e, measured). The error is rounding: it scatters over N
    // (at eps = 3.16 from 4.4e-13 to 2.8e-12 in e over N = 192 ... 384 with the kernel's own samples), so its rms over N
    // is asserted, and each N within the floor: measured rms 8.9e-13 and 1.0e-12, largest 1.6e-12 and 2.1e-12 (the
    // kernel's own samples at every fine point: rms 6.2e-13, 1.5e-12, largest 1.1e-12, 2.8e-12); with
    // the kernel's own grid alone (a = 512 samples a row) the errors were 2.9e-12 and 3.9e-12 at N = 256.
    for (const LayerParameters& p : {LayerParameters{1.8, 1.0, 0.2, 1e4}, LayerParameters{1.8, 3.16, 0.2, 1e4}}) {
        const KernelTable k(p);
        const FlatPunchSolution r = solve_flat_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        double sum = 0.0, worst = 0.0;
        int count = 0;
        for (int n = 192; n <= 384; n += 32, ++count) {
            const FlatPunchSolution s = solve_flat_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = false});
            EXPECT_STREQ(s.scheme, "sine-mapped") << p.describe();
            const double error = std::max(std::fabs(s.P_per_g / r.P_per_g - 1), std::fabs(s.e_over_a - r.e_over_a));
            sum += error * error, worst = std::max(worst, error);
        }
        const double rms = std::sqrt(sum / count);
        std::printf("  %s: over N = 192 ... 384 max(|dP|/P, |de|) rms %.1e, largest %.1e\n", p.describe().c_str(), rms, worst);
        EXPECT_LT(rms, 2.5e-12) << p.describe();
        EXPECT_LT(worst, 5e-12) << p.describe();  // every N within the estimate's floor, 5e-16 kl (flat_punch.cpp)
    }
}

TEST(FlatPunch, SeparableSplitOnSineMappedNodesBelowMuOneHasNoKlFloor) {
    // 0.25 <= mu < 1 with a large kl: the mapped nodes keep the separable split (rounding ~1e-16 e^{2/mu}) instead of the
    // windowed one, whose solutions carried ~1e-15 kl (before, at N = 256: 1.7e-12 ... 5.9e-12 at kl = 1e3, mu = 0.3;
    // ~1e-9 at kl = 1e4). Reference: the independent Chebyshev-node scheme (windowed split on the fine grid) at
    // N = 2048, which resolves the edge layer at these kl/mu (N >= 8 sqrt(kl/mu) = 462 ... 580).
    for (const LayerParameters& p : {LayerParameters{1.8, 1.0, 0.3, 1000}, LayerParameters{1.8, 0.25, 0.3, 1000},
                                     LayerParameters{2.6, 8.0, 0.5, 2000}, LayerParameters{1.2, 1.0, 0.99, 1000}}) {
        const KernelTable k(p);
        EXPECT_FALSE(mapped_flat_uses_window(p)) << p.describe();
        const FlatPunchSolution r = solve_flat_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::chebyshev});
        for (int n : {128, 256}) {
            const FlatPunchSolution s = solve_flat_punch(
                k, {.n = n, .variant = Variant::spectral, .error_estimate = false, .half_length = 1.0, .nodes = Nodes::sine_mapped});
            const double dP = std::fabs(s.P_per_g / r.P_per_g - 1), de = std::fabs(s.e_over_a - r.e_over_a);
            std::printf("  %s, N = %d: |dP|/P %.1e, |de| %.1e\n", p.describe().c_str(), n, dP, de);
            EXPECT_LT(dP, 3e-13) << p.describe() << " n = " << n;
            EXPECT_LT(de, 3e-13) << p.describe() << " n = " << n;
        }
    }
    // Where the window stays: mu < 0.25, thin layers (the fine grid resolves eps), small kl (windowed ~1e-15 kl).
    EXPECT_TRUE(mapped_flat_uses_window({1.8, 1.0, 0.2, 1000}));
    EXPECT_TRUE(mapped_flat_uses_window({1.8, 0.1, 0.5, 1000}));
    EXPECT_TRUE(mapped_flat_uses_window({1.8, 1.0, 0.5, 1}));
    EXPECT_FALSE(mapped_flat_uses_window({1.8, 1.0, 1.0, 1}));
}

TEST(FlatPunch, EstimateIsHonestAndTightOverTheBox) {
    // Issue 13's targets 1 and 4 on a sample of the box, corners included: at N = 256 the true error below 1e-12; at
    // N = 128 and 256 the estimate (max of error_P, error_e) at least the error and at most 100 max(error, 1e-14).
    // Reference: the Chebyshev-node scheme at N = 2048 (an independent node set; it resolves the edge layer where
    // N >= 8 sqrt(kl/mu), so kl/mu <= 6e4 here; its own estimate is printed).
    // Before the consistent force quadrature and the 3N/4 rule on Chebyshev nodes: e.g. eps = 1, mu = 0.1, kl = 1e3
    // erred by 4e-12 at N = 256; the thin layers' estimates were 1e5 x their error at N = 128. Before the extrapolated
    // 7n/8 level (estimate_levels.hpp): kappa 2.317, eps 1.469, mu 0.04275, kl 1867 at N = 128 had 1.8e-11 for an
    // error of 1.2e-13 (150x; 4.4e-12 now).
    for (const LayerParameters& p : {LayerParameters{1.8, 0.01, 0.01, 100}, LayerParameters{2.6, 0.01, 1e6, 1000},
                                     LayerParameters{1.2, 100, 0.01, 100}, LayerParameters{1.8, 100, 1e6, 1000},
                                     LayerParameters{1.8, 1, 0.1, 1000}, LayerParameters{3.0, 0.25, 0.3, 1000},
                                     LayerParameters{1.8, 0.1, 0.03, 1000}, LayerParameters{1.5, 8, 3, 10000},
                                     LayerParameters{2.317, 1.469, 0.04275, 1867}}) {
        const KernelTable k(p);
        const FlatPunchSolution r = solve_flat_punch(
            k, {.n = 2048, .variant = Variant::spectral, .error_estimate = true, .half_length = 1.0, .nodes = Nodes::chebyshev});
        for (int n : {128, 256}) {
            const FlatPunchSolution s = solve_flat_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true});
            const double error = issue13_error(s, r);
            const double estimate = std::max(s.error_P, s.error_e), reference = std::max(r.error_P, r.error_e);
            std::printf("  %s, N = %d (%s): error %.1e, estimate %.1e (reference's %.1e)\n", p.describe().c_str(), n,
                        s.scheme, error, estimate, reference);
            EXPECT_GE(estimate, error) << p.describe() << " n = " << n;
            EXPECT_LE(estimate, 100 * std::max(error, 1e-14)) << p.describe() << " n = " << n;
            if (n == 256) {
                EXPECT_LT(error, 1e-12) << p.describe();
            }
        }
    }
}

// eps < 0.05, kl/mu = 1e3: automatic nodes are Chebyshev nodes with the fine grid where n >= 6 sqrt(kl/mu) (190), the
// sine-mapped nodes (with the fine grid too) below, where Chebyshev nodes do not resolve the edge layer (7.2e-9 at
// N = 128 here). References: Chebyshev nodes at N = 2048 (edge layer resolved from ~16 sqrt(kl/mu) = 506) in double,
// an independent assembly, to 1e-12; and for the estimates Chebyshev N = 1024 in long double (extended_flat_matrix.hpp;
// N = 768 agrees to 8.9e-16), since the double N = 2048 carries its own assembly's rounding, 1.5e-13 here, above the
// long double N = 256's estimate (it shares that solution's kernel tables, which are checked against mpmath:
// ExtendedViscousTable.MatchesAHighPrecisionQuadratureOfTheWake).
TEST(FlatPunch, ThinLayerWithAnEdgeLayerTakesTheNodesThatResolveIt) {
    const KernelTable k({1.8, 0.01, 1.0, 1000.0});
    const FlatPunchSolution r = solve_flat_punch(k, {.n = 1024, .error_estimate = false, .nodes = Nodes::chebyshev});
    const FlatPunchSolution d = solve_flat_punch(k, {.n = 2048, .error_estimate = false, .nodes = Nodes::chebyshev});
    for (const int n : {128, 256}) {
        const FlatPunchSolution s = solve_flat_punch(k, {.n = n});
        const double err = issue13_error(s, r), estimate = std::max(s.error_P, s.error_e);
        std::printf("  %s n = %d: error %.1e (against the double N = 2048: %.1e), estimate %.1e\n", s.scheme, n, err,
                    issue13_error(s, d), estimate);
        EXPECT_STREQ(s.scheme, n == 128 ? "sine-mapped" : "separable");
        EXPECT_LT(err, 1e-12);
        EXPECT_LT(issue13_error(s, d), 1e-12);
        EXPECT_GE(estimate, err);
        EXPECT_LE(estimate, 1e-11);
    }
    const FlatPunchSolution c = solve_flat_punch(k, {.n = 128, .error_estimate = false, .nodes = Nodes::chebyshev});
    EXPECT_GT(issue13_error(c, r), 1e-10);  // the case needs the choice
    // --tol 1e-12 from N = 128: the mapped nodes' floor there (their fine grid's split, 2.2e-12) is not Chebyshev
    // nodes' at N = 256, so the doubling goes on and reaches it
    const FlatPunchSolution t = solve_flat_punch_to_tolerance(k, 1e-12, {.n = 128});
    std::printf("  --tol 1e-12: n = %d (%s), error %.1e, estimate %.1e\n", t.n, t.scheme, issue13_error(t, r), std::max(t.error_P, t.error_e));
    EXPECT_EQ(t.n, 256);
    EXPECT_STREQ(t.scheme, "separable");
    EXPECT_LE(std::max(t.error_P, t.error_e), 1e-12);
    EXPECT_LT(issue13_error(t, r), 1e-12);
}

TEST(FlatPunch, MirroredWindowedRowsAgreeWithRowsComputedAlone) {
    // The windowed mapped matrix samples each row together with its mirror image (x -> -x: the other sign's kernel
    // values from the same lookups, the reversed log row); a single requested row has no partner and is sampled on
    // its own (sine_mapped_flat_punch_rows). Both must agree to rounding: the mirrored row is the same function on the
    // symmetric grids (the parabolic punch's derivative rows, paired the same way, are held against the independent
    // Chebyshev-node references by the ParabolicPunch tests).
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 0.1, 1000}, LayerParameters{2.6, 0.05, 0.03, 100}}) {
        const KernelTable k(p);
        const int n = 64;
        const double beta = 1.0;
        const Eigen::MatrixXd A = sine_mapped_flat_punch_matrix(k, n, 1.0, beta);
        double worst = 0.0;
        for (int r : {0, 5, n / 2 - 1, n - 3}) {
            const Eigen::MatrixXd alone = sine_mapped_flat_punch_rows(k, n, {r}, 1.0, beta);
            worst = std::max(worst, (alone.row(0) - A.row(r)).cwiseAbs().maxCoeff() / A.row(r).cwiseAbs().maxCoeff());
        }
        std::printf("  %s: mirrored rows against rows alone, worst relative difference %.1e\n", p.describe().c_str(), worst);
        EXPECT_LT(worst, 1e-13) << p.describe();
    }
}

TEST(FlatPunch, WindowedCoefficientPairsMatchTheirClosedForms) {
    // windowed_expm1_pair, windowed_expm1_derivative_pair (both signs from one window and one expm1) against
    // chi(s) expm1(s) and d/ds[chi expm1] = chi (e^s - (p/1.5) r^(p-1) expm1(s)), chi = exp(-r^p), r = s/1.5, in long
    // double at +-s (p = 8; the derivative also p = 12, the split derivative rows' window), and beside the one-sided
    // windowed_expm1(+-s), windowed_expm1_derivative(+-s): as accurate as those. Errors relative to the size of the
    // terms (the derivative's two cancel where it changes sign) and at least 1e-3 (chi carries the rounding of r^p in
    // both paths: ~1e-13 relative where chi ~ 1e-111).
    auto reference = [](long double s, bool derivative, int p) -> std::pair<long double, long double> {
        if (std::fabs(s) > 3.0L) return {0.0L, 1e-3L};
        const long double r = s / 1.5L, chi = std::exp(-std::pow(r, p)), slope = (p / 1.5L) * std::pow(r, p - 1);
        if (!derivative) return {chi * std::expm1(s), std::max(1e-3L, std::fabs(chi * std::expm1(s)))};
        return {chi * (std::exp(s) - slope * std::expm1(s)), std::max(1e-3L, chi * (std::exp(s) + std::fabs(slope * std::expm1(s))))};
    };
    double worst_pair = 0.0, worst_one_sided = 0.0, worst_12 = 0.0;
    for (int i = -3200; i <= 3200; ++i) {
        const double s = i / 1000.0 + 1e-7;  // both sides of |s| = 3 and near 0
        const WindowedPair e = windowed_expm1_pair(s), d = windowed_expm1_derivative_pair(s);
        const WindowedPair d12 = windowed_expm1_derivative_pair(s, 12);
        const double pair[4] = {e.plus, e.minus, d.plus, d.minus};
        const double one_sided[4] = {windowed_expm1(s), windowed_expm1(-s), windowed_expm1_derivative(s),
                                     windowed_expm1_derivative(-s)};
        const std::pair<long double, long double> want[4] = {reference(s, false, 8), reference(-s, false, 8),
                                                             reference(s, true, 8), reference(-s, true, 8)};
        for (int j = 0; j < 4; ++j) {
            worst_pair = std::max(worst_pair, static_cast<double>(std::fabs(pair[j] - want[j].first) / want[j].second));
            worst_one_sided = std::max(worst_one_sided, static_cast<double>(std::fabs(one_sided[j] - want[j].first) / want[j].second));
        }
        for (int sign : {1, -1}) {
            const std::pair<long double, long double> w12 = reference(sign * s, true, 12);
            worst_12 = std::max(worst_12, static_cast<double>(std::fabs((sign > 0 ? d12.plus : d12.minus) - w12.first) / w12.second));
        }
        EXPECT_EQ(e.plus, windowed_expm1(s));  // the own sign as the one-sided function
    }
    std::printf("  windowed coefficient pairs against long double: worst %.1e (the one-sided functions: %.1e; power 12: %.1e)\n",
                worst_pair, worst_one_sided, worst_12);
    EXPECT_LT(worst_pair, 1e-14);  // measured 7.9e-15, as the one-sided functions
    EXPECT_LT(worst_pair, worst_one_sided + 1e-15);
    EXPECT_LT(worst_12, 1e-13);
    EXPECT_THROW(windowed_expm1_derivative_pair(0.5, 10), std::invalid_argument);
}

// A thin incompressible layer (kappa = 1) cancels the kernel's parts, -ln|v| + ln eps + F, of size ~|ln eps| into a
// kernel of size ~1/P (P = 1e6 at eps = 0.0101): their last bits move P by ~u |ln eps| P, nearly the same at every n,
// so the changes over n do not see it, but last-bit changes of eps do (P moved by 5e-11 per ulp of eps, with
// resets where ln eps rounds to its next double). The estimate must cover that spread (it was 5.5e-12 for a spread of
// 2.3e-10) and stay within 100x of it (issue 13, target 4). Reference: the solutions at eps +- 1 ... 3 ulps (the true
// change, 3 du ~ 2e-15, is far below). Since round 23 the elastic layer's matrix is long double, since round 24 one
// with a viscous term of mu >= 1 too (ThinLayerInLongDoubleKeepsTwelveDigits); slow motion (mu = 0.05, kl = 100: the
// windowed split) keeps the double assembly.
static double spread_over_last_bits_of_eps(const LayerParameters& p, const FlatPunchSolution& s) {
    return test_support::largest_change_over_last_bits_of_eps(p, [&](const LayerParameters& q) {
        const FlatPunchSolution o = solve_flat_punch(KernelTable(q), {.n = s.n, .error_estimate = false});
        return std::max(std::fabs(o.P_per_g / s.P_per_g - 1), std::fabs(o.e_over_a - s.e_over_a));
    });
}
TEST(FlatPunch, ThinIncompressibleLayerEstimateCoversItsKernelsRounding) {
    const LayerParameters p{1.0, 0.0101, 0.05, 100.0};
    const FlatPunchSolution s = solve_flat_punch(KernelTable(p), {.n = 256});
    const double spread = spread_over_last_bits_of_eps(p, s);
    std::printf("  kappa = 1, eps = %g +- 3 ulps, mu = 0.05, kl = 100, n = 256 (%s, P = %.3g): estimate %.1e, spread %.1e\n",
                p.eps, s.scheme, s.P_per_g, std::max(s.error_P, s.error_e), spread);
    EXPECT_GT(spread, 1e-11);  // the noise is there to be covered
    EXPECT_GE(std::min(s.error_P, s.error_e), spread);
    EXPECT_LE(std::max(s.error_P, s.error_e), 100.0 * spread);
}

// The thin layer's matrix in long double (extended_flat_matrix.hpp): at kappa = 1, eps = 0.0101 the double assembly's
// P moved by 2.3e-10 (elastic) and 5.6e-10 (mu = 10, kl = 100) under last-bit changes of eps (above); the long double
// one by 3e-14 and 5e-14 (a three-term spectrum too), and it converges in n to that level. References: the long double solutions at eps +- 1
// ... 3 ulps and at n = 512 (its rounding and convergence), and the sine-mapped nodes in double (an independent
// discretization, within their own estimate ~1e-9). At kappa = 1.8 (where double keeps 1e-13) the double assembly on
// sine-mapped nodes agrees to its floor.
TEST(FlatPunch, ThinLayerInLongDoubleKeepsTwelveDigits) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended assembly here (long double not wider than double, or built without fftw3l): no 12 digits";
    const LayerParameters cases[] = {{1.0, 0.0101, 1.0, 0.0}, {1.8, 0.0101, 1.0, 0.0}, {1.0, 0.0101, 10.0, 100.0},
                                     {1.0, 0.0101, 1e3, 1e3},
                                     LayerParameters::with_spectrum(1.0, 0.0101, {{100.0, 3.0}, {30.0, 30.0}, {10.0, 1e3}})};
    for (const LayerParameters& p : cases) {
        const KernelTable k(p);
        const FlatPunchSolution s = solve_flat_punch(k, {.n = 256});
        const FlatPunchSolution fine = solve_flat_punch(k, {.n = 512, .error_estimate = false});
        const FlatPunchSolution mapped = solve_flat_punch(k, {.n = 256, .nodes = Nodes::sine_mapped});
        const double spread = spread_over_last_bits_of_eps(p, s);
        const double change = std::max(std::fabs(fine.P_per_g / s.P_per_g - 1), std::fabs(fine.e_over_a - s.e_over_a));
        const double independent = std::fabs(mapped.P_per_g / s.P_per_g - 1);
        std::printf("  %s, n = 256 (%s): estimate %.1e, spread over eps +- 3 ulps %.1e, change to n = 512 %.1e; "
                    "sine-mapped (double) differs by %.1e (its estimate %.1e)\n",
                    p.describe().c_str(), s.scheme, s.error_estimate, spread, change, independent, mapped.error_estimate);
        EXPECT_LT(spread, 2e-13);  // double: 2.3e-10 (elastic), 5.6e-10 (mu = 10, kl = 100) at kappa = 1
        EXPECT_LT(change, 1e-13);
        EXPECT_LT(independent, std::max(mapped.error_estimate, 1e-13));
        EXPECT_GE(s.error_estimate, std::max(spread, change));
        EXPECT_LE(s.error_estimate, 1e-12);  // resolved to 12 digits (double's estimate at kappa = 1: 1.5e-9)
        if (!p.viscous()) {
            EXPECT_LE(std::fabs(s.e_over_a), 1e-15);  // symmetric
        }
    }
}

// F1 in long double (ExtendedElasticTable) against F1 = ln(|t| coth(pi|t|/4)) + int_0^inf r(u) cos(ut) du computed by
// mpmath at 40 digits (an independent quadrature of the symbol, eq 2.2, on [0, 60] in quarter panels; the values
// below, at t exact in binary and kappa = 1.8 as its double), and the double table (ElasticTable) against the same, to its own precision.
TEST(ExtendedElasticTable, MatchesAHighPrecisionQuadratureOfTheSymbol) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended assembly here (long double not wider than double, or built without fftw3l)";
    struct Value {
        double kappa, t;
        long double F1;
    };
    const Value values[] = {
        {1.0, 0.3125, -0.880088078815302138637424649389L}, {1.0, 1.6875, 0.381381517405878084240692354411L},
        {1.0, 12.5, 2.52568834966373160013595226841L},   {1.0, -4.25, 1.42900122885436694118065239701L},
        {1.8, 0.3125, -0.458976958365100046080003575146L}, {1.8, 1.6875, 0.499639543562751139553104128429L},
        {1.8, 12.5, 2.52572819684284992836068203863L},   {1.8, -4.25, 1.4461128611685605362517768485L},
        {3.0, 0.3125, -0.317998944405901385147520871137L}, {3.0, 1.6875, 0.512033012201374835117170257888L},
        {3.0, 12.5, 2.52572861255279017719282985777L},   {3.0, -4.25, 1.4463261129211116140291293436L},
    };
    long double worst = 0.0L, worst_double = 0.0L;
    for (const Value& v : values) {
        const long double ld = ExtendedElasticTable::shared(v.kappa)->F1(v.t);
        const double d = KernelTable({v.kappa, 0.25, 1.0, 0.0}).F1(v.t);
        worst = std::max(worst, fabsl(ld - v.F1));
        worst_double = std::max(worst_double, fabsl(static_cast<long double>(d) - v.F1));
    }
    std::printf("  F1 against mpmath: long double %.1Le, double %.1Le\n", worst, worst_double);
    EXPECT_LT(worst, 5e-19L);  // 2.2e-19; 10 interpolation points erred up to 8.5e-19
    EXPECT_LT(worst_double, 2e-15L);
}

// dF1/dt in long double (ExtendedElasticTable::F1_derivative_node: the closed form of ln(|t| coth(pi|t|/4))' and a DST-I
// of u r(u)) against the table's own F1 (a DCT-I of r(u), checked against mpmath above): int_a^b F1'(t) dt = F1(b) -
// F1(a) by 24-point Gauss-Legendre on panels of width 1, F1' interpolated from its nodes; and against the double
// kernel's dF/dw (eps F1'(t) on an elastic layer: ElasticTable's own transforms) to double's rounding.
TEST(ExtendedElasticTable, DerivativeIntegratesToTheTablesF1) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended table here (long double not wider than double, or built without fftw3l)";
    const ExtendedQuadratureRule& gl = gauss_legendre_extended(24);
    long double worst = 0.0L, worst_double = 0.0L;
    for (const double kappa : {1.0, 1.8, 3.0}) {
        const std::shared_ptr<const ExtendedElasticTable> table = ExtendedElasticTable::shared(kappa);
        auto derivative = [&](long double t) {
            const ExtendedStencil st = extended_stencil(t);
            long double v = 0.0L;
            for (int m = 0; m < extended_stencil_points; ++m) v += st.weight[m] * table->F1_derivative_node(st.first + m);
            return v;
        };
        for (const long a : {-2560L, -333L, -40L, -3L, 0L, 5L, 77L, 900L, 6000L}) {  // nodes: F1 exact there
            const long double t0 = a * extended_grid_step, t1 = (a + 81) * extended_grid_step;  // ~1 wide
            long double integral = 0.0L;
            for (std::size_t g = 0; g < gl.node.size(); ++g)
                integral += 0.5L * (t1 - t0) * gl.weight[g] * derivative(0.5L * (t0 + t1) + 0.5L * (t1 - t0) * gl.node[g]);
            const long double change = table->F1_node(a + 81) - table->F1_node(a);
            worst = std::max(worst, fabsl(integral - change));
        }
        const KernelTable k({kappa, 0.5, 1.0, 0.0}, {.w_max = 50.0});
        for (const long j : {-7000L, -100L, -1L, 1L, 13L, 256L, 4000L}) {
            const double d = k.all(0.5 * static_cast<double>(j * extended_grid_step)).dFdw * 0.5;
            worst_double = std::max(worst_double, fabsl(table->F1_derivative_node(j) - d) / std::max(1.0L, fabsl(table->F1_derivative_node(j))));
        }
    }
    std::printf("  int F1' against the change of F1: %.1Le; against the double kernel's F1': %.1Le\n", worst, worst_double);
    EXPECT_LT(worst, 2e-18L);
    EXPECT_LT(worst_double, 1e-15L);
}

// W = K2 - expm1(t/c) ln|t| in long double (ExtendedViscousTable) against mpmath at 30 digits: K2 as the wake average
// (1/c) int_0^inf e^{-y/c} ln coth(pi|t + y|/4) dy (tanh-sinh, split at the log point y = -t) plus int_0^inf r(u)
// [cos ut - uc sin ut]/(1 + u^2 c^2) du (the wake average of the symbol remainder's transform, eq 2.2, in closed form
// under the integral; [0, 60] in quarter panels), at t exact in binary. The double kernel's W (from B, E4 and ln mu)
// errs ~1e-16 there; the table's recursion in long double accumulates ~1e-18 over c/h = 600 steps at c = 7.5.
TEST(ExtendedViscousTable, MatchesAHighPrecisionQuadratureOfTheWake) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended table here (long double not wider than double, or built without fftw3l)";
    struct Value {
        double kappa;
        long double c;
        double t;
        long double W;
    };
    const Value values[] = {
        {1.0, 1000.0L, -150.25, 0.6992518848003546453499795L},   {1.0, 1000.0L, -3.5, 0.004419209918369748344045474L},
        {1.0, 1000.0L, -0.375, 2.693988884889880662457011e-5L},  {1.0, 1000.0L, 0.125, -2.902770188167265949005116e-6L},
        {1.0, 1000.0L, 2.75, -0.002858659014784818029959579L},   {1.0, 1000.0L, 40.5, -0.1529796581945827980820906L},
        {1.8, 7.5L, -60.5, 4.101409427614024699302072L},         {1.8, 7.5L, -1.25, 0.1829548178974413626417876L},
        {1.8, 7.5L, -0.0625, 0.08733669851602782281810765L},     {1.8, 7.5L, 0.3125, 0.06614803950720438857419734L},
        {1.8, 7.5L, 5.5, -1.844586914041059046690549L},          {1.8, 7.5L, 30.25, -189.0523374478749843153285L},
    };
    long double worst = 0.0L;
    for (const Value& v : values) {
        const ExtendedViscousTable table(*ExtendedElasticTable::shared(v.kappa), v.kappa, v.c, 200.0);
        const long double error = fabsl(table.W(extended_stencil(v.t)) - v.W) / std::max(1.0L, fabsl(v.W));
        worst = std::max(worst, error);
    }
    std::printf("  W against mpmath: %.1Le (relative to max(1, |W|))\n", worst);
    EXPECT_LT(worst, 1e-17L);  // 2.8e-18
    EXPECT_THROW(ExtendedViscousTable(*ExtendedElasticTable::shared(1.0), 1.0, 0.5L, 10.0), InvalidParameter);
}

// The long double assembly is the double one's arithmetic in more digits: entry by entry the two agree to the double
// one's rounding (entries ~|ln eps|), at odd and even n (the centrosymmetric fill) and half-lengths 1 and 0.5. And it
// checks the contact zone as flat_punch_matrix does.
TEST(FlatPunch, ExtendedMatrixAgreesWithTheDoubleAssembly) {
    ASSERT_TRUE(long_double_is_extended()) << "no extended assembly here (long double not wider than double, or built without fftw3l)";
    for (const LayerParameters& p : {LayerParameters{1.8, 0.05, 1.0, 0.0}, LayerParameters{1.0, 0.03, 3.0, 100.0},
                                     LayerParameters::with_spectrum(1.0, 0.03, {{100.0, 3.0}, {10.0, 1e3}})}) {
        const KernelTable k(p);
        double worst = 0.0, scale = 0.0;
        for (const int n : {64, 65})
            for (const double l : {1.0, 0.5}) {
                const Eigen::MatrixXd d = flat_punch_matrix(k, n, Variant::spectral, l);
                const Eigen::MatrixXd e = extended_flat_punch_matrix(k, n, l).cast<double>();
                worst = std::max(worst, (d - e).cwiseAbs().maxCoeff());
                scale = std::max(scale, d.cwiseAbs().maxCoeff());
            }
        // the double assembly's rounding of its parts: ln(eps/l) + F1 ~ |ln eps| and the kl-sized log coefficient and
        // regular part, kl e^{2l/mu}
        double parts = 1.0;
        for (const ViscousTerm& t : p.terms()) parts += t.kl * std::exp(2.0 / t.mu);
        const double bound = 20.0 * std::numeric_limits<double>::epsilon() * parts * (1.0 + std::fabs(std::log(p.eps)));
        std::printf("  %s: largest entry difference %.1e (largest entry %.1f, bound %.1e)\n", p.describe().c_str(), worst,
                    scale, bound);
        EXPECT_LT(worst, bound);
    }
    EXPECT_THROW(extended_flat_punch_matrix(KernelTable({1.0, 0.03, 0.5, 100.0}), 64), NumericalFailure);  // windowed
    const KernelTable thin({1.8, 0.01, 1.0, 0.0});
    for (const double l : {2.0, -0.5, 0.0})
        EXPECT_THROW(solve_flat_punch(thin, {.n = 64, .half_length = l}), InvalidParameter) << l;
}

// Thin layer, mu >= 1, kl/mu > 3000: the automatic nodes are sine-mapped (the edge layer), whose separable split had
// integrated the regular part (scale eps) on the n nodes (P erred 1.4e-4 at N = 256 here, its estimate 2.6e-4); with
// the fine grid (mapped_separable_uses_fine_grid) 12 digits. Reference: Chebyshev nodes at N = 2048 (an independent
// discretization; the thin-layer fine grid on those nodes, docs/method.md section 6).
TEST(FlatPunch, ThinLayerAboveMuOneOnSineMappedNodesUsesTheFineGrid) {
    const KernelTable k({1.181, 0.01117, 1.088, 3641.0});
    const FlatPunchSolution s = solve_flat_punch(k, {.n = 256});
    const FlatPunchSolution r = solve_flat_punch(k, {.n = 2048, .error_estimate = false, .nodes = Nodes::chebyshev});
    const double err = issue13_error(s, r);
    std::printf("  %s n = 256: error %.1e, estimate %.1e\n", s.scheme, err, std::max(s.error_P, s.error_e));
    EXPECT_STREQ(s.scheme, "sine-mapped");
    EXPECT_LT(err, 1e-11);
    EXPECT_GE(std::max(s.error_P, s.error_e), err);
    EXPECT_LE(std::max(s.error_P, s.error_e), 1e-10);
}

// The windowed split on sine-mapped nodes carried rounding of ~2e-16 kl that the changes over N do not resolve: its
// solutions scattered over N (kappa 1.8, eps 0.02, mu 0.5, kl 1e4: 9.7e-13 at N = 256, 1e-12 at 320, 2.2e-12 at 384
// against Chebyshev nodes at N = 4096, while the floor 5e-17 kl gave estimates of 5e-13), hence the floor 5e-16 kl.
// Most of it was the kernel's: F's samples at |t| >= 1 took kl K2 as kl (B + F4 - gamma), O(ln) terms that cancel,
// 2 ... 6 x 2^-53 kl each; from the table's own K2 nodes there (wake_table_direct_t) the errors are 8.9e-14, 4.6e-14,
// 2.6e-13 (round 20). Reference: Chebyshev nodes at N = 4096 (an independent discretization; their edge layer
// resolved from N ~ 16 sqrt(kl/mu) = 2263).
TEST(FlatPunch, WindowedSplitOnSineMappedNodesEstimateCoversItsScatterOverN) {
    const KernelTable k({1.8, 0.02, 0.5, 1e4});
    const FlatPunchSolution r = solve_flat_punch(k, {.n = 4096, .error_estimate = false, .nodes = Nodes::chebyshev});
    double worst = 0.0;
    for (int n : {256, 320, 384}) {
        const FlatPunchSolution s = solve_flat_punch(k, {.n = n});
        const double err = issue13_error(s, r);
        const double estimate = std::max(s.error_P, s.error_e);
        std::printf("  %s n = %d: error %.1e, estimate %.1e\n", s.scheme, n, err, estimate);
        EXPECT_STREQ(s.scheme, "sine-mapped");
        EXPECT_GE(estimate, err) << "n = " << n;
        EXPECT_LE(estimate, 1e-11) << "n = " << n;
        worst = std::max(worst, err);
    }
    EXPECT_LT(worst, 1e-12);  // 2.2e-12 with K2 as B + (F4 - gamma) at every |t|
}
