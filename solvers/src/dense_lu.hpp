#pragma once
// Private: the dense LU with partial pivoting that the solvers use (flat_punch.cpp, parabolic_punch.cpp).
// From lapack_min_n on, when OpenBLAS was found at configure time (cmake/dense_lu.cmake), it is LAPACK's
// dgetrf/dgetrs/dgecon from OpenBLAS, loaded on first use (spectral/detail/openblas.hpp; loading costs ~7 ms of CPU,
// which a process that only solves small systems, or runs `punchkit kernel`, should not pay); below
// that size, or without OpenBLAS, Eigen::PartialPivLU. Both factor P A = L U with the same pivoting
// rule (largest |entry| in the column), so results agree to rounding. Measured in
// bench/bench_assembly.cpp (BM_DenseLU/N against BM_EigenPartialPivLU/N); numbers in README "Performance".
#include <Eigen/Core>
#include <memory>

namespace punchkit::detail {

class DenseLU {
public:
    // From this size on LAPACK is used when available (BM_DenseLU against BM_EigenPartialPivLU, min of 5
    // interleaved runs, load ~6 on 2 cores: N = 128 0.63 against 0.17 ms, 256 4.5 against 6.0 ms,
    // 512 9.7 against 48 ms; README "Performance"): from 512 the gain is large, below it small or negative,
    // and loading OpenBLAS costs ~7 ms of CPU once per process.
    static constexpr Eigen::Index lapack_min_n = 512;
    // Below this size Eigen's LU runs on the calling thread only (its blocked products would start
    // parallel regions; spectral/detail/parallel_policy.hpp explains why small work stays on one thread).
    static constexpr Eigen::Index serial_below_n = 384;

    // Factorizes the square matrix a (taken by value and factorized in place). A singular matrix is not
    // an error here (as with Eigen::PartialPivLU): solve() then returns non-finite values, which the
    // callers check, and rcond() returns 0.
    explicit DenseLU(Eigen::MatrixXd a);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    // Estimate of 1 / (||A||_1 ||A^-1||_1) (LAPACK dgecon, or Eigen's estimator); computed on each call.
    double rcond() const;
    // The packed factors (unit-lower L below the diagonal, U on and above it).
    const Eigen::MatrixXd& matrixLU() const;
    // True when this factorization ran in LAPACK.
    bool used_lapack() const;
    // True when LAPACK can be loaded (configured and found at run time).
    static bool lapack_available();

private:
    struct Impl;  // LAPACK's or Eigen's factorization (the header does not depend on which)
    std::shared_ptr<const Impl> impl_;
};

/// A x = b solved in long double (Eigen::PartialPivLU, on the calling thread below DenseLU::serial_below_n): the
/// solution rounded to double, and rcond (Eigen's estimate). For matrices whose entries cancel beyond double's digits
/// (the thin elastic flat punch, spectral/assembly/extended_flat_matrix.hpp).
struct ExtendedSolve {
    Eigen::Matrix<long double, Eigen::Dynamic, 1> x_extended;
    Eigen::VectorXd x;  // x_extended rounded
    double rcond = 0;
};
ExtendedSolve solve_extended(Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> a,
                             const Eigen::Matrix<long double, Eigen::Dynamic, 1>& b);  // a factorized in place

}  // namespace punchkit::detail
