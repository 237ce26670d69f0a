#include "solvers/src/least_squares.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "spectral/detail/openblas.hpp"

namespace punchkit::detail {

Eigen::VectorXd least_squares_solve(Eigen::MatrixXd A, const Eigen::VectorXd& b) {
    if (A.rows() != b.size()) throw std::invalid_argument("least_squares_solve: right-hand side of the wrong size");
    if (A.rows() < A.cols()) throw std::invalid_argument("least_squares_solve: fewer equations than unknowns");
    const OpenBlas* lapack = A.rows() >= least_squares_lapack_min_rows ? openblas() : nullptr;
    if (!lapack || !lapack->gels || A.rows() > std::numeric_limits<int>::max() / 2)
        return Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(A).solve(b);
    const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols()), one = 1;
    Eigen::VectorXd x = b;
    int info = 0, lwork = -1;
    double size = 0.0;
    lapack->gels("N", &m, &n, &one, A.data(), &m, x.data(), &m, &size, &lwork, &info, 1);  // workspace query
    lwork = std::max(1, static_cast<int>(size));
    std::vector<double> work(static_cast<std::size_t>(lwork));
    {
        const OneOpenMPThread single;  // the result does not depend on the thread count (product_transposed's reason)
        lapack->gels("N", &m, &n, &one, A.data(), &m, x.data(), &m, work.data(), &lwork, &info, 1);
    }
    if (info != 0) return Eigen::VectorXd::Constant(n, std::nan(""));  // info > 0: rank deficient
    return x.head(n);
}

}  // namespace punchkit::detail
