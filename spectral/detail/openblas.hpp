#pragma once
// Private: OpenBLAS (BLAS dgemm, LAPACK dgetrf/dgetrs/dgecon/dgels), loaded at run time on first use (dlopen: loading it
// costs ~7 ms of CPU, which a process that only solves small systems, or runs `punchkit kernel`, should not pay).
// Configured by cmake/dense_lu.cmake; without it (or when it cannot be loaded) openblas() is nullptr and the callers
// use Eigen. Fortran symbols: character arguments carry their hidden lengths (gfortran convention).
#include <Eigen/Core>
#include <cstddef>

namespace punchkit::detail {

struct OpenBlas {
    void (*gemm)(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
                 const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
                 const int* ldc, std::size_t transa_len, std::size_t transb_len) = nullptr;
    int (*get_threads)() = nullptr;      // openblas_get_num_threads (optional; for checks)
    void (*set_threads)(int) = nullptr;  // openblas_set_num_threads (optional; for checks)
    void (*getrf)(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info) = nullptr;
    void (*getrs)(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
                  double* b, const int* ldb, int* info, std::size_t trans_len) = nullptr;
    void (*gecon)(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
                  double* work, int* iwork, int* info, std::size_t norm_len) = nullptr;
    void (*gels)(const char* trans, const int* m, const int* n, const int* nrhs, double* a, const int* lda, double* b,
                 const int* ldb, double* work, const int* lwork, int* info, std::size_t trans_len) = nullptr;  // optional
};

/// Loaded once (thread-safe); nullptr when not configured or not loadable.
const OpenBlas* openblas();

/// The calling thread's OpenMP thread count set to 1 for a scope (a per-thread setting; OpenBLAS's OpenMP build
/// follows it), restored on exit.
class OneOpenMPThread {
public:
    OneOpenMPThread();
    ~OneOpenMPThread();
    OneOpenMPThread(const OneOpenMPThread&) = delete;
    OneOpenMPThread& operator=(const OneOpenMPThread&) = delete;

private:
    int saved_;
};

/// out = alpha a^T b (+ out when accumulate) for the k x r block a and the k x c block b (any outer strides: blocks of
/// column-major matrices), into the r x c block out, on the calling thread: by dgemm when use_blas and OpenBLAS is
/// loaded (4x Eigen's lazy product at r = c = 256, k = 4096 without -march, measured), else Eigen. The result depends
/// only on the operands, not on the thread count.
using ConstBlock = Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
void product_transposed(double alpha, ConstBlock a, ConstBlock b, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out,
                        bool use_blas, bool accumulate = false);

}  // namespace punchkit::detail
