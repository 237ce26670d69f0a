// Issue 18 items 3 and 4: what a parabolic sweep costs per case, with and without the indentation g, in one
// process (arg 1: g computed). The grid is the README's 400-case sweep: kappa 1.8, kl 1000, 10 eps values
// (0.25 .. 128, doubling) x 40 mu values (1 .. 1e4, log-spaced), n = 64 with the error estimate, one thread,
// the kernel cache cleared at the start of every iteration (tables built as in a fresh `punchkit sweep`).
// CPU per case: the CPU time / 400. Ratios in one run: --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include "bench_main.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/parabolic_punch.hpp"

using namespace punchkit;
using namespace punchkit::bench;

namespace {
std::vector<LayerParameters> cases() {
    std::vector<LayerParameters> c;
    for (int e = 0; e < 10; ++e)
        for (int m = 0; m < 40; ++m) c.push_back({1.8, 0.25 * std::pow(2.0, e), std::pow(10.0, 4.0 * m / 39.0), 1000});
    return c;
}

void BM_ParabolicSweep(benchmark::State& state) {
    omp_set_num_threads(1);
    const bool g = state.range(0) != 0;
    const std::vector<LayerParameters> grid = cases();
    double sum = 0;
    for (auto _ : state) {
        clear_kernel_cache();
        for (const LayerParameters& p : grid) {
            try {
                const ParabolicPunchSolution s = solve_parabolic_punch(KernelTable(p), {.n = 64, .indentation = g});
                sum += s.a;
            } catch (const NumericalFailure&) {
            }
        }
    }
    benchmark::DoNotOptimize(sum);
    state.counters["cases"] = static_cast<double>(grid.size());
    state.SetLabel(g ? "a, gamma, e, g" : "a, gamma, e");
}
BENCHMARK(BM_ParabolicSweep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", min_of);
}  // namespace

PUNCHKIT_BENCHMARK_MAIN()
