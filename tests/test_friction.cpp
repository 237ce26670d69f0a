// The hysteretic friction of the parabolic punch: T = P (gamma - e/R) (the pressure on a frictionless
// cylinder acts through its axis), checked against T = int q g'(x) dx by quadrature of the pressure
// profile, its sign (against the motion toward -x) and its elastic limits kl -> 0, mu -> 0, mu -> inf.
#include <gtest/gtest.h>

#include <cmath>

#include "punchkit/parabolic_punch.hpp"
#include "punchkit/physical_case.hpp"

using namespace punchkit;

namespace {

ParabolicPunchSolution solve(double eps, double mu, double kl, int n) {
    return solve_parabolic_punch(KernelTable({1.8, eps, mu, kl}), {.n = n});
}

// T/P at rho = 1 from the pressure: int p(x) g'(x) dx, g' = gamma - x, by the midpoint rule in
// x = cos(theta) (p vanishes like sqrt(1 - x^2): the integrand is smooth and periodic in theta).
double friction_from_pressure(const ParabolicPunchSolution& s) {
    const int m = 2000;
    double sum = 0;
    for (int k = 0; k < m; ++k) {
        const double th = M_PI * (k + 0.5) / m, x = std::cos(th);
        sum += s.pressure(x) * (s.rho_gamma - x) * std::sin(th);
    }
    return sum * M_PI / m;
}

}  // namespace

TEST(Friction, EqualsTheIntegralOfPressureTimesSlope) {
    struct Case { double eps, mu, kl; int n; };
    for (Case c : {Case{8, 600, 1001, 64}, Case{0.25, 3, 1000, 128}, Case{1, 1, 1000, 128} /* sine-mapped */,
                   Case{0.25, 0.5, 1000, 512} /* windowed */}) {
        const ParabolicPunchSolution s = solve(c.eps, c.mu, c.kl, c.n);
        const double from_pressure = friction_from_pressure(s);       // T/P at rho = 1
        EXPECT_NEAR(from_pressure, s.rho_gamma - s.e_over_a, 1e-10 * std::fabs(s.rho_gamma)) << c.eps << " " << c.mu;
        // the paper's normalization: (T/P) sqrt(Theta_f R/P) = (gamma1 - e1)/sqrt(P_hat) = gamma - e
        EXPECT_NEAR(s.friction(), from_pressure / std::sqrt(s.P_hat), 1e-10 * std::fabs(s.friction()));
        std::printf("  eps=%g mu=%g: friction %.12f, from the pressure %.12f\n", c.eps, c.mu, s.friction(),
                    from_pressure / std::sqrt(s.P_hat));
    }
    // the paper's case eps = 8, mu = 600 (gamma = 1.3127, e = -0.1689 printed): T opposes the motion
    EXPECT_NEAR(solve(8, 600, 1001, 64).friction(), 1.3127 + 0.1689, 2e-4);
}

TEST(Friction, OpposesTheMotionAndVanishesInTheElasticLimits) {
    for (double eps : {0.25, 8.0}) {
        double previous = 0;
        for (double mu : {0.1, 0.3, 1.0}) {  // mu -> 0: toward the relaxed elastic layer, friction falls
            const ParabolicPunchSolution s = solve(eps, mu, 1000, mu < 1 ? 512 : 128);
            EXPECT_LT(s.error_estimate, 2e-3) << eps << " " << mu;
            EXPECT_GT(s.friction(), previous) << eps << " " << mu;
            previous = s.friction();
        }
        for (double mu : {10.0, 1e3, 1e5}) EXPECT_GT(solve(eps, mu, 1000, 64).friction(), 0) << eps << " " << mu;
        // mu -> infinity: the instantaneous elastic layer; measured rate 1/mu
        const double r = solve(eps, 1e5, 1000, 64).friction() / solve(eps, 1e6, 1000, 64).friction();
        EXPECT_NEAR(r, 10.0, 0.05) << eps;
    }
    // kl -> 0: linear in kl, and zero for the elastic layer (symmetric contact)
    const double f2 = solve(1, 10, 1e-2, 64).friction(), f3 = solve(1, 10, 1e-3, 64).friction();
    EXPECT_GT(f3, 0);
    EXPECT_NEAR(f2 / f3, 10.0, 0.01);
    EXPECT_NEAR(solve(1, 10, 0, 64).friction(), 0.0, 1e-13);
}

TEST(Friction, PhysicalForceCoefficientAndDissipation) {
    PhysicalCase c;
    c.punch = "parabolic";
    c.P = 1000, c.R = 0.1, c.h = 0.06, c.V = 4.5, c.lambda = 1, c.beta = 0.000999, c.G = 1e6, c.nu = 0.3;
    const PhysicalSolution r = solve_physical_case(c);
    const double theta = c.G / (1 - c.nu);
    const ParabolicPunchSolution s = solve(r.eps, r.mu, r.kl, 64);
    // T/P sqrt(Theta_f R/P) is the dimensionless friction at the solved a
    EXPECT_NEAR(r.friction_coefficient * std::sqrt(theta * c.R / c.P), s.friction(), 1e-9 * s.friction());
    EXPECT_NEAR(r.T, r.friction_coefficient * r.P, 1e-12 * r.T);
    EXPECT_NEAR(r.dissipation, r.T * c.V, 1e-12 * r.dissipation);
    EXPECT_GT(r.T, 0);
    // the flat, level punch: no horizontal force, the moment P e keeps it level
    PhysicalCase f = c;
    f.punch = "rectangular", f.a = 0.01, f.delta = 1e-4;
    const PhysicalSolution q = solve_physical_case(f);
    EXPECT_EQ(q.T, 0.0);
    EXPECT_NEAR(q.moment, q.P * q.e, 1e-12 * std::fabs(q.moment));
}
