// Kernel benchmarks: table build, and F evaluated per point by the fast path (tables) and the
// reference path (GSL quadrature). Counters: ns_per_point, max_abs_error (fast against reference
// at the same points). Run: ./build/bench/bench_kernel
#include "bench_main.hpp"

#include <cmath>
#include <vector>

#include "punchkit/kernel.hpp"
#include "punchkit/reference_kernel.hpp"

using namespace punchkit;
using namespace punchkit::bench;

namespace {
std::vector<double> points(int n) {
    std::vector<double> w(n);
    for (int i = 0; i < n; ++i) w[i] = -2.0 + 4.0 * (i + 0.5) / n;
    return w;
}

void BM_TableBuild(benchmark::State& state) {
    const LayerParameters p{1.8, 0.25, state.range(0) ? 600.0 : 600.0, state.range(0) ? 1000.0 : 0.0};
    for (auto _ : state) {
        KernelTable t(p, {.w_max = 2.0, .use_cache = false});
        benchmark::DoNotOptimize(&t);
    }
    state.SetLabel(state.range(0) ? "viscous (kl=1000)" : "elastic only (kl=0)");
}
BENCHMARK(BM_TableBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FastF(benchmark::State& state) {
    const KernelTable t(paper);
    const auto w = points(static_cast<int>(state.range(0)));
    for (auto _ : state)
        for (double x : w) benchmark::DoNotOptimize(t.F(x));
    state.counters["ns_per_point"] =
        benchmark::Counter(static_cast<double>(w.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
    // accuracy at a subset, against the reference path
    const ReferenceKernel ref(paper);
    double err = 0;
    for (std::size_t i = 0; i < w.size(); i += w.size() / 20) err = std::max(err, std::fabs(t.F(w[i]) - ref.values(w[i]).F));
    state.counters["max_abs_error"] = err;
}
BENCHMARK(BM_FastF)->Arg(10000);

void BM_ReferenceF(benchmark::State& state) {
    const ReferenceKernel ref(paper);
    const auto w = points(static_cast<int>(state.range(0)));
    for (auto _ : state)
        for (double x : w) benchmark::DoNotOptimize(ref.values(x).F);
    state.counters["ns_per_point"] =
        benchmark::Counter(static_cast<double>(w.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}
BENCHMARK(BM_ReferenceF)->Arg(100)->Unit(benchmark::kMillisecond);

// Table build plus 10^4 evaluations, the "build a table and evaluate F at 10^4 points".
void BM_FastBuildAndEvaluate(benchmark::State& state) {
    const auto w = points(10000);
    for (auto _ : state) {
        KernelTable t(paper, {.w_max = 2.0, .use_cache = false});
        for (double x : w) benchmark::DoNotOptimize(t.F(x));
    }
    state.counters["ns_per_point"] = benchmark::Counter(
        1e4, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FastBuildAndEvaluate)->Unit(benchmark::kMillisecond);
}  // namespace

PUNCHKIT_BENCHMARK_MAIN()
