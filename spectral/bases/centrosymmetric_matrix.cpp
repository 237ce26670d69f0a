#include "spectral/bases/centrosymmetric_matrix.hpp"

#include <stdexcept>
#include <vector>

#include "spectral/detail/huge_pages.hpp"
#include "spectral/detail/openblas.hpp"

namespace punchkit {

CentrosymmetricMatrix::CentrosymmetricMatrix(const Eigen::MatrixXd& P, Eigen::Index n)
    : even((P.rows() + 1) / 2, (n + 1) / 2), odd(P.rows() / 2, n / 2), rows_(P.rows()), cols_(n) {
    if (P.cols() < even.cols()) throw std::invalid_argument("CentrosymmetricMatrix: fewer than ceil(n/2) columns");
    detail::advise_huge_pages(even.data(), even.size());  // cached, written once (huge_pages.hpp)
    detail::advise_huge_pages(odd.data(), odd.size());
    const Eigen::Index a = rows_, half = a / 2;
    for (Eigen::Index j = 0; j < even.cols(); ++j) {
        for (Eigen::Index q = 0; q < half; ++q) {
            even(q, j) = 0.5 * (P(q, j) + P(a - 1 - q, j));
            if (j < odd.cols()) odd(half - 1 - q, j) = 0.5 * (P(q, j) - P(a - 1 - q, j));
        }
        if (a % 2) even(half, j) = P(half, j);
    }
}

Eigen::MatrixXd CentrosymmetricMatrix::unfolded() const {
    Eigen::MatrixXd P(rows_, cols_);
    const Eigen::Index a = rows_, half = a / 2;
    for (Eigen::Index j = 0; j < even.cols(); ++j) {
        for (Eigen::Index q = 0; q < half; ++q) {
            const double o = j < odd.cols() ? odd(half - 1 - q, j) : 0.0;
            P(q, j) = even(q, j) + o, P(a - 1 - q, j) = even(q, j) - o;
        }
        if (a % 2) P(half, j) = even(half, j);
    }
    for (Eigen::Index j = even.cols(); j < cols_; ++j) P.col(j) = P.col(cols_ - 1 - j).reverse();
    return P;
}

void product_transposed(double alpha, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> X, const CentrosymmetricMatrix& P,
                        Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out, bool use_blas) {
    const Eigen::Index a = P.rows(), n = P.cols(), r = X.cols(), half = a / 2;
    if (X.rows() != a || out.rows() != r || out.cols() != n)
        throw std::invalid_argument("product_transposed (centrosymmetric): operand sizes do not match");
    for (Eigen::Index k = 0; k < r; ++k)  // in place: s_+ at q, s_- at a-1-q (the odd half's reversed rows)
        for (Eigen::Index q = 0; q < half; ++q) {
            const double x = X(q, k), y = X(a - 1 - q, k);
            X(q, k) = x + y, X(a - 1 - q, k) = x - y;
        }
    // e and o in a buffer per thread that only grows (r x n: small beside X)
    thread_local std::vector<double> buffer;
    const Eigen::Index size_e = r * P.even.cols(), size_o = r * P.odd.cols();
    if (buffer.size() < static_cast<std::size_t>(size_e + size_o)) buffer.resize(static_cast<std::size_t>(size_e + size_o));
    Eigen::Map<Eigen::MatrixXd> e(buffer.data(), r, P.even.cols()), o(buffer.data() + size_e, r, P.odd.cols());
    detail::product_transposed(alpha, X.topRows(P.even.rows()), P.even, e, use_blas);
    if (half > 0)
        detail::product_transposed(alpha, X.bottomRows(half), P.odd, o, use_blas);
    else
        o.setZero();  // a = 1: no odd part
    for (Eigen::Index j = 0; j < P.odd.cols(); ++j) {
        out.col(j) = e.col(j) + o.col(j);
        out.col(n - 1 - j) = e.col(j) - o.col(j);
    }
    if (n % 2) out.col(n / 2) = e.col(n / 2);
}

}  // namespace punchkit
