#include "punchkit/chebyshev.hpp"

#include <fftw3.h>

#include <cmath>

#include "fftw_lock.hpp"
#include "punchkit/errors.hpp"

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
    fftw_plan plan = fftw_locked_plan([&] {
        return fftw_plan_r2r_1d(n, in.data(), out.data(), FFTW_REDFT10, FFTW_ESTIMATE);
    });
    fftw_execute(plan);
    fftw_locked_destroy(plan);
    for (double& v : out) v /= n;
    return out;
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
    // Column n: X_0 = ln 2, X_m = cos(m theta_n)/m; REDFT01 gives X_0 + 2 sum_m X_m cos(m theta_k).
    Eigen::MatrixXd X(n, n), Y(n, n);
    const std::vector<double> theta = chebyshev_angles(n);
    for (int j = 0; j < n; ++j) {
        X(0, j) = std::log(2.0);
        for (int m = 1; m < n; ++m) X(m, j) = std::cos(m * theta[j]) / m;
    }
    int len = n;
    fftw_r2r_kind kind = FFTW_REDFT01;
    fftw_plan plan = fftw_locked_plan([&] {
        return fftw_plan_many_r2r(1, &len, n, X.data(), nullptr, 1, n, Y.data(), nullptr, 1, n, &kind, FFTW_ESTIMATE);
    });
    fftw_execute(plan);
    fftw_locked_destroy(plan);
    return Y;  // Y(k, j) = Lg_kj
}

}  // namespace punchkit
