#include "solvers/src/gmres.hpp"

#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

namespace punchkit::detail {
namespace {

// Eigen's preconditioner interface around a sparse LU of P (set before compute()).
class SparseLUPreconditioner {
public:
    using StorageIndex = int;
    template <class Mat>
    SparseLUPreconditioner& analyzePattern(const Mat&) { return *this; }
    template <class Mat>
    SparseLUPreconditioner& factorize(const Mat&) { return *this; }
    template <class Mat>
    SparseLUPreconditioner& compute(const Mat&) { return *this; }
    bool set(const Eigen::SparseMatrix<double>& P) {
        lu_.compute(P);
        return lu_.info() == Eigen::Success;
    }
    template <class Rhs>
    Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& b) const { return lu_.solve(b); }
    Eigen::ComputationInfo info() const { return Eigen::Success; }

private:
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
};

}  // namespace

std::optional<GmresResult> preconditioned_gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                const Eigen::SparseMatrix<double>& P, double tolerance,
                                                int max_iterations) {
    Eigen::GMRES<Eigen::MatrixXd, SparseLUPreconditioner> gmres;
    if (!gmres.preconditioner().set(P)) return std::nullopt;
    gmres.setTolerance(tolerance);
    gmres.set_restart(max_iterations);  // no restart within the budget
    gmres.setMaxIterations(max_iterations);
    gmres.compute(A);
    GmresResult r;
    r.x = gmres.solve(b);
    r.iterations = static_cast<int>(gmres.iterations());
    if (!r.x.allFinite()) return std::nullopt;
    r.relative_residual = (A * r.x - b).norm() / b.norm();
    if (!(r.relative_residual <= tolerance)) return std::nullopt;
    return r;
}

}  // namespace punchkit::detail
