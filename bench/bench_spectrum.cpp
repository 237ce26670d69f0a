// Retardation spectra (issue 17): a 10-term solve against a one-term solve once the tables are built, and the
// table build per term. Cases: eps = 0.5, 10 terms kl_i = 300 s 0.7^i, mu_i = 10^(i/2) (s = 0.1: sum kl_i/mu_i = 39,
// Chebyshev nodes; s = 1: 385, sine-mapped nodes) against the one term (sum kl_i, mu with the same kl/mu sum).
#include "bench_main.hpp"

#include <cmath>
#include <vector>

#include "punchkit/flat_punch.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/parabolic_punch.hpp"

using namespace punchkit;

namespace {

LayerParameters layer(int terms, double s, double speed = 1.0) {
    std::vector<ViscousTerm> t;
    for (int i = 0; i < 10; ++i) t.push_back({s * 300.0 * std::pow(0.7, i), std::pow(10.0, 0.5 * i) / speed});
    if (terms == 10) return LayerParameters::with_spectrum(1.8, 0.5, t);
    double kl = 0, r = 0;
    for (const ViscousTerm& x : t) kl += x.kl, r += x.kl / x.mu;
    if (terms == 0) return {1.8, 0.5, t[0].mu, r * t[0].mu};  // the smallest mu, the same sum kl/mu: the same fine grid
    return {1.8, 0.5, kl / r, kl};  // one term with the same sum kl and sum kl/mu (the same scheme)
}

// args: terms (1 or 10; slow motion also 0), n, s x 10
void BM_SpectrumFlatSolve(benchmark::State& state) {
    const KernelTable k(layer(static_cast<int>(state.range(0)), state.range(2) / 10.0));
    const FlatPunchOptions o{.n = static_cast<int>(state.range(1))};
    for (auto _ : state) benchmark::DoNotOptimize(solve_flat_punch(k, o).P_per_g);
}
void BM_SpectrumParabolicSolve(benchmark::State& state) {
    const KernelTable k(layer(static_cast<int>(state.range(0)), state.range(2) / 10.0));
    const ParabolicPunchOptions o{.n = static_cast<int>(state.range(1))};
    for (auto _ : state) benchmark::DoNotOptimize(solve_parabolic_punch(k, o).a);
}
BENCHMARK(BM_SpectrumFlatSolve)->ArgsProduct({{1, 10}, {64, 128}, {1, 10}})->Unit(benchmark::kMillisecond);

// Slow motion: every mu_i / 30 (mu_i = 0.033 .. 1054; terms below mu = 1 take the windowed split, and with them the
// whole spectrum on one fine grid). s = 0.1: sum kl_i/mu_i = 1157, s = 1: 1.2e4 (sine-mapped nodes at n = 64, 128);
// terms = 1: one term with the same sum kl and sum kl/mu (mu = 0.084: a fine grid half the spectrum's, whose smallest
// mu_i = 0.033 sets it), terms = 0: one term at mu = 0.033 with the same sum kl/mu (the same nodes and fine grid).
void BM_SpectrumSlowFlatSolve(benchmark::State& state) {
    const KernelTable k(layer(static_cast<int>(state.range(0)), state.range(2) / 10.0, 30.0));
    const FlatPunchOptions o{.n = static_cast<int>(state.range(1))};
    for (auto _ : state) benchmark::DoNotOptimize(solve_flat_punch(k, o).P_per_g);
}
void BM_SpectrumSlowParabolicSolve(benchmark::State& state) {
    const KernelTable k(layer(static_cast<int>(state.range(0)), state.range(2) / 10.0, 30.0));
    const ParabolicPunchOptions o{.n = static_cast<int>(state.range(1))};
    for (auto _ : state) benchmark::DoNotOptimize(solve_parabolic_punch(k, o).a);
}
BENCHMARK(BM_SpectrumSlowFlatSolve)->ArgsProduct({{0, 1, 10}, {64, 128}, {1, 10}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpectrumSlowParabolicSolve)->ArgsProduct({{0, 1, 10}, {64, 128}, {1, 10}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpectrumParabolicSolve)->ArgsProduct({{1, 10}, {64, 128}, {1, 10}})->Unit(benchmark::kMillisecond);

// One viscous table (no cache) per term: mu_i = 10^(i/2), eps = 0.5.
void BM_SpectrumTableBuildPerTerm(benchmark::State& state) {
    const LayerParameters p{1.8, 0.5, std::pow(10.0, 0.5 * state.range(0)), 100.0};
    for (auto _ : state) benchmark::DoNotOptimize(KernelTable(p, {.use_cache = false}).has_viscous_table());
}
BENCHMARK(BM_SpectrumTableBuildPerTerm)->DenseRange(0, 9, 3)->Unit(benchmark::kMillisecond);

}  // namespace

PUNCHKIT_BENCHMARK_MAIN()
