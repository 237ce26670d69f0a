// Issue 18 item 7: GMRES preconditioned by the exact log operator against the dense LU the solvers use,
// for the parabolic system (4.14) A phi = r, A = I - M (rows 1..n), M = (kl/mu) E' a E + H/pi (spectral,
// mu >= 1). The preconditioner is the exact banded log part P = I - (kl/mu) (E' a E) (rows 1..n), factored
// sparsely once per solve; the matrix-vector products are dense (the smooth remainder H has no structure an
// FFT could use at these sizes without re-deriving the assembly). Both benchmarks take the assembled A
// (assembly excluded: it is the same for both). Counters: iterations, rel_residual, error (max |phi_gmres -
// phi_lu| / max |phi_lu|). Run: ./build/bench/bench_iterative --benchmark_repetitions=3
// --benchmark_enable_random_interleaving=true
#include "bench_main.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "punchkit/kernel.hpp"
#include "solvers/src/dense_lu.hpp"
#include "solvers/src/gmres.hpp"
#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/assembly/parabolic_system.hpp"

using namespace punchkit;
using namespace punchkit::bench;

namespace {
struct System {
    Eigen::MatrixXd A;                       // I - M.bottomRows(n)
    Eigen::SparseMatrix<double> P;           // I - (kl/mu) (E' a E).bottomRows(n): the exact log operator
    Eigen::VectorXd rhs;
};
const System& parabolic(int n) {
    static std::map<int, System> cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    System s;
    const Eigen::MatrixXd M = parabolic_system_matrix(kernel(), n, Variant::spectral);
    s.A = Eigen::MatrixXd::Identity(n, n) - M.bottomRows(n);
    const int pad = 40, mid = n + pad;
    const double z = 1.0 / paper.mu, k = paper.kl / paper.mu;
    const Eigen::SparseMatrix<double> E = sine_exponential_multiplier_sparse(mid, n, z);
    const Eigen::SparseMatrix<double> a = log_coefficient_matrix_sparse(mid + 1, mid, 1.0);
    const Eigen::SparseMatrix<double> Ep = cosine_exponential_multiplier_sparse(n + 1, mid + 1, z);
    const Eigen::SparseMatrix<double> L = Ep * (a * E);
    Eigen::SparseMatrix<double> I(n, n);
    I.setIdentity();
    s.P = I - k * Eigen::SparseMatrix<double>(L.bottomRows(n));
    s.P.makeCompressed();
    s.rhs = Eigen::VectorXd::Zero(n);
    s.rhs(0) = std::sqrt(M_PI / 2.0);
    return cache.emplace(n, std::move(s)).first->second;
}

void BM_ParabolicDenseLU(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const System& s = parabolic(n);
    Eigen::VectorXd phi;
    for (auto _ : state) {
        const detail::DenseLU lu(s.A);
        phi = lu.solve(s.rhs);
        benchmark::DoNotOptimize(phi.data());
    }
    state.counters["rel_residual"] = (s.A * phi - s.rhs).norm() / s.rhs.norm();
}

// The counters of a GMRES solve against the dense LU of the same system (or an error when it did not converge).
void report_gmres(benchmark::State& state, const std::optional<detail::GmresResult>& r, const Eigen::MatrixXd& A,
                  const Eigen::VectorXd& rhs) {
    if (!r) {
        state.SkipWithError("GMRES did not converge");
        return;
    }
    const Eigen::VectorXd ref = detail::DenseLU(A).solve(rhs);
    state.counters["iterations"] = r->iterations;
    state.counters["rel_residual"] = r->relative_residual;
    state.counters["error"] = (r->x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

void BM_ParabolicGMRES(benchmark::State& state) {  // the solver's own (solvers/src/gmres.hpp, its defaults)
    const int n = static_cast<int>(state.range(0));
    const System& s = parabolic(n);
    std::optional<detail::GmresResult> r;
    for (auto _ : state) {
        r = detail::preconditioned_gmres(s.A, s.rhs, s.P);
        benchmark::DoNotOptimize(r);
    }
    report_gmres(state, r, s.A, s.rhs);
}
// The flat punch's collocation system on Chebyshev nodes (3.7), A Phi = n 1 (g = 1), A = L + regular part with L the
// exact log operator (3.5) of the nodes: GMRES preconditioned by L^-1 (n-only, a cached set-up: its dense inverse,
// outside the timing) against the LU the solver uses. The solver also reports the LU's condition estimate.
struct FlatSystem {
    Eigen::MatrixXd A, L_inverse;
    Eigen::VectorXd rhs;
};
const FlatSystem& flat(int n) {
    static std::map<int, FlatSystem> cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    FlatSystem s{flat_punch_matrix(kernel(), n, Variant::spectral), log_operator_matrix(n).inverse(),
                 Eigen::VectorXd::Constant(n, static_cast<double>(n))};
    return cache.emplace(n, std::move(s)).first->second;
}
void BM_FlatDenseLU(benchmark::State& state) {
    const FlatSystem& s = flat(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const detail::DenseLU lu(s.A);
        benchmark::DoNotOptimize(lu.solve(s.rhs).data());
    }
}
void BM_FlatGMRES(benchmark::State& state) {
    const FlatSystem& s = flat(static_cast<int>(state.range(0)));
    const detail::Preconditioner p = [&s](const Eigen::VectorXd& r) -> Eigen::VectorXd { return s.L_inverse * r; };
    std::optional<detail::GmresResult> r;
    for (auto _ : state) {
        r = detail::preconditioned_gmres(s.A, s.rhs, p, 1e-14, 200);
        benchmark::DoNotOptimize(r);
    }
    report_gmres(state, r, s.A, s.rhs);
}
BENCHMARK(BM_FlatDenseLU)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_FlatGMRES)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);

BENCHMARK(BM_ParabolicDenseLU)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);
BENCHMARK(BM_ParabolicGMRES)->RangeMultiplier(2)->Range(64, 2048)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);
}  // namespace

PUNCHKIT_BENCHMARK_MAIN()
