// punchkit leaves process-wide state to the host (issue 16): GSL's error handler and FFTW's planner lock.
// A separate program: it installs its own GSL handler first, as a host would, before any punchkit call.
#include <gtest/gtest.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_expint.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <mutex>
#include <thread>
#include <vector>

#include "punchkit/flat_punch.hpp"
#include "punchkit/memory.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/threading.hpp"
#include "solvers/src/least_squares.hpp"
#include "spectral/detail/openblas.hpp"
#include "spectral/kernel/closed_forms.hpp"

#include <omp.h>

using namespace punchkit;

namespace {
std::atomic<int> host_handler_calls{0};
void host_handler(const char*, const char*, int, int) { ++host_handler_calls; }

std::mutex host_mutex;
std::atomic<int> host_locks{0};
void host_lock(void*) { host_mutex.lock(), ++host_locks; }
void host_unlock(void*) { host_mutex.unlock(); }
}  // namespace

TEST(ProcessState, GslErrorsOutsidePunchkitStillReachTheHostsHandler) {
    gsl_set_error_handler(&host_handler);
    // Ein(800) = E1(800) + gamma + ln 800: E1 underflows inside punchkit (GSL_EUNDRFLW, checked there).
    const double v = ein(800.0);
    EXPECT_NEAR(v, euler_gamma + std::log(800.0), 1e-13);
    EXPECT_EQ(host_handler_calls.load(), 0) << "punchkit's own GSL error reached the host's handler";
    gsl_sf_result r;
    EXPECT_EQ(gsl_sf_expint_E1_e(800.0, &r), GSL_EUNDRFLW);  // the host's own call
    EXPECT_EQ(host_handler_calls.load(), 1) << "the host's GSL error did not reach its handler";
    // From several threads at once: punchkit's calls stay quiet, the host's are all reported.
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([] {
            for (int i = 0; i < 200; ++i) (void)ein(800.0 + i);
        });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(host_handler_calls.load(), 1);
}

TEST(ProcessState, FftwPlansUseTheHostsPlannerLock) {
    set_fftw_planner_lock(&host_lock, &host_unlock, nullptr);
    const KernelTable k({1.8, 0.5, 2.0, 10.0}, {.w_max = 2.0, .use_cache = false});
    const FlatPunchSolution s = solve_flat_punch(k, {.n = 32});
    EXPECT_GT(s.P_per_g, 0.0);
    EXPECT_GT(host_locks.load(), 0) << "no plan was made under the host's lock";
    set_fftw_planner_lock(nullptr, nullptr, nullptr);
    const int before = host_locks.load();
    (void)solve_flat_punch(k, {.n = 16});
    EXPECT_EQ(host_locks.load(), before) << "the default lock was not restored";
}

TEST(ProcessState, FineGridProductsLeaveTheThreadCountsAsFound) {
    // The sine-mapped fine-grid product runs dgemm on one thread per block of rows (blocks fixed, whatever the threads):
    // the host's OpenMP count and OpenBLAS's own are as before the call, and the product is the product.
    const int k = 4096, r = 32, c = 256;
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(k, 64), b = Eigen::MatrixXd::Random(k, c);
    Eigen::MatrixXd out(r, c);
    omp_set_num_threads(2);
    const detail::OpenBlas* blas = detail::openblas();
    if (blas && blas->set_threads) blas->set_threads(2);
    omp_set_num_threads(2);
    detail::product_transposed(0.5, a.middleCols(16, r), b, out, true);
    EXPECT_EQ(omp_get_max_threads(), 2);
    if (blas && blas->get_threads) {
        EXPECT_EQ(blas->get_threads(), 2);
    }
    const Eigen::MatrixXd expected = 0.5 * a.middleCols(16, r).transpose() * b;
    EXPECT_LT((out - expected).cwiseAbs().maxCoeff(), 1e-11 * expected.cwiseAbs().maxCoeff());
    // blocks of rows (outer strides larger than the rows) accumulated into a block of out, by dgemm and by Eigen
    for (bool use_blas : {true, false}) {
        Eigen::MatrixXd into = Eigen::MatrixXd::Ones(r + 8, c);
        detail::product_transposed(0.25, a.block(100, 16, 700, r), b.middleRows(100, 700), into.middleRows(4, r), use_blas, true);
        const Eigen::MatrixXd sum = 1.0 + (0.25 * a.block(100, 16, 700, r).transpose() * b.middleRows(100, 700)).array();
        EXPECT_LT((into.middleRows(4, r) - sum).cwiseAbs().maxCoeff(), 1e-11 * sum.cwiseAbs().maxCoeff()) << use_blas;
        EXPECT_EQ(into.row(0), Eigen::MatrixXd::Ones(1, c)) << use_blas;  // outside the block: untouched
    }
}

TEST(ProcessState, LeastSquaresSolveIsTheMinimizerAndLeavesTheThreadCount) {
    // x minimizes ||A x - b|| iff the residual is orthogonal to A's columns: A^T (A x - b) = 0 (checked relative to
    // ||A||^2 ||x||, the rounding of the products), by dgels (rows >= least_squares_lapack_min_rows) and by Eigen (fewer
    // rows); the host's OpenMP count as before. A zero column: dgels cannot solve it and says so (NaN).
    omp_set_num_threads(2);
    for (int rows : {383, 100}) {
        const int cols = rows * 4 / 5;
        const Eigen::MatrixXd A = Eigen::MatrixXd::Random(rows, cols);
        const Eigen::VectorXd b = Eigen::VectorXd::Random(rows);
        const Eigen::VectorXd x = detail::least_squares_solve(A, b);
        ASSERT_EQ(x.size(), cols);
        const double scale = A.squaredNorm() * x.norm();
        EXPECT_LT((A.transpose() * (A * x - b)).norm(), 1e-13 * scale) << rows;
        EXPECT_GT((A * x - b).norm(), 0.1 * b.norm()) << rows;  // overdetermined: not an interpolation
        EXPECT_EQ(omp_get_max_threads(), 2);
    }
    if (detail::openblas() && detail::openblas()->gels) {
        Eigen::MatrixXd A = Eigen::MatrixXd::Random(200, 150);
        A.col(7).setZero();
        EXPECT_FALSE(detail::least_squares_solve(A, Eigen::VectorXd::Random(200)).allFinite());
    }
    EXPECT_THROW(detail::least_squares_solve(Eigen::MatrixXd::Random(10, 20), Eigen::VectorXd::Random(10)), std::invalid_argument);
}

TEST(ProcessState, WorkSizedParallelRegionsGiveTheSameBitsOnOneAndTwoThreads) {
    // kl/mu = 1e5: the sine-mapped windowed rows sample the kernel at 12288 (flat, N = 128) and 16384 (derivative rows,
    // N = 256) fine points each, above parallel_min_samples, and the parabolic rows' product (383 x 16384 x 256) is above
    // parallel_min_multiply_adds: with two threads those loops run in parallel (blocks of rows set by the rows), with one not. Two
    // threads first (the shared set-ups are built there). The solutions must agree bit for bit.
    const KernelTable k({1.8, 0.25, 0.1, 1e4});
    const int host_threads = omp_get_max_threads();
    auto solve = [&](int threads) {
        omp_set_num_threads(threads);
        const FlatPunchSolution f = solve_flat_punch(k, {.n = 128, .error_estimate = false});
        const ParabolicPunchSolution p = solve_parabolic_punch(k, {.n = 256, .error_estimate = false});
        return std::vector<double>{f.P_per_g, f.e_over_a, p.a, p.gamma, p.e, p.g};
    };
    const std::vector<double> two = solve(2), one = solve(1);
    omp_set_num_threads(host_threads);
    for (std::size_t i = 0; i < one.size(); ++i) {
        EXPECT_TRUE(std::isfinite(one[i])) << i;
        EXPECT_EQ(std::memcmp(&one[i], &two[i], sizeof(double)), 0) << i << ": " << one[i] << " vs " << two[i];
    }
}

namespace {
// The kernel's transparent-huge-page mode (the bracketed word of /sys/kernel/mm/transparent_hugepage/enabled), "" if
// the kernel has none.
std::string thp_mode() {
    std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    if (!std::getline(f, line)) return "";
    const std::size_t open = line.find('['), close = line.find(']');
    return open == std::string::npos || close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

// The THPeligible field of the mapping (/proc/self/smaps) that holds address a: -1 if not found.
int thp_eligible_at(const void* a) {
    std::ifstream f("/proc/self/smaps");
    const auto x = reinterpret_cast<std::uintptr_t>(a);
    bool inside = false;
    for (std::string line; std::getline(f, line);) {
        unsigned long lo = 0, hi = 0;
        if (std::sscanf(line.c_str(), "%lx-%lx ", &lo, &hi) == 2 && line.find(':') > line.find(' '))  // a mapping's header
            inside = x >= lo && x < hi;
        if (inside && line.rfind("THPeligible:", 0) == 0) return std::atoi(line.c_str() + 12);
    }
    return -1;
}
}  // namespace

// advise_huge_page_heap marks the heap's top for huge pages, so a later large block (served from there by
// reuse_large_allocations) lies in a THP-eligible mapping where the kernel's THP mode is `madvise`, and did not before
// the advice (the negative control). Independent check: the kernel's own smaps. Elsewhere nothing observable changes:
// mode `always` makes every mapping eligible, `never` or per-process THP disabling none, kernels before 5.0 have no
// THPeligible field; the test then skips, saying why.
TEST(ProcessState, HugePageHeapAdviceMakesLaterLargeBlocksHugePageEligible) {
    ASSERT_TRUE(reuse_large_allocations());
    const std::string mode = thp_mode();
    constexpr std::size_t mib = std::size_t(1) << 20;
    const std::vector<char> control(32 * mib);  // from the heap before the advice, and kept: no hole for the next block
    const int before = thp_eligible_at(control.data() + 8 * mib);
    if (mode != "madvise" || before != 0)
        GTEST_SKIP() << "THP mode '" << mode << "', THPeligible before the advice " << before << ": nothing to observe";
    ASSERT_TRUE(advise_huge_page_heap(64 * mib));
    const std::vector<char> block(32 * mib);  // from the advised top
    EXPECT_EQ(thp_eligible_at(block.data() + 8 * mib), 1);  // past the advised range's first 2 MiB boundary
    EXPECT_EQ(thp_eligible_at(control.data() + 8 * mib), 0);  // the advice is the range's only
}
