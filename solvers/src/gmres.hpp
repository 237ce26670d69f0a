#pragma once
// GMRES for a dense system A x = b preconditioned by a sparse approximation P of A (factored by a sparse LU):
// for the parabolic system (4.14), P = I - k L is its exact banded log part and A - P is compact, so the
// iteration count does not grow with n (bench_iterative: 14 at every N from 64 to 2048).
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <functional>
#include <optional>

namespace punchkit::detail {

struct GmresResult {
    Eigen::VectorXd x;
    int iterations = 0;
    double relative_residual = 0.0;  // ||A x - b|| / ||b||, recomputed
};

// z = M^-1 r for a preconditioner M of A.
using Preconditioner = std::function<Eigen::VectorXd(const Eigen::VectorXd& r)>;

// The solution when GMRES reaches relative_residual <= tolerance within max_iterations, else nullopt (the caller
// then factorizes A): a failure costs at most max_iterations matrix-vector products.
std::optional<GmresResult> preconditioned_gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                const Eigen::SparseMatrix<double>& P, double tolerance = 1e-14,
                                                int max_iterations = 20);
std::optional<GmresResult> preconditioned_gmres(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                                const Preconditioner& preconditioner, double tolerance = 1e-14,
                                                int max_iterations = 20);

}  // namespace punchkit::detail
