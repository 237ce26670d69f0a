#include "solvers/src/dense_lu.hpp"

#include <omp.h>

#include <Eigen/LU>
#include <cstddef>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#ifdef PUNCHKIT_LAPACK_LIBRARY_PATH
#include <dlfcn.h>
#endif

namespace punchkit::detail {

namespace {

// The Fortran LAPACK symbols, resolved from OpenBLAS; character arguments carry their hidden lengths
// (gfortran convention), which the C implementations in OpenBLAS ignore.
struct Lapack {
    void (*getrf)(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info) = nullptr;
    void (*getrs)(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
                  double* b, const int* ldb, int* info, std::size_t trans_len) = nullptr;
    void (*gecon)(const char* norm, const int* n, const double* a, const int* lda, const double* anorm, double* rcond,
                  double* work, int* iwork, int* info, std::size_t norm_len) = nullptr;
};

// Loaded once (thread-safe); nullptr when not configured or not loadable (then Eigen is used).
const Lapack* lapack() {
#ifdef PUNCHKIT_LAPACK_LIBRARY_PATH
    static const std::optional<Lapack> l = []() -> std::optional<Lapack> {
        void* h = dlopen(PUNCHKIT_LAPACK_LIBRARY_PATH, RTLD_NOW | RTLD_LOCAL);
        if (!h) return std::nullopt;
        Lapack f;
        f.getrf = reinterpret_cast<decltype(f.getrf)>(dlsym(h, "dgetrf_"));
        f.getrs = reinterpret_cast<decltype(f.getrs)>(dlsym(h, "dgetrs_"));
        f.gecon = reinterpret_cast<decltype(f.gecon)>(dlsym(h, "dgecon_"));
        if (!f.getrf || !f.getrs || !f.gecon) return std::nullopt;  // the handle stays open: harmless
        return f;
    }();
    return l ? &*l : nullptr;
#else
    return nullptr;
#endif
}

}  // namespace

struct DenseLU::Impl {
    const Lapack* lapack = nullptr;
    // LAPACK
    Eigen::MatrixXd lu;
    std::vector<int> pivots;  // 1-based row interchanges
    double l1_norm = 0.0;     // ||A||_1 before factorization (as Eigen computes it)
    int info = 0;             // > 0: U(info, info) is exactly zero
    // Eigen
    Eigen::PartialPivLU<Eigen::MatrixXd> eigen;
};

bool DenseLU::lapack_available() { return lapack() != nullptr; }

DenseLU::DenseLU(Eigen::MatrixXd a) {
    if (a.rows() != a.cols()) throw std::invalid_argument("DenseLU: the matrix is not square");
    if (a.rows() > std::numeric_limits<int>::max()) throw std::length_error("DenseLU: matrix too large");
    auto d = std::make_shared<Impl>();
    if (a.rows() >= lapack_min_n) d->lapack = lapack();
    if (!d->lapack && a.rows() < serial_below_n) {
        struct OneThread {  // the calling thread's OpenMP thread count (a per-thread setting), restored
            int saved = omp_get_max_threads();
            OneThread() { omp_set_num_threads(1); }
            ~OneThread() { omp_set_num_threads(saved); }
        } one;
        d->eigen.compute(a);
    } else if (!d->lapack) {
        d->eigen.compute(a);
    } else {
        d->lu = std::move(a);
        const int n = static_cast<int>(d->lu.rows());
        d->l1_norm = d->lu.cwiseAbs().colwise().sum().maxCoeff();
        d->pivots.resize(static_cast<std::size_t>(n));
        d->lapack->getrf(&n, &n, d->lu.data(), &n, d->pivots.data(), &d->info);
    }
    impl_ = std::move(d);
}

bool DenseLU::used_lapack() const { return impl_->lapack != nullptr; }

const Eigen::MatrixXd& DenseLU::matrixLU() const { return impl_->lapack ? impl_->lu : impl_->eigen.matrixLU(); }

Eigen::VectorXd DenseLU::solve(const Eigen::VectorXd& b) const {
    const Impl& d = *impl_;
    if (!d.lapack) {
        if (b.size() != d.eigen.rows()) throw std::invalid_argument("DenseLU: right-hand side of the wrong size");
        return d.eigen.solve(b);
    }
    const int n = static_cast<int>(d.lu.rows()), one = 1;
    if (b.size() != n) throw std::invalid_argument("DenseLU: right-hand side of the wrong size");
    Eigen::VectorXd x = b;
    int info = 0;
    // With an exactly zero pivot dgetrs divides by it: inf/nan, as Eigen's solve gives.
    d.lapack->getrs("N", &n, &one, d.lu.data(), &n, d.pivots.data(), x.data(), &n, &info, 1);
    return x;
}

double DenseLU::rcond() const {
    const Impl& d = *impl_;
    if (!d.lapack) return d.eigen.rcond();
    const int n = static_cast<int>(d.lu.rows());
    if (d.info > 0 || d.l1_norm == 0.0) return 0.0;
    std::vector<double> work(4 * static_cast<std::size_t>(n));
    std::vector<int> iwork(static_cast<std::size_t>(n));
    double r = 0.0;
    int info = 0;
    d.lapack->gecon("1", &n, d.lu.data(), &n, &d.l1_norm, &r, work.data(), iwork.data(), &info, 1);
    return r;
}

}  // namespace punchkit::detail
