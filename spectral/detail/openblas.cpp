#include "spectral/detail/openblas.hpp"

#include <omp.h>

#include <limits>
#include <optional>
#include <stdexcept>

#ifdef PUNCHKIT_LAPACK_LIBRARY_PATH
#include <dlfcn.h>
#endif

namespace punchkit::detail {

const OpenBlas* openblas() {
#ifdef PUNCHKIT_LAPACK_LIBRARY_PATH
    static const std::optional<OpenBlas> l = []() -> std::optional<OpenBlas> {
        void* h = dlopen(PUNCHKIT_LAPACK_LIBRARY_PATH, RTLD_NOW | RTLD_LOCAL);
        if (!h) return std::nullopt;
        OpenBlas f;
        f.gemm = reinterpret_cast<decltype(f.gemm)>(dlsym(h, "dgemm_"));
        f.get_threads = reinterpret_cast<decltype(f.get_threads)>(dlsym(h, "openblas_get_num_threads"));
        f.set_threads = reinterpret_cast<decltype(f.set_threads)>(dlsym(h, "openblas_set_num_threads"));
        f.getrf = reinterpret_cast<decltype(f.getrf)>(dlsym(h, "dgetrf_"));
        f.getrs = reinterpret_cast<decltype(f.getrs)>(dlsym(h, "dgetrs_"));
        f.gecon = reinterpret_cast<decltype(f.gecon)>(dlsym(h, "dgecon_"));
        f.gels = reinterpret_cast<decltype(f.gels)>(dlsym(h, "dgels_"));
        if (!f.gemm || !f.getrf || !f.getrs || !f.gecon) return std::nullopt;  // the handle stays open: harmless
        return f;
    }();
    return l ? &*l : nullptr;
#else
    return nullptr;
#endif
}

OneOpenMPThread::OneOpenMPThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
OneOpenMPThread::~OneOpenMPThread() { omp_set_num_threads(saved_); }

void product_transposed(double alpha, ConstBlock a, ConstBlock b, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out,
                        bool use_blas, bool accumulate) {
    if (a.rows() != b.rows() || out.rows() != a.cols() || out.cols() != b.cols())
        throw std::invalid_argument("product_transposed: operand sizes do not match");
    const OpenBlas* blas = use_blas ? openblas() : nullptr;
    constexpr Eigen::Index int_max = std::numeric_limits<int>::max();
    if (!blas || a.rows() > int_max || b.cols() > int_max || a.outerStride() > int_max || b.outerStride() > int_max ||
        out.outerStride() > int_max) {
        if (accumulate)
            out.noalias() += alpha * a.transpose().lazyProduct(b);
        else
            out.noalias() = alpha * a.transpose().lazyProduct(b);
        return;
    }
    const int m = static_cast<int>(a.cols()), n = static_cast<int>(b.cols()), k = static_cast<int>(a.rows());
    const int lda = static_cast<int>(a.outerStride()), ldb = static_cast<int>(b.outerStride()),
              ldc = static_cast<int>(out.outerStride());
    const double beta = accumulate ? 1.0 : 0.0;
    auto gemm = [&] { blas->gemm("T", "N", &m, &n, &k, &alpha, a.data(), &lda, b.data(), &ldb, &beta, out.data(), &ldc, 1, 1); };
    if (omp_in_parallel()) return gemm();  // OpenBLAS's OpenMP build runs serially inside a parallel region
    // Outside, on one thread too (OpenBLAS follows the caller's OpenMP count; its own count stays as it was: checked
    // with openblas_get_num_threads after such a call, test ProcessState.FineGridProductsLeaveTheThreadCountsAsFound).
    const OneOpenMPThread one;
    gemm();
}

}  // namespace punchkit::detail
