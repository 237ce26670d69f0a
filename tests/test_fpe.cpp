// Floating-point exceptions (invalid, divide-by-zero, overflow) trapped while the solvers run on
// the paper's cases: any of them raises SIGFPE and fails this test program.
#include <fenv.h>
#include <gtest/gtest.h>

#include <cmath>

#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"

using namespace punchkit;

TEST(FloatingPointExceptions, NoneOnThePapersCases) {
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    int solved = 0;
    for (double eps : {0.25, 8.0})
        for (double mu : {600.0, 800.0, 1000.0, 0.5})
            for (double kl : {1000.0, 0.0})
                for (Variant v : {Variant::spectral, Variant::paper}) {
                    const KernelTable k({1.8, eps, mu, kl});
                    const FlatPunchSolution f = solve_flat_punch(k, {.n = 64, .variant = v, .error_estimate = true});
                    const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = 64, .variant = v, .error_estimate = true, .indentation = true});
                    EXPECT_TRUE(std::isfinite(f.P_per_g + s.a + s.g + f.Phi(0.3) + s.pressure(-0.2)));
                    for (double w : {-2.0, -0.3, 0.0, 0.7, 2.0}) {
                        const KernelValues kv = k.all(w);
                        (void)kv;
                    }
                    ++solved;
                }
    fedisableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    EXPECT_EQ(solved, 32);
}

TEST(FloatingPointExceptions, NoneOnTheExactEdgeWindowRows) {
    // The parabolic punch's rows whose window meets an edge, integrated in c from kl/mu = 5e4 (round 16): the split
    // rows (mu = 0.2) and the fine-grid ones (mu = 0.01), a window reaching both edges (mu = 0.9; kl = 1e5, beyond the
    // box of issue 13 but accepted), odd and small n.
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    for (const LayerParameters& p : {LayerParameters{1.0, 0.25, 0.2, 1e4}, LayerParameters{1.8, 0.25, 0.9, 1e5},
                                     LayerParameters{3.0, 0.01, 0.01, 1e3}})
        for (int n : {8, 33, 64}) {
            const KernelTable k(p);
            const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n, .error_estimate = true, .indentation = true});
            EXPECT_TRUE(std::isfinite(s.a + s.gamma + s.e + s.g + s.pressure(0.99))) << p.describe() << " n = " << n;
        }
    fedisableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
}
