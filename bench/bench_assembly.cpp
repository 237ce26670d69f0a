// Assembly and solve benchmarks (issue: run time against error). Counters:
//  - error: max abs difference to a converged reference computed once (per N);
//  - per_entry_us: for the per-entry adaptive quadrature baseline, time per coefficient.
// Run: ./build/bench/bench_assembly [--benchmark_filter=...]
#include "bench_main.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "quadrature/src/adaptive_coefficients.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/parabolic_system.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/extended_flat_matrix.hpp"
#include "spectral/assembly/extended_parabolic_system.hpp"
#include "solvers/src/dense_lu.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "spectral/bases/mapped_log_matrix.hpp"
#include "spectral/detail/fast_dct.hpp"

using namespace punchkit;
using namespace punchkit::bench;

namespace {
PairKernel H() {
    return [](double w) { return kernel().derivative_regular_pair(w); };
}
// Converged G_mn-type reference (spectral remainder H), from a transform on a 4x finer grid.
const Eigen::MatrixXd& reference_H(int n) {
    static std::map<int, Eigen::MatrixXd> cache;
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, kernel_coefficient_matrix(H(), n + 1, n, 4 * n + 64)).first;
    return it->second;
}

void BM_GmnByDCT(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    Eigen::MatrixXd C;
    for (auto _ : state) C = kernel_coefficient_matrix(H(), n + 1, n, coefficient_grid_size(n, true));
    if (n <= 1024) state.counters["error"] = (C - reference_H(n)).cwiseAbs().maxCoeff();
}
BENCHMARK(BM_GmnByDCT)->RangeMultiplier(2)->Range(16, 2048)->Unit(benchmark::kMillisecond);

// (a) the same samples, but the 2-D sum as two dense matrix products (no FFT): O(q^2 n).
void BM_GmnByDenseSums(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0)), q = coefficient_grid_size(n, true);
    Eigen::MatrixXd C;
    for (auto _ : state) {
        const std::vector<double> ang = chebyshev_angles(q);
        Eigen::MatrixXd X(q, q), V(n + 1, q), U(q, n);
        for (int i = 0; i < q; ++i)
            for (int j = 0; j < q; ++j) {
                const double w = std::cos(ang[j]) - std::cos(ang[i]);
                const auto v = kernel().derivative_regular_pair(std::fabs(w));
                X(i, j) = (w <= 0 ? v.minus : v.plus) * std::sin(ang[j]);
            }
        for (int i = 0; i < q; ++i) {
            for (int m = 0; m <= n; ++m)
                V(m, i) = (M_PI / q) * (m == 0 ? 1 / std::sqrt(M_PI) : std::sqrt(2 / M_PI)) * std::cos(m * ang[i]);
            for (int k = 1; k <= n; ++k) U(i, k - 1) = (M_PI / q) * std::sqrt(2 / M_PI) * std::sin(k * ang[i]);
        }
        C = V * X * U;
    }
    state.counters["error"] = (C - reference_H(n)).cwiseAbs().maxCoeff();
}
BENCHMARK(BM_GmnByDenseSums)->RangeMultiplier(2)->Range(16, 1024)->Unit(benchmark::kMillisecond);

// (b) per-entry nested adaptive quadrature (GSL QAG); timed on a sample of entries, reported per
// entry and extrapolated to all (n+1) n entries in the counter full_matrix_s.
void BM_GmnByPerEntryQuadrature(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    auto h = [](double w) {
        const auto v = kernel().derivative_regular_pair(std::fabs(w));
        return w >= 0 ? v.plus : v.minus;
    };
    const int sample = 12;
    double err = 0;
    for (auto _ : state)
        for (int s = 0; s < sample; ++s) {
            const int m = (s * 7) % (n + 1), k = 1 + (s * 5) % n;
            const Estimate e = adaptive_coefficient(h, m, k, 1e-13);
            err = std::max(err, std::fabs(e.value - reference_H(n)(m, k - 1)));
        }
    state.counters["per_entry_us"] = benchmark::Counter(sample, benchmark::Counter::kIsIterationInvariantRate |
                                                                    benchmark::Counter::kInvert);
    state.counters["error"] = err;
}
BENCHMARK(BM_GmnByPerEntryQuadrature)->Arg(16)->Arg(64)->Arg(256)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_FlatCollocationMatrix(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(flat_punch_matrix(kernel(), n, Variant::spectral));
}
BENCHMARK(BM_FlatCollocationMatrix)->RangeMultiplier(2)->Range(16, 2048)->Unit(benchmark::kMillisecond);

// The whole parabolic system (4.14) of the spectral variant: H_mn by DCT plus the exact banded
// (kl/mu) E' a E part. What a solve assembles before its LU.
void BM_ParabolicSystemMatrix(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(parabolic_system_matrix(kernel(), n, Variant::spectral));
}
BENCHMARK(BM_ParabolicSystemMatrix)->RangeMultiplier(2)->Range(16, 2048)->Unit(benchmark::kMillisecond);

// Sine-mapped flat punch (kl/mu = 1e4, beta = 2): the parameter-free log matrix is built once per
// (n, beta) and cached, so its build is timed on the first call only (one iteration), then the
// parameter-dependent assembly with the cached matrix.
void BM_SineMappedLogMatrixBuild(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(sine_mapped_log_matrix(n, 2.0));
}
BENCHMARK(BM_SineMappedLogMatrixBuild)->Arg(128)->Arg(1024)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_SineMappedFlatMatrix(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    static const KernelTable k({1.8, 0.25, 1.0, 1e4});
    const double beta = sine_map_beta(k.parameters());
    sine_mapped_log_matrix(n, beta);  // cached before timing
    for (auto _ : state) benchmark::DoNotOptimize(sine_mapped_flat_punch_matrix(k, n, 1.0, beta));
}
BENCHMARK(BM_SineMappedFlatMatrix)->Arg(128)->Arg(1024)->Unit(benchmark::kMillisecond);

// Sine-mapped parabolic punch (kl/mu = 1e4, beta = 2.5): the parameter-free derivative rows (log and
// Cauchy weights at the n - 1 Gauss points; O(n^3), partly in long double) once per (n, beta), then the
// parameter-dependent derivative matrix with the cached rows.
void BM_SineMappedDerivativeRowsBuild(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(sine_mapped_derivative_rows(n, 2.5));
}
BENCHMARK(BM_SineMappedDerivativeRowsBuild)->Arg(128)->Arg(1024)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_SineMappedDerivativeMatrix(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    static const KernelTable k({1.8, 0.25, 1.0, 1e4});
    const double beta = parabolic_sine_map_beta(k.parameters());
    sine_mapped_derivative_rows(n, beta);  // cached before timing
    for (auto _ : state) benchmark::DoNotOptimize(sine_mapped_derivative_matrix(k, n, beta));
}
BENCHMARK(BM_SineMappedDerivativeMatrix)->Arg(128)->Arg(1024)->Unit(benchmark::kMillisecond);

// The parabolic punch in its edge layer (eps = 0.25, mu = 1, kl = 1e4): a whole solve (no error estimate;
// set-up cached after the first iteration) with the orthogonal-polynomial method (Chebyshev nodes) and
// with the sine-mapped scheme. Counter error: worst relative error of a, gamma, e, g against the
// Chebyshev-node solution at n = 4096.
const ParabolicPunchSolution& edge_layer_reference() {
    static const ParabolicPunchSolution r = solve_parabolic_punch(
        KernelTable({1.8, 0.25, 1.0, 1e4}), {4096, Variant::spectral, false, true, Nodes::chebyshev});
    return r;
}
void BM_ParabolicEdgeLayerSolve(benchmark::State& state) {
    const bool mapped = state.range(0) != 0;
    const int n = static_cast<int>(state.range(1));
    static const KernelTable k({1.8, 0.25, 1.0, 1e4});
    const ParabolicPunchOptions o{.n = n, .variant = Variant::spectral, .error_estimate = false, .indentation = true, .nodes = mapped ? Nodes::sine_mapped : Nodes::chebyshev};
    ParabolicPunchSolution s = solve_parabolic_punch(k, o);
    for (auto _ : state) benchmark::DoNotOptimize(s = solve_parabolic_punch(k, o));
    const ParabolicPunchSolution& r = edge_layer_reference();
    auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
    state.counters["error"] = std::max({rel(s.a, r.a), rel(s.gamma, r.gamma), rel(s.e, r.e), rel(s.g, r.g)});
    state.SetLabel(mapped ? "sine-mapped" : "chebyshev");
}
BENCHMARK(BM_ParabolicEdgeLayerSolve)
    ->Args({0, 1024})->Args({0, 2048})->Args({1, 128})->Args({1, 192})
    ->Unit(benchmark::kMillisecond);

// Issue 13's hard region (slow motion, mu < 1): a whole solve at the automatic scheme (no error estimate; set-ups
// cached after the first iteration), one thread. Arg: case index. Counter error: worst relative error (flat: P, and
// e absolute; parabolic: a, g relative, gamma, e relative to max(|v|, 1e-3 a)) against the Chebyshev-node solution
// at n = 2048 (an independent discretization; docs/method.md section 6).
// Run: OMP_NUM_THREADS=1 ./build/bench/bench_assembly --benchmark_filter=HardRegion --benchmark_repetitions=5
// Case 4 is the box's edge kl/mu = 1e5 (its Chebyshev n = 2048 agrees with n = 4096 to 1.2e-13 in gamma, 7e-14 relative).
const std::vector<LayerParameters> hard_cases{
    {1.8, 0.25, 0.1, 1e3}, {1.8, 1.0, 0.03, 1e3}, {1.8, 0.25, 0.3, 1e3}, {1.8, 0.05, 0.1, 1e2}, {1.8, 0.25, 0.1, 1e4}};
const KernelTable& hard_kernel(int i) {
    static std::map<int, KernelTable> cache;
    auto it = cache.find(i);
    if (it == cache.end()) it = cache.emplace(i, KernelTable(hard_cases[i])).first;
    return it->second;
}
std::string hard_label(int i) {
    const LayerParameters& p = hard_cases[i];
    return "eps=" + std::to_string(p.eps).substr(0, 4) + " mu=" + std::to_string(p.mu).substr(0, 4) +
           " kl=" + std::to_string(static_cast<int>(p.kl));
}
void BM_HardRegionFlatSolve(benchmark::State& state) {
    const int i = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
    const KernelTable& k = hard_kernel(i);
    const FlatPunchOptions o{.n = n, .variant = Variant::spectral, .error_estimate = false};
    FlatPunchSolution s = solve_flat_punch(k, o);
    for (auto _ : state) benchmark::DoNotOptimize(s = solve_flat_punch(k, o));
    const FlatPunchSolution r =
        solve_flat_punch(k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .nodes = Nodes::chebyshev});
    state.counters["error"] = std::max(std::fabs(s.P_per_g / r.P_per_g - 1), std::fabs(s.e_over_a - r.e_over_a));
    state.SetLabel(hard_label(i));
}
BENCHMARK(BM_HardRegionFlatSolve)->ArgsProduct({{0, 1, 2, 3, 4}, {256}})->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", min_of);
void BM_HardRegionParabolicSolve(benchmark::State& state) {
    const int i = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
    const KernelTable& k = hard_kernel(i);
    const ParabolicPunchOptions o{.n = n, .variant = Variant::spectral, .error_estimate = false};
    ParabolicPunchSolution s = solve_parabolic_punch(k, o);
    for (auto _ : state) benchmark::DoNotOptimize(s = solve_parabolic_punch(k, o));
    const ParabolicPunchSolution r = solve_parabolic_punch(
        k, {.n = 2048, .variant = Variant::spectral, .error_estimate = false, .nodes = Nodes::chebyshev});
    const double v = 1e-3 * r.a;
    state.counters["error"] = std::max({std::fabs(s.a / r.a - 1), std::fabs(s.g / r.g - 1),
                                        std::fabs(s.gamma - r.gamma) / std::max(std::fabs(r.gamma), v),
                                        std::fabs(s.e - r.e) / std::max(std::fabs(r.e), v)});
    state.counters["error_g"] = std::fabs(s.g / r.g - 1);
    state.SetLabel(hard_label(i));
}
BENCHMARK(BM_HardRegionParabolicSolve)->ArgsProduct({{0, 1, 2, 3, 4}, {128, 256}})->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", min_of);

// A thin incompressible layer's flat-punch matrix at N = 256, in double (flat_punch_matrix) and in long double
// (extended_flat_punch_matrix, which the solver takes there since rounds 23 and 24: 12 digits where double keeps ~10),
// and the whole solve (no estimate; set-ups cached). Arg 0: 0 elastic, 1 one viscous term (mu = 10, kl = 100); arg 1:
// 0 double matrix, 1 long double matrix, 2 solve (accuracy: test FlatPunch.ThinLayerInLongDoubleKeepsTwelveDigits).
// Run: OMP_NUM_THREADS=1 ./build/bench/bench_assembly --benchmark_filter=ThinLayerFlat --benchmark_repetitions=5
void BM_ThinLayerFlat(benchmark::State& state) {
    static const KernelTable elastic({1.0, 0.0101, 1.0, 0.0}), viscous({1.0, 0.0101, 10.0, 100.0});
    const KernelTable& k = state.range(0) ? viscous : elastic;
    const int what = static_cast<int>(state.range(1)), n = 256;
    const FlatPunchOptions o{.n = n, .variant = Variant::spectral, .error_estimate = false};
    if (!flat_matrix_is_extended(k.parameters(), 1.0, Variant::spectral, n))
        return state.SkipWithError("no long double assembly in this build (fftw3l, or long double as wide as double)");
    benchmark::DoNotOptimize(extended_flat_punch_matrix(k, n));  // tables built
    for (auto _ : state) {
        if (what == 0) benchmark::DoNotOptimize(flat_punch_matrix(k, n, Variant::spectral));
        if (what == 1) benchmark::DoNotOptimize(extended_flat_punch_matrix(k, n));
        if (what == 2) benchmark::DoNotOptimize(solve_flat_punch(k, o));
    }
    state.SetLabel(std::string(state.range(0) ? "mu=10 kl=100" : "elastic") + (what == 0 ? " double matrix" : what == 1 ? " long double matrix" : " solve"));
}
BENCHMARK(BM_ThinLayerFlat)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->ComputeStatistics("min", min_of);

// The same for the parabolic punch (round 25, extended_parabolic_system.hpp): at N = 256 the double system matrix
// (parabolic_system_matrix), the long double one from its cached transform (a block of it plus the log part), the
// long double set-up (the transform of a layer not yet cached: eps moved by one ulp per iteration, so each builds its
// tables, W's included), and the whole solve with g (no estimate; set-ups cached). Arg 0: 0 elastic, 1 mu = 10, kl =
// 100; arg 1: 0 double matrix, 1 long double matrix, 2 long double set-up, 3 solve (accuracy: test
// ParabolicPunch.ThinLayerInLongDoubleKeepsTwelveDigits).
// Run: OMP_NUM_THREADS=1 ./build/bench/bench_assembly --benchmark_filter=ThinLayerParabolic --benchmark_repetitions=5
void BM_ThinLayerParabolic(benchmark::State& state) {
    const LayerParameters p = state.range(0) ? LayerParameters{1.0, 0.0101, 10.0, 100.0} : LayerParameters{1.0, 0.0101, 1.0, 0.0};
    const KernelTable k(p);
    const int what = static_cast<int>(state.range(1)), n = 256;
    if (!parabolic_system_is_extended(p, Variant::spectral, n))
        return state.SkipWithError("no long double assembly in this build (fftw3l, or long double as wide as double)");
    benchmark::DoNotOptimize(extended_parabolic_system_matrix(k, n));  // tables and transform built
    static double moved_eps[2] = {p.eps, p.eps};  // on across repetitions: each set-up is a new layer's
    for (auto _ : state) {
        if (what == 0) benchmark::DoNotOptimize(parabolic_system_matrix(k, n, Variant::spectral));
        if (what == 1) benchmark::DoNotOptimize(extended_parabolic_system_matrix(k, n));
        if (what == 2) {
            LayerParameters moved = p;
            moved.eps = moved_eps[state.range(0)] = std::nextafter(moved_eps[state.range(0)], 1.0);
            benchmark::DoNotOptimize(extended_parabolic_system_matrix(KernelTable(moved), n));
        }
        if (what == 3) benchmark::DoNotOptimize(solve_parabolic_punch(k, {.n = n, .error_estimate = false}));
    }
    const char* label[] = {" double matrix", " long double matrix", " long double set-up", " solve"};
    state.SetLabel(std::string(state.range(0) ? "mu=10 kl=100" : "elastic") + label[what]);
}
BENCHMARK(BM_ThinLayerParabolic)->ArgsProduct({{0, 1}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond)->ComputeStatistics("min", min_of);

// One DCT-II of a fine grid's length (the windowed rows take one REDFT01 per row, the upsampled interpolation two
// transforms per column): detail::Dct (one real FFT and Makhoul's permutation) against FFTW's own REDFT10 r2r plan,
// both FFTW_ESTIMATE. Arg 1: detail::Dct.
void BM_Redft10(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    std::vector<double> x(n), y(n);
    for (int j = 0; j < n; ++j) x[j] = std::sin(0.37 * j);
    if (state.range(1)) {
        const detail::Dct t(n, FFTW_REDFT10, x.data(), y.data());
        for (auto _ : state) t.execute(), benchmark::DoNotOptimize(y.data());
    } else {
        const FftwPlan t([&] { return fftw_plan_r2r_1d(n, x.data(), y.data(), FFTW_REDFT10, FFTW_ESTIMATE); });
        for (auto _ : state) t.execute(), benchmark::DoNotOptimize(y.data());
    }
    state.SetLabel(state.range(1) ? "detail::Dct" : "FFTW r2r");
}
BENCHMARK(BM_Redft10)->ArgsProduct({{4096, 8192, 16384, 32768}, {0, 1}})->Unit(benchmark::kMicrosecond);

// Filling a fresh 1024 x 1024 matrix with glibc's default large-block policy (128 KiB threshold:
// mmap per block, fresh pages each time) against reuse_large_allocations() (memory.hpp).
void BM_FreshMatrixFill(benchmark::State& state) {
    reuse_large_allocations(state.range(0) ? std::size_t(1) << 30 : std::size_t(128) << 10);
    for (auto _ : state) {
        Eigen::MatrixXd A(1024, 1024);
        A.setConstant(1.0);
        benchmark::DoNotOptimize(A.data());
    }
    reuse_large_allocations();  // as for every other benchmark here
    state.SetLabel(state.range(0) ? "reused pages" : "fresh pages");
}
BENCHMARK(BM_FreshMatrixFill)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The factorization the solvers use (solvers/src/dense_lu.hpp: LAPACK from DenseLU::lapack_min_n when
// OpenBLAS was found, else Eigen), beside plain Eigen on the same matrix. Counter gflops: (2/3) n^3 / time.
// Ratios in one run: --benchmark_filter='DenseLU|EigenPartialPivLU' --benchmark_repetitions=5
// --benchmark_enable_random_interleaving=true (README "Performance").
double lu_flops(int n) { return 2.0 / 3.0 * n * static_cast<double>(n) * n; }
void BM_DenseLU(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXd A = flat_punch_matrix(kernel(), n, Variant::spectral);
    bool lapack = false;
    for (auto _ : state) {
        const detail::DenseLU lu(A);
        lapack = lu.used_lapack();
        benchmark::DoNotOptimize(lu.matrixLU().data());
    }
    state.counters["gflops"] = benchmark::Counter(lu_flops(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(lapack ? "LAPACK" : "Eigen");
}
BENCHMARK(BM_DenseLU)->RangeMultiplier(2)->Range(16, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);

void BM_EigenPartialPivLU(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Eigen::MatrixXd A = flat_punch_matrix(kernel(), n, Variant::spectral);
    for (auto _ : state) {
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
        benchmark::DoNotOptimize(lu.matrixLU().data());
    }
    state.counters["gflops"] = benchmark::Counter(lu_flops(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EigenPartialPivLU)->RangeMultiplier(2)->Range(16, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);

// End-to-end solves: error of the outputs against the spectral solution at N = 256.
template <bool Flat>
void BM_Solve(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const Variant v = state.range(1) ? Variant::paper : Variant::spectral;
    static const FlatPunchSolution fr = solve_flat_punch(kernel(), {256, Variant::spectral, false});
    static const ParabolicPunchSolution pr = solve_parabolic_punch(kernel(), {256, Variant::spectral, false, true});
    double err = 0;
    for (auto _ : state) {
        if constexpr (Flat) {
            const FlatPunchSolution s = solve_flat_punch(kernel(), {n, v, false});
            err = std::max(std::fabs(s.P_per_g / fr.P_per_g - 1), std::fabs(s.e_over_a - fr.e_over_a));
        } else {
            const ParabolicPunchSolution s = solve_parabolic_punch(kernel(), {n, v, false, true});
            err = std::max({std::fabs(s.a / pr.a - 1), std::fabs(s.gamma / pr.gamma - 1), std::fabs(s.e / pr.e - 1),
                            std::fabs(s.g / pr.g - 1)});
        }
    }
    state.counters["error"] = err;
    state.SetLabel(v == Variant::paper ? "paper" : "spectral");
}
BENCHMARK(BM_Solve<true>)->ArgsProduct({{16, 32, 64, 128, 256, 512, 1024, 2048}, {0, 1}})->Unit(benchmark::kMillisecond)
    ->Name("BM_SolveFlat");
BENCHMARK(BM_Solve<false>)->ArgsProduct({{16, 32, 64, 128, 256, 512, 1024, 2048}, {0, 1}})->Unit(benchmark::kMillisecond)
    ->Name("BM_SolveParabolic");
}  // namespace

PUNCHKIT_BENCHMARK_MAIN()
