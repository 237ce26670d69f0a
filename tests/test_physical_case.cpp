// Physical-units front end: round trips through the dimensionless solvers, and config errors.
#include <gtest/gtest.h>

#include <cmath>

#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/physical_case.hpp"

using namespace punchkit;

TEST(PhysicalCase, ParabolicRootFindingRecoversTheContactWidth) {
    // Choose a = 5 mm with eps = 8, mu = 600, kl = 1000; set P from the dimensionless solution
    // (P = Theta_f a^2 P_hat / R); the solver must find that a again.
    const double a = 5e-3, R = 0.2, G = 2e6, nu = 0.3, theta = G / (1 - nu);
    const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable({1.8, 8, 600, 1000}), {64});
    PhysicalCase c;
    c.punch = "parabolic";
    c.R = R, c.G = G, c.nu = nu, c.h = 8 * a, c.lambda = 2.0, c.V = 600 * a / 2.0, c.kl = 1000.0;
    c.P = theta * a * a * s.P_hat / R;
    const PhysicalSolution r = solve_physical_case(c);
    EXPECT_NEAR(r.a / a, 1.0, 1e-12);
    EXPECT_NEAR(r.P / c.P, 1.0, 1e-12);
    EXPECT_NEAR(r.eps, 8.0, 1e-10);
    EXPECT_NEAR(r.gamma, s.rho_gamma * a / R, 1e-12 * std::fabs(r.gamma));
    EXPECT_NEAR(r.e, s.e_over_a * a, 1e-12 * std::fabs(r.e));
    // the pressure integrates to P (trapezoid on 2001 points, p vanishes like a square root at the edges)
    const PhysicalSolution dense = solve_physical_case(c, 2001);
    double integral = 0;
    for (std::size_t i = 0; i + 1 < dense.x.size(); ++i)
        integral += 0.5 * (dense.q[i] + dense.q[i + 1]) * (dense.x[i + 1] - dense.x[i]);
    EXPECT_NEAR(integral / c.P, 1.0, 1e-4);
}

TEST(PhysicalCase, RectangularForceFromIndentation) {
    PhysicalCase c;
    c.punch = "rectangular";
    c.a = 0.01, c.delta = 1e-4, c.h = 0.0025, c.V = 6.0, c.lambda = 1.0, c.beta = 1.0 / 1001, c.G = 1e6, c.nu = 0.3;
    const PhysicalSolution r = solve_physical_case(c);
    const FlatPunchSolution s = solve_flat_punch(KernelTable({1.8, 0.25, 600, 1000}), {64});
    EXPECT_NEAR(r.kl, 1000.0, 1e-9);  // lambda/beta - 1
    EXPECT_NEAR(r.P, s.P_per_g * c.G / (1 - c.nu) * c.delta, 1e-9 * r.P);
    EXPECT_NEAR(r.e, s.e_over_a * c.a, 1e-12);
}
