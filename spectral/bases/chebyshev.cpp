#include "spectral/bases/chebyshev.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectral/detail/fast_dct.hpp"
#include "spectral/detail/fftw_plan.hpp"
#include "punchkit/errors.hpp"
#include "spectral/detail/parallel_policy.hpp"

namespace punchkit {

std::vector<double> chebyshev_angles(int n) {
    std::vector<double> t(n);
    for (int i = 0; i < n; ++i) t[i] = M_PI * (i + 0.5) / n;
    return t;
}

std::vector<double> chebyshev_nodes(int n) {
    std::vector<double> x = chebyshev_angles(n);
    for (double& v : x) v = std::cos(v);
    return x;
}

std::vector<double> chebyshev_coefficients(const std::vector<double>& values) {
    const int n = static_cast<int>(values.size());
    std::vector<double> in(values), out(n);
    // REDFT10: Y_m = 2 sum_n v_n cos(pi m (n + 1/2)/N) = 2 sum_n v_n cos(m theta_n)
    detail::Dct(n, FFTW_REDFT10, in.data(), out.data()).execute();
    for (double& v : out) v /= n;
    return out;
}

struct ChebyshevUpsampling::Plans {
    detail::Dct to_coefficients, to_values;
    detail::Dct transpose_to_coefficients, transpose_to_values;  // planned on first use (apply_transpose)
};

ChebyshevUpsampling::ChebyshevUpsampling(int from, int to)
    : from_(from), to_(to), values_(from), coefficients_(from), padded_(to, 0.0), result_(to), plans_(std::make_unique<Plans>()) {
    if (from < 1 || to < from) throw std::invalid_argument("ChebyshevUpsampling: needs 1 <= from <= to");
    plans_->to_coefficients = detail::Dct(from, FFTW_REDFT10, values_.data(), coefficients_.data());
    plans_->to_values = detail::Dct(to, FFTW_REDFT01, padded_.data(), result_.data());
}

ChebyshevUpsampling::~ChebyshevUpsampling() = default;

void ChebyshevUpsampling::apply(const double* in, double* out) {
    std::copy(in, in + from_, values_.begin());
    plans_->to_coefficients.execute();  // Y_k = 2 sum_j v_j cos(k theta_j) = from c_k
    // REDFT01: out_q = X_0 + 2 sum_k X_k cos(k psi_q), so X_k = c_k/2 = Y_k/(2 from) (p = c_0/2 + sum c_k T_k)
    const double scale = 0.5 / from_;
    for (int k = 0; k < from_; ++k) padded_[k] = scale * coefficients_[k];
    plans_->to_values.execute();
    std::copy(result_.begin(), result_.end(), out);
}

void ChebyshevUpsampling::apply_transpose(const double* in, double* out) {
    if (!plans_->transpose_to_values) {
        plans_->transpose_to_coefficients = detail::Dct(to_, FFTW_REDFT10, result_.data(), padded_.data());
        plans_->transpose_to_values = detail::Dct(from_, FFTW_REDFT01, coefficients_.data(), values_.data());
    }
    std::copy(in, in + to_, result_.begin());
    plans_->transpose_to_coefficients.execute();
    const double scale = 0.5 / from_;
    for (int k = 0; k < from_; ++k) coefficients_[k] = scale * padded_[k];
    plans_->transpose_to_values.execute();
    std::copy(values_.begin(), values_.end(), out);
    std::fill(padded_.begin() + from_, padded_.end(), 0.0);  // apply() relies on the zero padding
}

double chebyshev_evaluate(const std::vector<double>& c, double x) {
    double b1 = 0.0, b2 = 0.0;
    for (std::size_t m = c.size(); m-- > 1;) {
        const double b0 = 2.0 * x * b1 - b2 + c[m];
        b2 = b1;
        b1 = b0;
    }
    return x * b1 - b2 + 0.5 * c[0];
}

Eigen::MatrixXd log_operator_matrix(int n) {
    // cos(m theta_j) cos(m theta_k) = [cos(pi m (j - k)/n) + cos(pi m (j + k + 1)/n)]/2, so
    // Lg_kj = ln 2 + S(|j - k|) + S(j + k + 1) with S(d) = sum_{m=1}^{n-1} cos(pi m d/n)/m, S(2n - d) = S(d):
    // n + 1 values of S from one FFTW REDFT00 (Y_d = 2 sum_{m=1}^{n-1} x_m cos(pi m d/n) with x_0 = x_n = 0).
    std::vector<double> x(n + 1, 0.0), S(n + 1, 0.0);
    for (int m = 1; m < n; ++m) x[m] = 1.0 / m;
    if (n >= 2) {
        FftwPlan([&] { return fftw_plan_r2r_1d(n + 1, x.data(), S.data(), FFTW_REDFT00, FFTW_ESTIMATE); }).execute();
        for (double& v : S) v *= 0.5;
    }
    Eigen::MatrixXd L(n, n);
    const double ln2 = std::log(2.0);
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_element_n)
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
            const int d = j + k + 1;
            L(k, j) = ln2 + S[std::abs(j - k)] + S[d <= n ? d : 2 * n - d];
        }
    return L;
}

}  // namespace punchkit
