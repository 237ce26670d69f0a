// OpenMP: one thread against the default thread count, in one run (issue 18, item 1).
//  - BM_*Loop/N/T: each kind of parallel loop alone, T threads (0: the default, omp_get_max_threads at
//    start; 1: one thread), to measure the size from which 2 threads beat 1 (spectral/detail/parallel_policy.hpp);
//  - BM_SolveFlatThreads/N/T, BM_SolveParabolicThreads/N/T: whole solves (paper's case, spectral variant,
//    no error estimate), target: at N <= 256 T = 0 never slower than T = 1, also with a competing busy process;
//  - BM_SolveHardThreads/C/T: hard-region solves at N = 256 (C: the case), whose work-sized regions use two threads.
// Run (min of interleaved repetitions):
//   ./build/bench/bench_parallel --benchmark_repetitions=7 --benchmark_enable_random_interleaving=true
//       --benchmark_report_aggregates_only=true   (one command line; see README "Performance")
// Waiting policy: as in the punchkit program, OMP_WAIT_POLICY=passive unless the environment sets it.
#include <benchmark/benchmark.h>

#include "bench_main.hpp"
#include <omp.h>

#include <algorithm>
#include <cstdlib>

#include "spectral/bases/chebyshev.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/parabolic_system.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/memory.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "spectral/bases/mapped_log_matrix.hpp"
#include "solvers/src/scheme_policy.hpp"

using namespace punchkit;
using namespace punchkit::bench;

namespace {
int default_threads = 1;

// Sets the calling thread's OpenMP thread count for one benchmark, restores it after.
struct Threads {
    explicit Threads(const benchmark::State& s) {
        const int t = static_cast<int>(s.range(1));
        omp_set_num_threads(t == 0 ? default_threads : t);
    }
    ~Threads() { omp_set_num_threads(default_threads); }
};


const KernelTable& thin_kernel() {  // eps = 0.05: regular part on the fine grid (add_fine_rows)
    static const KernelTable k({1.8, 0.05, 600, 1000});
    return k;
}
const KernelTable& edge_kernel() {  // kl/mu = 1e4: sine-mapped nodes
    static const KernelTable k({1.8, 0.25, 1.0, 1e4});
    return k;
}

void label(benchmark::State& s) { s.SetLabel(s.range(1) == 0 ? "default threads" : "1 thread"); }

// n^2 / 2 kernel lookups (collocation_matrix.cpp, flat_punch_matrix).
void BM_LookupLoop(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(flat_punch_matrix(kernel(), n, Variant::spectral));
    label(state);
}
// n^2 cheap entries (chebyshev.cpp, log_operator_matrix).
void BM_ElementLoop(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(log_operator_matrix(n));
    label(state);
}
// Rows of a fine-grid integral: M lookups and two FFTs per row (collocation_matrix.cpp, add_fine_rows).
void BM_FineRowLoop(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(flat_punch_matrix(thin_kernel(), n, Variant::spectral));
    label(state);
}
// q^2 / 2 lookups, a transpose and two batches of FFTs (coefficient_matrices.cpp), q for n modes.
void BM_CoefficientLoop(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0)), q = coefficient_grid_size(n, true);
    const PairKernel h = [](double w) { return kernel().derivative_regular_pair(w); };
    for (auto _ : state) benchmark::DoNotOptimize(kernel_coefficient_matrix(h, n + 1, n, q));
    label(state);
}
// Sine-mapped assembly with its cached parameter-free parts (sine_map.cpp / collocation_matrix.cpp).
void BM_SineMappedLoop(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    const double beta = sine_map_beta(edge_kernel().parameters());
    sine_mapped_log_matrix(n, beta);
    for (auto _ : state) benchmark::DoNotOptimize(sine_mapped_flat_punch_matrix(edge_kernel(), n, 1.0, beta));
    label(state);
}
void BM_SolveFlatThreads(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(solve_flat_punch(kernel(), {n, Variant::spectral, false}));
    label(state);
}
void BM_SolveParabolicThreads(benchmark::State& state) {
    Threads t(state);
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(solve_parabolic_punch(kernel(), {n, Variant::spectral, false, true}));
    label(state);
}

// The work-sized regions (parallel_min_samples, parallel_min_multiply_adds): hard-region solves at N = 256 whose rows
// sample the kernel at thousands of fine points each. Case 0: parabolic eps = 1, mu = 0.03, kl = 1e3 (split rows,
// 383 x 4800 samples); 1: parabolic eps = 0.25, mu = 0.1, kl = 1e4 (kl/mu = 1e5: 383 x 16384); 2: flat, the same layer.
void BM_SolveHardThreads(benchmark::State& state) {
    static const KernelTable slow({1.8, 1.0, 0.03, 1e3}), steep({1.8, 0.25, 0.1, 1e4});
    Threads t(state);
    const int c = static_cast<int>(state.range(0));
    for (auto _ : state) {
        if (c == 2) benchmark::DoNotOptimize(solve_flat_punch(steep, {256, Variant::spectral, false}));
        else benchmark::DoNotOptimize(solve_parabolic_punch(c == 0 ? slow : steep, {256, Variant::spectral, false, true}));
    }
    label(state);
}

#define PUNCHKIT_THREADS_BENCH(fn, sizes)                                                              \
    BENCHMARK(fn)->ArgsProduct({sizes, {0, 1}})->Unit(benchmark::kMicrosecond)->UseRealTime() \
        ->ComputeStatistics("min", min_of)

PUNCHKIT_THREADS_BENCH(BM_LookupLoop, benchmark::CreateRange(16, 1024, 2));
PUNCHKIT_THREADS_BENCH(BM_ElementLoop, benchmark::CreateRange(16, 2048, 2));
PUNCHKIT_THREADS_BENCH(BM_FineRowLoop, benchmark::CreateRange(16, 512, 2));
PUNCHKIT_THREADS_BENCH(BM_CoefficientLoop, benchmark::CreateRange(16, 1024, 2));
PUNCHKIT_THREADS_BENCH(BM_SineMappedLoop, benchmark::CreateRange(16, 1024, 2));
// Solves up to the target's N = 256 only: from DenseLU::lapack_min_n the LU is OpenBLAS's, whose thread
// count (0.3.21) stays at 1 for the whole process once a call came with one OpenMP thread.
PUNCHKIT_THREADS_BENCH(BM_SolveFlatThreads, benchmark::CreateRange(16, 256, 2));
PUNCHKIT_THREADS_BENCH(BM_SolveParabolicThreads, benchmark::CreateRange(16, 256, 2));
PUNCHKIT_THREADS_BENCH(BM_SolveHardThreads, benchmark::CreateDenseRange(0, 2, 1));

}  // namespace

int main(int argc, char** argv) {
    setenv("OMP_WAIT_POLICY", "passive", 0);  // before the OpenMP runtime starts, as the program does
    punchkit::reuse_large_allocations();
    default_threads = omp_get_max_threads();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
