#pragma once
// Private: the least-squares solution of a full-rank overdetermined system A x = b (m >= n), as the sine-mapped
// parabolic punch solves its oversampled collocation (parabolic_mapped.cpp). LAPACK dgels (blocked Householder QR,
// from OpenBLAS when loaded) from least_squares_lapack_min_rows on, else Eigen's column-pivoted Householder QR. dgels assumes full
// rank: where R has an exactly zero diagonal entry the result is NaN (the callers check), not a basic solution; Eigen's
// QR (fewer rows, or no OpenBLAS) returns a basic solution there, as before.
// Measured at 319 x 255 (N = 256), one thread: dgels 1.4 ms against 2.6 ms for Eigen's pivoted QR, agreeing to 3e-15.
#include <Eigen/Core>

namespace punchkit::detail {

/// From this many rows dgels is used when available (below, Eigen's QR is fast enough and the process need not load
/// OpenBLAS: its first use costs ~7 ms).
inline constexpr Eigen::Index least_squares_lapack_min_rows = 128;

/// x minimizing ||A x - b||_2 (A taken by value and overwritten by its factors); on the calling thread.
Eigen::VectorXd least_squares_solve(Eigen::MatrixXd A, const Eigen::VectorXd& b);

}  // namespace punchkit::detail
