#pragma once
/// \file chebyshev.hpp
/// Chebyshev grids and transforms on the zeros of T_N (paper, eq 3.3), with FFTW.
#include <Eigen/Dense>
#include <memory>
#include <vector>

namespace punchkit {

/// theta_n = pi (n - 1/2)/N, n = 1..N (returned 0-based), x_n = cos theta_n: the zeros of T_N (eq 3.3).
std::vector<double> chebyshev_angles(int n);
std::vector<double> chebyshev_nodes(int n);

/// Chebyshev coefficients c_m, m = 0..N-1, of the polynomial interpolating `values` at the
/// zeros of T_N: p(x) = c_0/2 + sum_{m>=1} c_m T_m(x), c_m = (2/N) sum_n v_n cos(m theta_n)
/// (one FFTW REDFT10, i.e. the interpolant of eq 3.2).
std::vector<double> chebyshev_coefficients(const std::vector<double>& values);

/// Values at the zeros of T_from to the degree-(from - 1) interpolant's values at the zeros of T_to (to >= from): one
/// REDFT10 of size from (the coefficients), zero-padded, one REDFT01 of size to. Planned once; apply() uses the
/// object's buffers, so one per thread.
class ChebyshevUpsampling {
public:
    ChebyshevUpsampling(int from, int to);
    ~ChebyshevUpsampling();
    ChebyshevUpsampling(const ChebyshevUpsampling&) = delete;
    ChebyshevUpsampling& operator=(const ChebyshevUpsampling&) = delete;
    int from() const { return from_; }
    int to() const { return to_; }
    /// out[q] = p(cos(pi (q + 1/2)/to)), p interpolating in[j] at cos(pi (j + 1/2)/from).
    void apply(const double* in, double* out);
    /// The transpose: out (from values) = U^T in (to values), U the matrix of apply. With FFTW's unnormalized
    /// transforms U = REDFT01_to Pad (1/(2 from)) REDFT10_from, and the k = 0 weights of the transposes cancel:
    /// U^T = REDFT01_from Truncate (1/(2 from)) REDFT10_to.
    void apply_transpose(const double* in, double* out);

private:
    int from_, to_;
    std::vector<double> values_, coefficients_, padded_, result_;
    struct Plans;
    std::unique_ptr<Plans> plans_;
};

/// p(x) = c_0/2 + sum c_m T_m(x) by Clenshaw's recurrence (|x| <= 1).
double chebyshev_evaluate(const std::vector<double>& c, double x);

/// The log-operator matrix of relation (3.5) on the Chebyshev zeros (eps = 1):
/// Lg_kn = ln 2 + 2 sum_{m=1}^{N-1} cos(m theta_n) cos(m theta_k)/m, so that for the interpolant
/// Phi of values Phi_n, -int_0^pi Phi(cos psi) ln|cos psi - cos theta_k| dpsi = (pi/N) sum_n Lg_kn Phi_n
/// exactly. Built with one batch of N FFTW REDFT01 transforms (O(N^2 log N)).
Eigen::MatrixXd log_operator_matrix(int n);

}  // namespace punchkit
