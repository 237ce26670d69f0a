// The tolerance-driven doubling of N (solvers/src/doubling.hpp) on scripted estimate sequences: the
// sequences are measured ones (docs: parabolic punch at eps = 0.01, mu = 1, kl = 1000 from n = 32) or
// constructed to diverge, so the stopping rule is checked independently of any solver.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "solvers/src/doubling.hpp"
#include "solvers/src/estimate_levels.hpp"

namespace {

struct FakeOptions {
    int n = 16;
    bool error_estimate = false;
    std::function<void(int, double)> progress;
};
struct FakeSolution {
    int n = 0;
    double error_estimate = 0;
};

// Runs the doubling over a table n -> estimate; returns the solution and the n's tried.
std::pair<FakeSolution, std::vector<int>> run(const std::map<int, double>& estimates, int n0, double tol, int max_n = 4096,
                                              double floor = 0.0) {
    std::vector<int> tried;
    FakeOptions o;
    o.n = n0;
    const FakeSolution s = punchkit::detail::solve_doubling_n(
        o, tol, max_n,
        [&](const FakeOptions& opt) {
            EXPECT_TRUE(opt.error_estimate);
            tried.push_back(opt.n);
            return FakeSolution{opt.n, estimates.at(opt.n)};
        },
        [](const FakeSolution& f) { return f.error_estimate; }, floor);
    return {s, tried};
}

}  // namespace

TEST(Doubling, GoesThroughAPreAsymptoticRise) {
    // measured: 1.2, 1.4, 6.5, 0.62, 1.3e-4, 1.1e-5 (n = 32 .. 1024), then geometric
    const std::map<int, double> e{{32, 1.2}, {64, 1.4}, {128, 6.5}, {256, 0.62}, {512, 1.3e-4}, {1024, 1.1e-5}, {2048, 1e-9}, {4096, 1e-13}};
    const auto [s, tried] = run(e, 32, 1e-8);
    EXPECT_EQ(s.n, 2048);
    EXPECT_EQ(tried.back(), 2048);
}

TEST(Doubling, StopsWhenTheEstimateDiverges) {
    // the attack's case: the estimate grows from 0.48 (it ran to n = 4096 for 585 s)
    const std::map<int, double> e{{64, 0.48}, {128, 0.45}, {256, 1.0}, {512, 0.53}, {1024, 30}, {2048, 100}, {4096, 4300}};
    const auto [s, tried] = run(e, 64, 1e-8);
    EXPECT_EQ(tried, (std::vector<int>{64, 128, 256, 512, 1024}));  // four doublings without falling below 0.48/1.5
    EXPECT_EQ(s.n, 128);  // the best solution is returned; its estimate says it misses the tolerance
    EXPECT_DOUBLE_EQ(s.error_estimate, 0.45);
}

TEST(Doubling, StopsAtTheRoundingFloorAndAtMaxN) {
    const std::map<int, double> floor{{16, 1e-6}, {32, 1e-12}, {64, 3e-15}, {128, 4e-15}, {256, 2.5e-15}, {512, 5e-15}, {1024, 3e-15}};
    const auto [s, tried] = run(floor, 16, 1e-16);
    EXPECT_EQ(tried.back(), 1024);  // 128 .. 1024: no value below 3e-15/1.5
    EXPECT_DOUBLE_EQ(s.error_estimate, 2.5e-15);
    const auto [t, tried_t] = run(floor, 16, 1e-16, 64);
    EXPECT_EQ(tried_t.back(), 64);
    EXPECT_EQ(run(floor, 16, 1e-10).first.n, 32);  // met: the first n that meets it
}

TEST(Doubling, StopsWhereTheEstimateReachesTheSolversFloor) {
    // A solver whose estimates never go below its rounding floor (1e-13): a tolerance below it is out of reach, so the
    // doubling stops at the first n at the floor instead of running four more (measured before: parabolic punch,
    // eps = 0.25, mu = 1, kl = 1e4, --tol 1e-13 from n = 32 went on to n = 2048, 5.6 s, for the same 3e-13).
    const std::map<int, double> e{{32, 1e-6}, {64, 1e-10}, {128, 1e-13}, {256, 1e-13}, {512, 1e-13}, {1024, 1e-13}, {2048, 1e-13}};
    const auto [s, tried] = run(e, 32, 1e-14, 4096, 1e-13);
    EXPECT_EQ(tried, (std::vector<int>{32, 64, 128}));
    EXPECT_EQ(s.n, 128);
    EXPECT_EQ(run(e, 32, 1e-14).second.back(), 2048);  // without the floor: the stall rule, four doublings later
    EXPECT_EQ(run(e, 32, 1e-9, 4096, 1e-13).first.n, 64);  // a reachable tolerance: as before
}

TEST(Doubling, TakesEachSolutionsOwnFloor) {
    // The parabolic punch's schemes have different floors (sine-mapped: up to 5e-17 (1 + kl); the orthogonal-polynomial
    // method: 3e-13): a floor that is a function of the solution stops only where that solution's floor is reached.
    // Scripted: the tolerance 1e-13 lies between a coarse scheme's floor 1e-12 and a fine one's 1e-14.
    const std::map<int, double> e{{32, 1e-8}, {64, 1e-12}, {128, 1e-12}, {256, 5e-14}, {512, 5e-14}};
    auto run_with_coarse_up_to = [&](int coarse_max_n) {
        FakeOptions o;
        o.n = 32;
        return punchkit::detail::solve_doubling_n(
            o, 1e-13, 4096, [&](const FakeOptions& opt) { return FakeSolution{opt.n, e.at(opt.n)}; },
            [](const FakeSolution& f) { return f.error_estimate; },
            [=](const FakeSolution& f) { return f.n <= coarse_max_n ? 1e-12 : 1e-14; });
    };
    EXPECT_EQ(run_with_coarse_up_to(64).n, 64);  // 64 is at its own floor (1e-12): out of reach for that scheme
    EXPECT_EQ(run_with_coarse_up_to(32).n, 256);  // 64 and 128 above their floor 1e-14: on to 256, which meets 1e-13
}

TEST(EstimateLevels, ExtrapolatedLevelBoundsGeometricErrorsAndFallsBackElsewhere) {
    // The tight level (estimate_levels.hpp) on constructed error sequences e(n/2), e(7n/8), e(n) of one sign (the
    // changes d = e(7n/8) - e(n), d2 = e(n/2) - e(n)): for errors falling by rho per n/8 the estimate bounds e(n)
    // within 30x; the old 3 d was up to 300x. It assumes the last n/8 falls at least 4.3-fold: a 2-fold last fall
    // after a 1e4-fold one is below it (the documented limit); the plain rule is kept where the change is below the
    // floor, where the n/2 solve was unresolved, and for NaN.
    using punchkit::detail::CoarseLevel;
    using punchkit::detail::extrapolated_estimate;
    const CoarseLevel tight{112, 3.0};
    const double floor = 1e-16;
    for (double rho : {1e-2, 0.05, 0.1, 0.2, 0.3, 0.5}) {
        const double e78 = 1e-12, en = rho * e78, en2 = e78 / (rho * rho * rho);
        if (en2 > 1e-4) continue;  // outside the asymptotic range: the plain rule (below)
        const double est = extrapolated_estimate(tight, e78 - en, en2 - en, floor);
        EXPECT_GE(est, en) << rho;
        EXPECT_LE(est, 30.0 * en) << rho;
        EXPECT_LE(est, 3.0 * (e78 - en)) << rho;  // never above the plain rule
    }
    const double slow_last = extrapolated_estimate(tight, 1e-8 - 5e-9, 1e-4 - 5e-9, floor);  // 1e4 over three n/8
    EXPECT_LT(slow_last, 5e-9);  // e(n) = 5e-9 after e(7n/8) = 1e-8: the rule's assumption fails, as documented
    EXPECT_EQ(extrapolated_estimate(tight, 5e-17, 1e-9, floor), punchkit::detail::estimate_from_change(tight, 5e-17, floor));  // d < floor
    // near the floor: each solution's noise (up to the floor) counted in the discretization error at 7n/8
    EXPECT_GE(extrapolated_estimate(tight, 3e-16, 1e-9, floor), 0.3 * (3e-16 + 2e-16) + 1e-16);
    EXPECT_EQ(extrapolated_estimate(tight, 1e-12, 0.5, floor), punchkit::detail::estimate_from_change(tight, 1e-12, floor));
    EXPECT_EQ(extrapolated_estimate(tight, 1e-12, 1.0, floor), punchkit::detail::estimate_from_change(tight, 1e-12, floor));
    EXPECT_TRUE(std::isinf(extrapolated_estimate(tight, std::nan(""), 1e-9, floor)));
    EXPECT_GE(extrapolated_estimate(tight, 1e-12, 1e-9, 1e-13), 1e-13);  // never below the floor
}
