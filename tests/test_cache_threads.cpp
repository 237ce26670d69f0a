// The kernel-table and sine-map caches under concurrent use: many threads build, share and clear
// tables at once (run under ThreadSanitizer by scripts/tsan.sh); every value equals the one from an
// uncached, single-threaded build of the same parameters.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "punchkit/flat_punch.hpp"
#include "punchkit/kernel.hpp"

using namespace punchkit;

TEST(CacheThreads, ConcurrentBuildsShareAndClearSafely) {
    const std::vector<LayerParameters> cases{{1.8, 0.25, 600, 1000}, {1.8, 0.5, 1200, 10}, {2.2, 1.0, 3.0, 5.0},
                                             {1.8, 8.0, 600, 1000},  {1.3, 0.25, 1.0, 0.0}};
    std::vector<double> reference;
    for (const auto& p : cases) reference.push_back(KernelTable(p, {.use_cache = false}).F(0.37));
    std::atomic<int> mismatches{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < 6; ++t)
        pool.emplace_back([&, t] {
            for (int round = 0; round < 12; ++round) {
                const std::size_t i = (t + round) % cases.size();
                const KernelTable k(cases[i]);
                if (k.F(0.37) != reference[i]) ++mismatches;
                if (t == 0 && round % 4 == 3) clear_kernel_cache();  // entries in use stay alive
            }
        });
    for (auto& th : pool) th.join();
    EXPECT_EQ(mismatches.load(), 0);
}

TEST(CacheThreads, ConcurrentSolvesAgreeWithASerialSolve) {
    // the sine-mapped matrices are cached per (n, beta): kl/mu = 1e3 uses them
    const LayerParameters p{1.8, 0.25, 1.0, 1000};
    const double serial = solve_flat_punch(KernelTable(p), {.n = 48, .error_estimate = false}).P_per_g;
    std::atomic<int> mismatches{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < 4; ++t)
        pool.emplace_back([&] {
            for (int r = 0; r < 3; ++r)
                if (solve_flat_punch(KernelTable(p), {.n = 48, .error_estimate = false}).P_per_g != serial) ++mismatches;
        });
    for (auto& th : pool) th.join();
    EXPECT_EQ(mismatches.load(), 0);
}
