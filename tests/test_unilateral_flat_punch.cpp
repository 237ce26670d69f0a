// Flat punch with partial separation.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/bases/chebyshev.hpp"
#include "punchkit/unilateral_flat_punch.hpp"

using namespace punchkit;

TEST(UnilateralFlatPunch, AdmissibleLinearSolutionIsReturnedUnchanged) {
    const KernelTable k({1.8, 0.5, 1.0, 0.0});  // kl = 0: symmetric, positive
    const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(k, {.n = 64});
    const FlatPunchSolution f = solve_flat_punch(k, {.n = 64});
    EXPECT_TRUE(u.full_contact);
    EXPECT_EQ(u.c1, -1.0);
    EXPECT_EQ(u.c2, 1.0);
    EXPECT_EQ(u.P_per_g, f.P_per_g);
    EXPECT_EQ(u.Phi(0.3), f.Phi(0.3));
}

TEST(UnilateralFlatPunch, ThickLayerSeparatesBehindAndThePressureIsAdmissible) {
    for (double mu : {600.0, 800.0, 1000.0}) {
        const KernelTable k({1.8, 8.0, mu, 1000});
        const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(k, {.n = 64});
        std::printf("  mu=%g: contact [%.12f, %.12f], P/(Theta a g) = %.12f, e/a = %.10f, estimate %.1e\n", mu, u.c1,
                    u.c2, u.P_per_g, u.e_over_a, u.error_estimate);
        EXPECT_FALSE(u.full_contact);
        EXPECT_EQ(u.c1, -1.0);
        EXPECT_GT(u.c2, -1.0);
        EXPECT_LT(u.c2, 1.0);
        // non-negative on the zone, vanishing (like a square root) at the separation point
        for (int i = 0; i <= 400; ++i) EXPECT_GE(u.Phi(-1.0 + (u.c2 + 1.0) * i / 400.0), -1e-12);
        EXPECT_NEAR(u.zone.sif_right, 0.0, 1e-12);
        EXPECT_GT(u.zone.sif_left, 0.0);
        EXPECT_EQ(u.pressure(0.9), 0.0);  // off the zone
        EXPECT_LT(u.error_estimate, 1e-10);
        // spectral convergence: the separation point at n = 32 and 128 agree
        const UnilateralFlatPunchSolution v = solve_unilateral_flat_punch(k, {.n = 128, .variant = Variant::spectral, .error_estimate = false});
        EXPECT_NEAR(u.c2, v.c2, 1e-10);
        EXPECT_NEAR(u.P_per_g, v.P_per_g, 1e-11 * v.P_per_g);
    }
}

TEST(UnilateralFlatPunch, BruteForceScanOfTheSeparationCondition) {
    // Independent of the root finder: scan c on a grid with the full-contact machinery and locate
    // the sign change of Phi at the zone's right end by linear interpolation.
    const KernelTable k({1.8, 8.0, 600, 1000});
    const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(k, {.n = 48});
    double prev_c = 0, prev_f = 0, crossing = NAN;
    for (int i = 0; i <= 200; ++i) {
        const double c = -0.9 + 0.5 * i / 200;  // [-0.9, -0.4]
        FlatPunchOptions o{.n = 48, .variant = Variant::spectral, .error_estimate = false};
        o.half_length = 0.5 * (c + 1);
        const double fc = solve_flat_punch(k, o).sif_right;
        if (i > 0 && (fc > 0) != (prev_f > 0)) crossing = prev_c + (c - prev_c) * prev_f / (prev_f - fc);
        prev_c = c, prev_f = fc;
    }
    EXPECT_NEAR(crossing, u.c2, 1e-5);
}

TEST(UnilateralFlatPunch, SatisfiesTheIntegralEquationOffTheGrid) {
    // Residual of int_{c1}^{c2} phi(xi) K(xi - x) dxi = pi g at points between the collocation nodes,
    // with the log part exact (relation 3.5 on the zone) and F by a 4096-point Gauss–Chebyshev rule.
    const KernelTable k({1.8, 8.0, 800, 1000});
    const UnilateralFlatPunchSolution u = solve_unilateral_flat_punch(k, {.n = 64});
    const double l = 0.5 * (u.c2 - u.c1), m = 0.5 * (u.c1 + u.c2), eps = 8.0;
    const int q = 4096;
    const std::vector<double> th = chebyshev_angles(q), s = chebyshev_nodes(q);
    for (double r : {-0.93, -0.41, 0.17, 0.66}) {  // zone coordinate of x
        // P * phi(xi) dxi = Phi_zone(s)/sqrt(1 - s^2) ds * P, with g = 1: scale by P_per_g
        double log_part = 0, f_part = 0;
        const std::vector<double>& c = u.zone.Phi_series.coefficients;  // normalized Phi = c_0/2 + sum c_m T_m
        log_part += 0.5 * c[0] * M_PI * std::log(2.0 * eps / l);
        for (std::size_t j = 1; j < c.size(); ++j) log_part += c[j] * M_PI * std::cos(j * std::acos(r)) / j;
        for (int i = 0; i < q; ++i) f_part += (M_PI / q) * u.zone.Phi(s[i]) * k.F(l * (s[i] - r));
        const double lhs = u.P_per_g * (log_part + f_part);
        EXPECT_NEAR(lhs, M_PI, 1e-6) << "x = " << m + l * r;
    }
}
