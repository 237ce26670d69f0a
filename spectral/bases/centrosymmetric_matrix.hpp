#pragma once
/// \file centrosymmetric_matrix.hpp
/// Products with a centrosymmetric matrix at half the multiply-adds (the even-odd decomposition).
#include <Eigen/Core>

namespace punchkit {

/// An a x n matrix P with P(a-1-q, n-1-j) = P(q, j), as an interpolation between two grids symmetric about 0 is.
/// It is stored folded. For q < a/2 and j < n/2 (rounded up where a middle row or column belongs):
///   even(q, j) = (P(q, j) + P(a-1-q, j))/2 (the middle row, a odd: P(q, j)),
///   odd(a/2 - 1 - q, j) = (P(q, j) - P(a-1-q, j))/2 (rows reversed: see product_transposed).
/// Then s^T P = e + o at column j and e - o at column n-1-j, with e = s_+^T even, o = s_-^T odd,
/// s_+(q) = s_q + s_{a-1-q} (the middle sample once) and s_-(q) = s_q - s_{a-1-q}.
/// The two products take (a/2)(n/2) multiply-adds each, half of s^T P.
struct CentrosymmetricMatrix {
    Eigen::MatrixXd even, odd;  // ceil(a/2) x ceil(n/2), floor(a/2) x floor(n/2)

    /// P from its left half (the a x ceil(n/2) columns j < n/2, rounded up; more columns are ignored) and its n.
    CentrosymmetricMatrix(const Eigen::MatrixXd& left, Eigen::Index n);
    /// An a x n matrix whose halves the caller writes (uninitialized; advised for huge pages: built once, cached).
    static CentrosymmetricMatrix of_size(Eigen::Index a, Eigen::Index n);
    Eigen::Index rows() const { return rows_; }
    Eigen::Index cols() const { return cols_; }
    /// The a x n matrix it stands for.
    Eigen::MatrixXd unfolded() const;
    /// Column j of P into out[0 .. a).
    void column(Eigen::Index j, double* out) const;

private:
    CentrosymmetricMatrix(Eigen::Index a, Eigen::Index n);
    Eigen::Index rows_, cols_;
};

/// out = alpha X^T P for the a x r block X, into the r x n block out, on the calling thread (dgemm when use_blas, as
/// detail::product_transposed). X is overwritten by s_+ (its first ceil(a/2) rows) and s_- (its last a/2, reversed)
/// of each column: the fold needs no copy of X. It agrees with the unfolded product to rounding.
void product_transposed(double alpha, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> X, const CentrosymmetricMatrix& P,
                        Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out, bool use_blas);

/// out += alpha W^T P.middleRows(lo, h) for the h x r block W (rows of P from lo; any h <= a - lo), from the halves at
/// the same multiply-adds as the unfolded rows' product: the rows above the middle take even and odd as stored, those
/// below by the symmetry P(q, j) = P(a-1-q, n-1-j), with W's rows reversed where the halves' order is (a copy per
/// call of at most W's size, in a buffer per thread that only grows). For products over a few rows of a cached
/// matrix (a window), where unfolding them would cost as much as the product.
void add_rows_product_transposed(double alpha, Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> W, Eigen::Index lo,
                                 const CentrosymmetricMatrix& P, Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>> out,
                                 bool use_blas);

}  // namespace punchkit
