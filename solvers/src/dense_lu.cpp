#include "solvers/src/dense_lu.hpp"
#include "spectral/detail/openblas.hpp"

#include <Eigen/LU>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace punchkit::detail {

struct DenseLU::Impl {
    const OpenBlas* lapack = nullptr;
    // LAPACK
    Eigen::MatrixXd lu;
    std::vector<int> pivots;  // 1-based row interchanges
    double l1_norm = 0.0;     // ||A||_1 before factorization (as Eigen computes it)
    int info = 0;             // > 0: U(info, info) is exactly zero
    // Eigen
    Eigen::PartialPivLU<Eigen::MatrixXd> eigen;
};

bool DenseLU::lapack_available() { return openblas() != nullptr; }

DenseLU::DenseLU(Eigen::MatrixXd a) {
    if (a.rows() != a.cols()) throw std::invalid_argument("DenseLU: the matrix is not square");
    if (a.rows() > std::numeric_limits<int>::max()) throw std::length_error("DenseLU: matrix too large");
    auto d = std::make_shared<Impl>();
    if (a.rows() >= lapack_min_n) d->lapack = openblas();
    if (!d->lapack && a.rows() < serial_below_n) {
        const OneOpenMPThread one;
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

ExtendedSolve solve_extended(Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> a,
                             const Eigen::Matrix<long double, Eigen::Dynamic, 1>& b) {
    using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
    if (a.rows() != a.cols() || a.rows() != b.size()) throw std::invalid_argument("solve_extended: sizes do not match");
    std::optional<OneOpenMPThread> one;  // as DenseLU: small systems on the calling thread
    if (a.rows() < DenseLU::serial_below_n) one.emplace();
    const Eigen::PartialPivLU<Eigen::Ref<Matrix>> lu(a);  // in place: no second n x n copy
    ExtendedSolve out{lu.solve(b), {}, static_cast<double>(lu.rcond())};
    out.x = out.x_extended.cast<double>();
    return out;
}

}  // namespace punchkit::detail
