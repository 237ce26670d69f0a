#include "punchkit/parabolic_punch.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "punchkit/chebyshev.hpp"
#include "punchkit/coefficient_matrices.hpp"
#include "punchkit/errors.hpp"

namespace punchkit {

double ParabolicPunchSolution::pressure(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    const double th = std::acos(x);
    double s = 0.0;
    for (std::size_t k = 0; k < phi.size(); ++k) s += phi[k] * std::sin((k + 1) * th);
    return std::sqrt(2.0 / M_PI) * s / P_hat;
}

namespace {

// Rows m = 0..n of M (row 0 gives gamma), columns n = 1..n.
Eigen::MatrixXd system_matrix(const KernelTable& kernel, int n, Variant variant) {
    const LayerParameters& p = kernel.parameters();
    const int q = 2 * n + 16;
    const double k = p.kl / p.mu;
    if (variant == Variant::paper) {
        const Eigen::MatrixXd G =
            kernel_coefficient_matrix([&kernel](double w) { return kernel.G_pair(w); }, n + 1, n, q);
        Eigen::MatrixXd M = G / M_PI;
        if (p.viscous()) M += k * log_coefficient_matrix(n + 1, n, p.mu);
        return M;
    }
    const Eigen::MatrixXd H =
        kernel_coefficient_matrix([&kernel](double w) { return kernel.derivative_regular_pair(w); }, n + 1, n, q);
    Eigen::MatrixXd M = H / M_PI;
    if (p.viscous()) {
        // e^{-xi/mu} Log[phi e^{tau/mu}] with intermediate sizes large enough that the Bessel tails vanish.
        const int pad = 40, mid = n + pad;
        const double z = 1.0 / p.mu;
        const Eigen::MatrixXd E = sine_exponential_multiplier(mid, n, z);
        const Eigen::MatrixXd a = log_coefficient_matrix(mid + 1, mid, 1.0);
        const Eigen::MatrixXd Ep = cosine_exponential_multiplier(n + 1, mid + 1, z);
        M += k * (Ep * (a * E));
    }
    return M;
}

// (1/pi) int phi(tau) Psi(tau) dtau with Psi(tau) = int_0^pi F(tau - cos psi) dpsi, for eq (4.7).
double force_kernel_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant) {
    const int n = static_cast<int>(phi.size());
    const LayerParameters& p = kernel.parameters();
    if (variant == Variant::paper) {
        const Eigen::MatrixXd F =
            kernel_coefficient_matrix([&kernel](double w) { return kernel.F_pair(w); }, 1, n, 2 * n + 16);
        return std::sqrt(M_PI) * F.row(0).dot(phi) / M_PI;  // int int phi sin F = sqrt(pi) sum F_0n phi_n
    }
    // Spectral: Psi = sum_i (pi/q) F_reg(tau - x_i) + kl [pi ln 2 - pi e^{tau/mu} L(tau)], where
    // L(tau) = I_0 ln 2 + 2 sum_k (-1)^k I_k T_k(tau)/k is the log potential of e^{-x/mu} (exact),
    // and F_reg = R - ln eps (KernelTable::regular_pair). Psi is analytic: Gauss rules converge fast.
    const int q = 2 * n + 32;
    const std::vector<double> th = chebyshev_angles(q), x = chebyshev_nodes(q);
    std::vector<double> psi(q, 0.0);
    for (int j = 0; j < q; ++j)
        for (int i = j; i < q; ++i) {
            const KernelTable::Pair r = kernel.regular_pair(x[j] - x[i]);  // x_j >= x_i
            psi[j] += (M_PI / q) * (r.plus - std::log(p.eps));
            if (i != j) psi[i] += (M_PI / q) * (r.minus - std::log(p.eps));
        }
    if (p.viscous()) {
        const std::vector<double> b = exponential_chebyshev_coefficients(60, 1.0 / p.mu);  // e^{-x/mu}
        for (int j = 0; j < q; ++j) {
            double L = b[0] * std::log(2.0);
            for (int m = 1; m < 60; ++m) L += b[m] * std::cos(m * th[j]) / m;
            psi[j] += p.kl * (M_PI * std::log(2.0) - M_PI * std::exp(x[j] / p.mu) * L);
        }
    }
    double sum = 0.0;  // int_0^pi phi(cos th) sin th Psi dth, midpoint rule
    for (int j = 0; j < q; ++j) {
        double f = 0.0;
        for (int k = 0; k < n; ++k) f += phi(k) * std::sin((k + 1) * th[j]);
        sum += (M_PI / q) * std::sqrt(2.0 / M_PI) * f * std::sin(th[j]) * psi[j];
    }
    return sum / M_PI;
}

ParabolicPunchSolution solve_once(const KernelTable& kernel, int n, Variant variant, bool indentation) {
    const LayerParameters& p = kernel.parameters();
    const Eigen::MatrixXd M = system_matrix(kernel, n, variant);
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - M.bottomRows(n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    rhs(0) = std::sqrt(M_PI / 2.0);  // -g_1 with g'(x) = gamma - x (rho = 1)
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const Eigen::VectorXd phi = lu.solve(rhs);
    if (!phi.allFinite()) throw NumericalFailure("parabolic punch: the system (4.14) is singular");
    ParabolicPunchSolution s;
    s.parameters = p;
    s.n = n;
    s.variant = variant;
    s.phi.assign(phi.data(), phi.data() + n);
    s.P_hat = std::sqrt(M_PI / 2.0) * phi(0);
    if (!(s.P_hat > 0)) throw NumericalFailure("parabolic punch: non-positive force; no contact solution");
    s.gamma1 = M.row(0).dot(phi) / std::sqrt(M_PI);
    s.e1 = (n >= 2 ? phi(1) : 0.0) * std::sqrt(2.0 * M_PI) / 4.0 / s.P_hat;
    s.g1 = indentation ? (s.P_hat * std::log(2.0 * p.eps) + M_PI / 4.0 + force_kernel_moment(kernel, phi, variant)) / M_PI
                       : std::nan("");
    const double r = std::sqrt(s.P_hat);
    s.a = 1.0 / r;
    s.gamma = s.gamma1 / r;
    s.e = s.e1 / r;
    s.g = s.g1 / r;
    return s;
}

}  // namespace

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& opt) {
    if (opt.n < 2 || opt.n > ParabolicPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(ParabolicPunchOptions::max_n) + "]");
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ParabolicPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.indentation);
    s.error_estimate = std::nan("");
    if (opt.error_estimate && opt.n >= 4) {
        const ParabolicPunchSolution h = solve_once(kernel, opt.n / 2, opt.variant, opt.indentation);
        auto rel = [](double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), 1e-300); };
        s.error_estimate = std::max({rel(s.a, h.a), rel(s.gamma, h.gamma), rel(s.e, h.e),
                                     opt.indentation ? rel(s.g, h.g) : 0.0});
    }
    return s;
}

}  // namespace punchkit
