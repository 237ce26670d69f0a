// Numerical-stability stress sweep over the corners and a random sample of the wide box
// eps in [0.01, 1e3], mu in [1e-3, 1e6], kl in [0, 1e6], kappa in [1, 3], N in [4, 4096]:
// every result is finite with a finite error estimate, or the solver refuses clearly
// (NumericalFailure / InvalidParameter); where the estimate claims accuracy it is checked
// against a solve with 4N.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"

using namespace punchkit;

namespace {

struct Outcome {
    bool refused = false;
    std::vector<double> values;  // outputs, then the error estimate
};

Outcome run(bool flat, const LayerParameters& p, int n) {
    try {
        const KernelTable k(p);
        if (flat) {
            const FlatPunchSolution s = solve_flat_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true});
            return {false, {s.P_per_g, s.e_over_a, s.sif_left, s.sif_right, s.min_Phi, s.condition_estimate, s.error_P}};
        }
        const ParabolicPunchSolution s = solve_parabolic_punch(k, {.n = n, .variant = Variant::spectral, .error_estimate = true, .indentation = true});
        return {false, {s.a, s.gamma, s.e, s.g, s.P_hat, s.error_estimate}};
    } catch (const NumericalFailure& e) {
        std::printf("  refused (%s): %s\n", p.describe().c_str(), e.what());
        return {true, {}};
    } catch (const InvalidParameter& e) {  // outside the supported range (supported_range.hpp), named
        EXPECT_EQ(e.parameter(), "mu") << p.describe();
        std::printf("  refused (%s): %s\n", p.describe().c_str(), e.what());
        return {true, {}};
    }
}

void expect_finite(const Outcome& o, const std::string& where) {
    if (o.refused) return;
    for (double v : o.values) EXPECT_TRUE(std::isfinite(v)) << where;
    EXPECT_GE(o.values.back(), 0.0) << where;
}

}  // namespace

TEST(Stress, CornersOfTheBoxGiveFiniteResultsOrAClearRefusal) {
    int refused = 0, total = 0;
    for (bool flat : {true, false})
        for (double kappa : {1.0, 3.0})
            for (double eps : {0.01, 1e3})
                for (double mu : {1e-3, 1e6})
                    for (double kl : {0.0, 1e6}) {
                        const LayerParameters p{kappa, eps, mu, kl};
                        const Outcome o = run(flat, p, 32);
                        if (flat && !o.refused)
                            std::printf("  flat %s: reciprocal condition estimate %.2e\n", p.describe().c_str(), o.values[5]);
                        ++total;
                        refused += o.refused;
                        expect_finite(o, (flat ? "flat " : "parabolic ") + p.describe());
                    }
    std::printf("  corners: %d cases, %d refused\n", total, refused);
}

TEST(Stress, RandomSampleAndHonestErrorEstimates) {
    std::mt19937 g(7);
    std::uniform_real_distribution<double> U(0, 1);
    int checked = 0;
    for (int i = 0; i < 24; ++i) {
        const LayerParameters p{1.0 + 2.0 * U(g), 0.01 * std::pow(1e5, U(g)), 1e-3 * std::pow(1e9, U(g)),
                                i % 5 == 0 ? 0.0 : std::pow(1e6, U(g))};
        const bool flat = i % 2;
        const int n = 4 << static_cast<int>(5 * U(g));  // 4 .. 64
        const Outcome o = run(flat, p, n);
        const std::string where = (flat ? "flat " : "parabolic ") + p.describe() + " n=" + std::to_string(n);
        expect_finite(o, where);
        if (o.refused || o.values.back() > 1e-3) continue;
        // the estimate claims at least 3 digits: hold it against 4n
        const Outcome r = run(flat, p, 4 * n);
        ASSERT_FALSE(r.refused) << where;
        const double err = std::fabs(o.values[0] / r.values[0] - 1);
        EXPECT_LE(err, 10 * o.values.back() + 1e-12) << where << " true " << err << " estimate " << o.values.back();
        ++checked;
    }
    std::printf("  estimates checked against 4N: %d\n", checked);
    EXPECT_GE(checked, 6);
}

TEST(Stress, LargestN) {
    const Outcome o = run(true, {1.8, 0.25, 600, 1000}, 4096);
    ASSERT_FALSE(o.refused);
    expect_finite(o, "flat n=4096");
    EXPECT_LT(o.values.back(), 1e-10);
}
