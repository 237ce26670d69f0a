#include "spectral/bases/centrosymmetric_matrix.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "spectral/detail/huge_pages.hpp"
#include "spectral/detail/openblas.hpp"

namespace punchkit {

CentrosymmetricMatrix::CentrosymmetricMatrix(Eigen::Index a, Eigen::Index n)
    : even((a + 1) / 2, (n + 1) / 2), odd(a / 2, n / 2), rows_(a), cols_(n) {
    detail::advise_huge_pages(even.data(), even.size());  // cached, written once (huge_pages.hpp)
    detail::advise_huge_pages(odd.data(), odd.size());
}

CentrosymmetricMatrix::CentrosymmetricMatrix(const Eigen::MatrixXd& P, Eigen::Index n) : CentrosymmetricMatrix(P.rows(), n) {
    if (P.cols() < even.cols()) throw std::invalid_argument("CentrosymmetricMatrix: fewer than ceil(n/2) columns");
    const Eigen::Index a = rows_, half = a / 2;
    for (Eigen::Index j = 0; j < even.cols(); ++j) {
        for (Eigen::Index q = 0; q < half; ++q) {
            even(q, j) = 0.5 * (P(q, j) + P(a - 1 - q, j));
            if (j < odd.cols()) odd(half - 1 - q, j) = 0.5 * (P(q, j) - P(a - 1 - q, j));
        }
        if (a % 2) even(half, j) = P(half, j);
    }
}

CentrosymmetricMatrix CentrosymmetricMatrix::of_size(Eigen::Index a, Eigen::Index n) { return CentrosymmetricMatrix(a, n); }

// P(q, j) = even(q, j) + odd(half-1-q, j) and P(a-1-q, j) = even(q, j) - odd(half-1-q, j) for q < a/2, j < n/2; the
// middle row and column (a, n odd) are even's alone; the right half is the left's by the symmetry.
void CentrosymmetricMatrix::column(Eigen::Index j, double* out) const {
    const Eigen::Index a = rows_, half = a / 2, n = cols_;
    const bool right = j >= even.cols();
    const Eigen::Index jj = right ? n - 1 - j : j;  // P(q, j) = P(a-1-q, jj): the left column backwards, odd part negated
    const double sign = right ? -1.0 : 1.0;
    const double* e = even.col(jj).data();
    const double* o = jj < odd.cols() ? odd.col(jj).data() : nullptr;
    for (Eigen::Index q = 0; q < half; ++q) {
        const double so = o ? sign * o[half - 1 - q] : 0.0;
        out[q] = e[q] + so, out[a - 1 - q] = e[q] - so;
    }
    if (a % 2) out[half] = e[half];
}

Eigen::MatrixXd CentrosymmetricMatrix::unfolded() const {
    Eigen::MatrixXd P(rows_, cols_);
    for (Eigen::Index j = 0; j < cols_; ++j) column(j, P.col(j).data());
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

namespace {
// W's rows reversed into a buffer per thread that only grows.
Eigen::Map<const Eigen::MatrixXd> reversed_rows(Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> W) {
    thread_local std::vector<double> buffer;
    const std::size_t size = static_cast<std::size_t>(W.size());
    if (buffer.size() < size) buffer.resize(size);
    Eigen::Map<Eigen::MatrixXd> R(buffer.data(), W.rows(), W.cols());
    R = W.colwise().reverse();
    return Eigen::Map<const Eigen::MatrixXd>(buffer.data(), W.rows(), W.cols());
}

// out(:, j) += e_j + sign o_j, out(:, n-1-j) += e_j - sign o_j (j < n/2), out(:, middle) += e_middle: e = alpha We^T
// even.middleRows(e0), o = alpha Wo^T odd.middleRows(o0) (Wo may have fewer rows than We: the middle row has no odd part).
void add_folded_piece(double alpha, Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> We, Eigen::Index e0,
                      Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> Wo, Eigen::Index o0, double sign,
                      const CentrosymmetricMatrix& P, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out, bool use_blas) {
    const Eigen::Index r = We.cols(), n = P.cols(), ne = P.even.cols(), no = P.odd.cols();
    thread_local std::vector<double> buffer;
    if (buffer.size() < static_cast<std::size_t>(r * (ne + no))) buffer.resize(static_cast<std::size_t>(r * (ne + no)));
    Eigen::Map<Eigen::MatrixXd> e(buffer.data(), r, ne), o(buffer.data() + r * ne, r, no);
    detail::product_transposed(alpha, We, P.even.middleRows(e0, We.rows()), e, use_blas);
    if (Wo.rows() > 0)
        detail::product_transposed(sign * alpha, Wo, P.odd.middleRows(o0, Wo.rows()), o, use_blas);
    else
        o.setZero();
    for (Eigen::Index j = 0; j < no; ++j) {
        out.col(j) += e.col(j) + o.col(j);
        out.col(n - 1 - j) += e.col(j) - o.col(j);
    }
    if (n % 2) out.col(no) += e.col(no);
}
}  // namespace

void add_rows_product_transposed(double alpha, Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> W, Eigen::Index lo,
                                 const CentrosymmetricMatrix& P, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out,
                                 bool use_blas) {
    const Eigen::Index a = P.rows(), half = a / 2, top = P.even.rows(), h = W.rows();
    if (lo < 0 || lo + h > a || out.rows() != W.cols() || out.cols() != P.cols())
        throw std::invalid_argument("add_rows_product_transposed: operand sizes do not match");
    // rows q in [lo, t) above the middle (the middle one too): even row q, odd row half-1-q (descending: W reversed)
    const Eigen::Index t = std::min(lo + h, top);
    if (t > lo) {
        const Eigen::Index with_odd = std::max<Eigen::Index>(0, std::min(t, half) - lo);
        add_folded_piece(alpha, W.topRows(t - lo), lo, reversed_rows(W.topRows(with_odd)), half - lo - with_odd, 1.0, P, out,
                         use_blas);
    }
    // rows q in [b, lo + h) below it: P(q, j) = P(q', n-1-j), q' = a-1-q: even row q' (descending), odd row q - top
    const Eigen::Index b = std::max(lo, top);
    if (lo + h > b) {
        const auto below = W.bottomRows(lo + h - b);
        add_folded_piece(alpha, reversed_rows(below), a - lo - h, below, b - top, -1.0, P, out, use_blas);
    }
}

}  // namespace punchkit
