#include "spectral/bases/centrosymmetric_matrix.hpp"

#include <stdexcept>
#include <vector>

namespace punchkit {

CentrosymmetricMatrix::CentrosymmetricMatrix(const Eigen::MatrixXd& P, Eigen::Index n)
    : even((P.rows() + 1) / 2, (n + 1) / 2), odd(P.rows() / 2, n / 2), rows_(P.rows()), cols_(n) {
    if (P.cols() < even.cols()) throw std::invalid_argument("CentrosymmetricMatrix: fewer than ceil(n/2) columns");
    const Eigen::Index a = rows_, half = a / 2;
    for (Eigen::Index j = 0; j < even.cols(); ++j) {
        for (Eigen::Index q = 0; q < half; ++q) {
            even(q, j) = 0.5 * (P(q, j) + P(a - 1 - q, j));
            if (j < odd.cols()) odd(q, j) = 0.5 * (P(q, j) - P(a - 1 - q, j));
        }
        if (a % 2) even(half, j) = P(half, j);
    }
}

Eigen::MatrixXd CentrosymmetricMatrix::unfolded() const {
    Eigen::MatrixXd P(rows_, cols_);
    const Eigen::Index a = rows_, half = a / 2;
    for (Eigen::Index j = 0; j < even.cols(); ++j) {
        for (Eigen::Index q = 0; q < half; ++q) {
            const double o = j < odd.cols() ? odd(q, j) : 0.0;
            P(q, j) = even(q, j) + o, P(a - 1 - q, j) = even(q, j) - o;
        }
        if (a % 2) P(half, j) = even(half, j);
    }
    for (Eigen::Index j = even.cols(); j < cols_; ++j) P.col(j) = P.col(cols_ - 1 - j).reverse();
    return P;
}

void product_transposed(double alpha, detail::ConstBlock X, const CentrosymmetricMatrix& P,
                        Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out, bool use_blas) {
    const Eigen::Index a = P.rows(), n = P.cols(), r = X.cols(), half = a / 2;
    if (X.rows() != a || out.rows() != r || out.cols() != n)
        throw std::invalid_argument("product_transposed (centrosymmetric): operand sizes do not match");
    // s_+ and s_- of every column of X, then e and o, in buffers per thread that only grow (a resize per call would
    // take fresh pages whenever the block's size changed)
    thread_local std::vector<double> buffer;
    const Eigen::Index sizes[4] = {P.even.rows() * r, half * r, r * P.even.cols(), r * P.odd.cols()};
    if (buffer.size() < static_cast<std::size_t>(sizes[0] + sizes[1] + sizes[2] + sizes[3]))
        buffer.resize(static_cast<std::size_t>(sizes[0] + sizes[1] + sizes[2] + sizes[3]));
    double* at = buffer.data();
    Eigen::Map<Eigen::MatrixXd> plus(at, P.even.rows(), r), minus(at + sizes[0], half, r),
        e(at + sizes[0] + sizes[1], r, P.even.cols()), o(at + sizes[0] + sizes[1] + sizes[2], r, P.odd.cols());
    for (Eigen::Index k = 0; k < r; ++k) {
        for (Eigen::Index q = 0; q < half; ++q)
            plus(q, k) = X(q, k) + X(a - 1 - q, k), minus(q, k) = X(q, k) - X(a - 1 - q, k);
        if (a % 2) plus(half, k) = X(half, k);
    }
    detail::product_transposed(alpha, plus, P.even, e, use_blas);
    if (half > 0)
        detail::product_transposed(alpha, minus, P.odd, o, use_blas);
    else
        o.setZero();  // a = 1: no odd part
    for (Eigen::Index j = 0; j < P.odd.cols(); ++j) {
        out.col(j) = e.col(j) + o.col(j);
        out.col(n - 1 - j) = e.col(j) - o.col(j);
    }
    if (n % 2) out.col(n / 2) = e.col(n / 2);
}

}  // namespace punchkit
