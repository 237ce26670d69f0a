#include "punchkit/flat_punch.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "punchkit/chebyshev.hpp"
#include "punchkit/errors.hpp"

namespace punchkit {

double FlatPunchSolution::Phi(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    return chebyshev_evaluate(chebyshev, x);
}

double FlatPunchSolution::pressure(double x) const {
    if (!(std::fabs(x) < 1.0)) throw InvalidParameter("x", x, "in (-1, 1) (p is singular at the edges)");
    return Phi(x) / std::sqrt(1.0 - x * x);
}

namespace {

FlatPunchSolution solve_once(const KernelTable& kernel, int n, Variant variant, double l) {
    const Eigen::MatrixXd A = flat_punch_matrix(kernel, n, variant, l);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const Eigen::VectorXd phi = lu.solve(Eigen::VectorXd::Constant(n, static_cast<double>(n)));  // g = 1
    if (!phi.allFinite()) throw NumericalFailure("flat punch: the collocation system is singular");
    FlatPunchSolution s;
    s.parameters = kernel.parameters();
    s.n = n;
    s.variant = variant;
    s.condition_estimate = lu.rcond();
    const std::vector<double> x = chebyshev_nodes(n);
    const double sum = phi.sum();
    s.P_per_g = M_PI / n * sum;  // Gauss–Chebyshev, exact for the interpolant
    double moment = 0.0;
    for (int j = 0; j < n; ++j) moment += phi(j) * x[j];
    s.e_over_a = moment / sum;
    std::vector<double> normalized(n);
    for (int j = 0; j < n; ++j) normalized[j] = phi(j) / s.P_per_g;
    s.chebyshev = chebyshev_coefficients(normalized);
    s.sif_left = chebyshev_evaluate(s.chebyshev, -1.0);
    s.sif_right = chebyshev_evaluate(s.chebyshev, 1.0);
    double mn = std::min(s.sif_left, s.sif_right);
    const int samples = 8 * n + 1000;
    for (int i = 0; i <= samples; ++i) mn = std::min(mn, chebyshev_evaluate(s.chebyshev, std::cos(M_PI * i / samples)));
    s.min_Phi = mn;
    return s;
}

}  // namespace

FlatPunchSolution solve_flat_punch(const KernelTable& kernel, const FlatPunchOptions& opt) {
    if (opt.n < 2 || opt.n > FlatPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(FlatPunchOptions::max_n) + "]");
    FlatPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.half_length);
    s.error_estimate = s.error_P = s.error_e = s.error_Phi = std::nan("");
    if (opt.error_estimate && opt.n >= 4) {
        const FlatPunchSolution h = solve_once(kernel, opt.n / 2, opt.variant, opt.half_length);
        double dphi = 0.0;
        for (int i = 0; i <= 64; ++i) {
            const double x = std::cos(M_PI * i / 64);
            dphi = std::max(dphi, std::fabs(s.Phi(x) - h.Phi(x)));
        }
        s.error_P = std::fabs(s.P_per_g - h.P_per_g) / std::fabs(s.P_per_g);
        s.error_e = std::fabs(s.e_over_a - h.e_over_a);
        s.error_Phi = dphi;
        s.error_estimate = std::max({s.error_P, s.error_e, s.error_Phi});
    }
    return s;
}

}  // namespace punchkit

namespace punchkit {

FlatPunchSolution solve_flat_punch_to_tolerance(const KernelTable& kernel, double tolerance, FlatPunchOptions o,
                                                int max_n) {
    require_positive("tol", tolerance);
    o.error_estimate = true;
    o.n = std::max(o.n, 4);
    for (;;) {
        FlatPunchSolution s = solve_flat_punch(kernel, o);
        if (std::max(s.error_P, s.error_e) <= tolerance || 2 * o.n > max_n) return s;
        o.n *= 2;
    }
}

}  // namespace punchkit
