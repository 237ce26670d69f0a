#include "solvers/src/gmres.hpp"

#include <Eigen/SparseLU>
#include <unsupported/Eigen/IterativeSolvers>

namespace punchkit::detail {
namespace {

// Eigen's preconditioner interface around a function z = M^-1 r (set before compute()).
class FunctionPreconditioner {
public:
    using StorageIndex = int;
    template <class Mat>
    FunctionPreconditioner& analyzePattern(const Mat&) { return *this; }
    template <class Mat>
    FunctionPreconditioner& factorize(const Mat&) { return *this; }
    template <class Mat>
    FunctionPreconditioner& compute(const Mat&) { return *this; }
    void set(const Preconditioner* f) { f_ = f; }
    template <class Rhs>
    Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& b) const { return (*f_)(Eigen::VectorXd(b)); }
    Eigen::ComputationInfo info() const { return Eigen::Success; }

private:
    const Preconditioner* f_ = nullptr;
};

}  // namespace

std::optional<GmresResult> preconditioned_gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                const Preconditioner& preconditioner, double tolerance,
                                                int max_iterations) {
    Eigen::GMRES<Eigen::MatrixXd, FunctionPreconditioner> gmres;
    gmres.preconditioner().set(&preconditioner);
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

std::optional<GmresResult> preconditioned_gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                const Eigen::SparseMatrix<double>& P, double tolerance,
                                                int max_iterations) {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(P);
    if (lu.info() != Eigen::Success) return std::nullopt;
    const Preconditioner f = [&lu](const Eigen::VectorXd& r) -> Eigen::VectorXd { return lu.solve(r); };
    return preconditioned_gmres(A, b, f, tolerance, max_iterations);
}

}  // namespace punchkit::detail
