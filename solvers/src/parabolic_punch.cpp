#include "punchkit/parabolic_punch.hpp"

#include <fftw3.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "../../spectral/src/fftw_lock.hpp"
#include "punchkit/chebyshev.hpp"
#include "punchkit/coefficient_matrices.hpp"
#include "dense_lu.hpp"
#include "doubling.hpp"
#include "punchkit/supported_range.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/sine_map.hpp"
#include "punchkit/windowed_log.hpp"

namespace punchkit {

double ParabolicPunchSolution::pressure(double x) const {
    require_in_range("x", x, -1.0, 1.0);
    if (sine_mapped)
        return std::fabs(x) == 1.0 ? 0.0 : chebyshev_evaluate(mapped_Phi, map.c_of_x(x)) / std::sqrt(1.0 - x * x);
    const double th = std::acos(x);
    double s = 0.0;
    for (std::size_t k = 0; k < phi.size(); ++k) s += phi[k] * std::sin((k + 1) * th);
    return std::sqrt(2.0 / M_PI) * s / P_hat;
}

namespace {

// Grid sizes: thin layers (eps < fine_grid_eps_max) need fine_points_per_eps/eps samples per direction (the
// kernel is analytic only in |Im w| < ~2 eps: aliasing ~ exp(-4 q eps)); the windowed split's C^8 remainder
// (mu < 1) parabolic_points_per_mu/mu, at most 2048; with mu < 1 at most 2^23/(log-row size) (collocation_matrix.hpp).
constexpr double parabolic_points_per_mu = 64.0;
int thin_layer_size(const LayerParameters& p) {
    double m = p.eps < fine_grid_eps_max ? fine_points_per_eps / p.eps : 0.0;
    if (p.viscous() && p.mu < separable_mu_min) {  // cost ~ q^2 + q x (log-row size): both bounded
        m = std::max(m, std::min(parabolic_points_per_mu / p.mu, 2048.0));
        m = std::min(m, 8388608.0 / windowed_fine_size(1, p.mu));
    }
    return static_cast<int>(std::ceil(m));
}
// The fine grid of the windowed log rows (one FFT of this size per coarse angle): at most 4096 (or 2n).
int windowed_log_size(const LayerParameters& p, int n) {
    return std::max(windowed_fine_size(n, p.mu), std::min(fine_grid_size(1, 1.0, p.mu), std::max(4096, 2 * n)));
}
int grid_size(const LayerParameters& p, int n, bool analytic) {
    const int m = thin_layer_size(p);
    return std::max(coefficient_grid_size(n, analytic), m > 0 ? coefficient_grid_size(m, true) : 0);
}

// Windowed split (mu < 1): dF/dxi = -(kl/mu) chi(s) e^s ln|w| + H_w(w), H_w = G + (kl/mu)[(chi e^s - 1) ln|w| + ln mu]
// (w = tau - xi, s = w/mu). The first part enters as S(xi) = (kl/(mu M)) sum_q c_q phi(cos th_q) sin th_q with
// c = WindowedLogRow::row(psi, chi e^s), projected on v_m by the midpoint rule over Q angles psi_i.
Eigen::MatrixXd windowed_system_matrix(const KernelTable& kernel, int n) {
    const LayerParameters& p = kernel.parameters();
    const int Q = grid_size(p, n, false);
    const double k = p.kl / p.mu, log_mu = std::log(p.mu);
    auto hw = [&kernel, k, log_mu, mu = p.mu](double d) {
        const KernelTable::Pair g = kernel.G_pair(d);
        if (d == 0.0) return KernelTable::Pair{g.plus + k * log_mu, g.minus + k * log_mu};
        const double l = std::log(d);
        return KernelTable::Pair{g.plus + k * ((windowed_exp(d / mu) - 1) * l + log_mu),
                                 g.minus + k * ((windowed_exp(-d / mu) - 1) * l + log_mu)};
    };
    Eigen::MatrixXd M = kernel_coefficient_matrix(hw, n + 1, n, Q) / M_PI;
    WindowedLogRow fine(windowed_log_size(p, n));
    const int m = fine.size();
    const std::vector<double>& th = fine.angles();
    std::vector<double> y(m), Y(m), col(Q), colc(Q);
    fftw_plan to_sin = fftw_locked_plan([&] { return fftw_plan_r2r_1d(m, y.data(), Y.data(), FFTW_RODFT10, FFTW_ESTIMATE); });
    fftw_plan to_cos = fftw_locked_plan([&] { return fftw_plan_r2r_1d(Q, col.data(), colc.data(), FFTW_REDFT10, FFTW_ESTIMATE); });
    Eigen::MatrixXd T(Q, n);  // S(xi_i) = sum_n T_in phi_n
    auto h1 = [mu = p.mu](double w) { return windowed_exp(w / mu); };
    for (int i = 0; i < Q; ++i) {
        const std::vector<double>& c = fine.row(M_PI * (i + 0.5) / Q, h1);
        for (int q = 0; q < m; ++q) y[q] = c[q] * std::sin(th[q]);
        fftw_execute(to_sin);  // Y_{n-1} = 2 sum_q y_q sin(n th_q)
        for (int j = 1; j <= n; ++j) T(i, j - 1) = (k / m) * std::sqrt(2.0 / M_PI) * 0.5 * Y[j - 1];
    }
    for (int j = 0; j < n; ++j) {  // project S on v_m: (pi/Q) sum_i v_m(psi_i) T_ij
        for (int i = 0; i < Q; ++i) col[i] = T(i, j);
        fftw_execute(to_cos);  // colc_m = 2 sum_i col_i cos(m psi_i)
        for (int r = 0; r <= n; ++r)
            M(r, j) += (M_PI / Q) * (r == 0 ? 1.0 / std::sqrt(M_PI) : std::sqrt(2.0 / M_PI)) * 0.5 * colc[r];
    }
    fftw_locked_destroy(to_sin);
    fftw_locked_destroy(to_cos);
    return M;
}

// Rows m = 0..n of M (row 0 gives gamma), columns n = 1..n.
Eigen::MatrixXd system_matrix(const KernelTable& kernel, int n, Variant variant) {
    const LayerParameters& p = kernel.parameters();
    const bool analytic = variant == Variant::spectral && (!p.viscous() || p.mu >= separable_mu_min);
    const int q = variant == Variant::paper ? coefficient_grid_size(n, analytic) : grid_size(p, n, analytic);
    const double k = p.kl / p.mu;
    if (variant == Variant::paper) {
        const Eigen::MatrixXd G =
            kernel_coefficient_matrix([&kernel](double w) { return kernel.G_pair(w); }, n + 1, n, q);
        Eigen::MatrixXd M = G / M_PI;
        if (p.viscous()) M += k * log_coefficient_matrix(n + 1, n, p.mu);
        return M;
    }
    if (p.viscous() && p.mu < separable_mu_min) return windowed_system_matrix(kernel, n);
    Eigen::MatrixXd M =
        kernel_coefficient_matrix([&kernel](double w) { return kernel.derivative_regular_pair(w); }, n + 1, n, q);
    M /= M_PI;
    if (p.viscous()) {
        // e^{-xi/mu} Log[phi e^{tau/mu}] with intermediate sizes large enough that the Bessel tails
        // vanish; all three factors are banded (I_k(1/mu) < 1e-17 I_0 for k > ~25 when mu >= 1), so the
        // product is formed sparsely in O(n * band^2) instead of O(n^3).
        const int pad = 40, mid = n + pad;
        const double z = 1.0 / p.mu;
        const Eigen::SparseMatrix<double> E = sine_exponential_multiplier_sparse(mid, n, z);
        const Eigen::SparseMatrix<double> a = log_coefficient_matrix_sparse(mid + 1, mid, 1.0);
        const Eigen::SparseMatrix<double> Ep = cosine_exponential_multiplier_sparse(n + 1, mid + 1, z);
        const Eigen::SparseMatrix<double> product = Ep * (a * E);  // banded: add its non-zeros in place
        for (int c = 0; c < product.outerSize(); ++c)
            for (Eigen::SparseMatrix<double>::InnerIterator it(product, c); it; ++it) M(it.row(), it.col()) += k * it.value();
    }
    return M;
}

// (1/pi) int_0^pi phi(cos th) sin(th) Psi(cos th) dth by the midpoint rule on the angles th.
double density_moment(const Eigen::VectorXd& phi, const std::vector<double>& th, const std::vector<double>& psi) {
    const int q = static_cast<int>(th.size());
    double sum = 0.0;
    for (int j = 0; j < q; ++j) {
        double f = 0.0;
        for (int k = 0; k < phi.size(); ++k) f += phi(k) * std::sin((k + 1) * th[j]);
        sum += (M_PI / q) * std::sqrt(2.0 / M_PI) * f * std::sin(th[j]) * psi[j];
    }
    return sum / M_PI;
}

// (1/pi) int phi(tau) Psi(tau) dtau with Psi(tau) = int_0^pi F(tau - cos psi) dpsi, for eq (4.7).
double force_kernel_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant) {
    const int n = static_cast<int>(phi.size());
    const LayerParameters& p = kernel.parameters();
    if (variant == Variant::paper) {
        const Eigen::MatrixXd F =
            kernel_coefficient_matrix([&kernel](double w) { return kernel.F_pair(w); }, 1, n, coefficient_grid_size(n, false));
        return std::sqrt(M_PI) * F.row(0).dot(phi) / M_PI;  // int int phi sin F = sqrt(pi) sum F_0n phi_n
    }
    if (p.viscous() && p.mu < separable_mu_min) {
        // Psi = sum_i (pi/q) F_w(tau - x_i) - kl (pi/M) sum_q Lg^M(tau, x_q) h2(tau - x_q), with
        // h2 = chi(s) expm1(s) and F_w = F - kl h2 ln|w| (C^8): windowed_log.hpp.
        const int q = std::max(2 * n + 32, thin_layer_size(p));
        const std::vector<double> th = chebyshev_angles(q), x = chebyshev_nodes(q);
        auto h2 = [mu = p.mu](double w) { return windowed_expm1(w / mu); };
        std::vector<double> psi(q, 0.0);
        for (int j = 0; j < q; ++j)
            for (int i = j; i < q; ++i) {
                const double d = x[j] - x[i];  // tau_j - x_i >= 0
                const KernelTable::Pair f = kernel.F_pair(d);
                const double l = d > 0 ? p.kl * std::log(d) : 0.0;
                psi[j] += (M_PI / q) * (f.plus - (d > 0 ? h2(d) * l : 0.0));
                if (i != j) psi[i] += (M_PI / q) * (f.minus - h2(-d) * l);
            }
        WindowedLogRow fine(windowed_log_size(p, n));
        for (int j = 0; j < q; ++j) {
            const std::vector<double>& c = fine.row(th[j], [&](double w) { return h2(-w); });
            double sum = 0.0;
            for (double v : c) sum += v;
            psi[j] -= p.kl * (M_PI / fine.size()) * sum;
        }
        return density_moment(phi, th, psi);
    }
    // Spectral: Psi = sum_i (pi/q) F_reg(tau - x_i) + kl [pi ln 2 - pi e^{tau/mu} L(tau)], where
    // L(tau) = I_0 ln 2 + 2 sum_k (-1)^k I_k T_k(tau)/k is the log potential of e^{-x/mu} (exact),
    // and F_reg = R - ln eps (KernelTable::regular_pair). Psi is analytic: Gauss rules converge fast.
    const int q = std::max(2 * n + 32, thin_layer_size(p));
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
    return density_moment(phi, th, psi);
}

}  // namespace

Eigen::MatrixXd parabolic_system_matrix(const KernelTable& kernel, int n, Variant variant) {
    return system_matrix(kernel, n, variant);
}

namespace {

// The paper's normalization from the rho = 1 solution.
void normalize(ParabolicPunchSolution& s) {
    const double r = std::sqrt(s.P_hat);
    s.a = 1.0 / r;
    s.gamma = s.gamma1 / r;
    s.e = s.e1 / r;
    s.g = s.g1 / r;
}

// Sine-mapped scheme: the x-derivative of (1/pi) int phi K dxi = g0 + gamma x - x^2/2 at the m ~ 1.5 n
// Gauss–Legendre points in c (sine_mapped_derivative_matrix), solved in the least-squares sense (pivoted Householder
// QR) for the unknowns Phi(x_j) at the interior Gauss–Lobatto nodes (Phi(+-1) = 0, eq 4.9) and gamma; g0 from
// the undifferentiated equation, averaged over the nodes with the weight of int phi (no edge values involved).
// Square collocation (m = n - 1) stalls at 1.6e-10 at n = 128, kl/mu = 1e4; the oversampled system reaches
// 1.6e-13 there (measured against the orthogonal-polynomial method at n = 2048).
ParabolicPunchSolution solve_sine_mapped(const KernelTable& kernel, int n, bool indentation) {
    const double beta = parabolic_sine_map_beta(kernel.parameters());
    const SineMappedGrid& g = sine_mapped_grid(n, beta);
    const Eigen::MatrixXd D = sine_mapped_derivative_matrix(kernel, n, beta);
    if (!D.allFinite()) throw NumericalFailure("parabolic punch: non-finite sine-mapped collocation matrix");
    const std::shared_ptr<const SineMappedCollocationRows> rows = sine_mapped_derivative_rows(n, beta);
    const int m = static_cast<int>(rows->c.size());
    Eigen::MatrixXd A(m, n - 1);
    A.leftCols(n - 2) = D.middleCols(1, n - 2);
    A.col(n - 2).setConstant(-1.0);  // gamma
    Eigen::VectorXd rhs(m);
    for (int k = 0; k < m; ++k) rhs(k) = -rows->x[k];
    const Eigen::VectorXd u = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(A).solve(rhs);
    if (!u.allFinite()) throw NumericalFailure("parabolic punch: the collocation system is singular");
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
    phi.segment(1, n - 2) = u.head(n - 2);
    ParabolicPunchSolution s;
    s.parameters = kernel.parameters();
    s.n = n;
    s.variant = Variant::spectral;
    s.sine_mapped = true;
    s.gamma1 = u(n - 2);
    double P = 0.0, moment = 0.0;
    for (int j = 0; j < n; ++j) P += g.density_weight(j) * phi(j), moment += g.density_weight(j) * phi(j) * g.x[j];
    s.P_hat = P;
    if (!(s.P_hat > 0)) throw NumericalFailure("parabolic punch: non-positive force; no contact solution");
    s.e1 = moment / P;
    s.g1 = std::nan("");
    if (indentation) {
        const Eigen::VectorXd lhs = sine_mapped_flat_punch_matrix(kernel, n, 1.0, beta) * phi;
        double sum = 0.0, weight = 0.0;
        for (int j = 0; j < n; ++j) {
            sum += g.density_weight(j) * (lhs(j) - s.gamma1 * g.x[j] + 0.5 * g.x[j] * g.x[j]);
            weight += g.density_weight(j);
        }
        s.g1 = sum / weight;
    }
    s.mapped_Phi = chebyshev_coefficients_of_legendre_interpolant(g, phi / P);
    s.map = g.map;
    normalize(s);
    return s;
}

ParabolicPunchSolution solve_once(const KernelTable& kernel, int n, Variant variant, bool indentation, Nodes nodes) {
    const LayerParameters& p = kernel.parameters();
    if (parabolic_uses_sine_map(variant, p, nodes, n)) {
        try {
            return solve_sine_mapped(kernel, n, indentation);
        } catch (const NumericalFailure&) {  // automatic nodes: an n far too small for the layer can give a
            if (nodes == Nodes::sine_mapped) throw;  // non-positive force; then Chebyshev nodes
        }
    }
    const Eigen::MatrixXd M = system_matrix(kernel, n, variant);
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - M.bottomRows(n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    rhs(0) = std::sqrt(M_PI / 2.0);  // -g_1 with g'(x) = gamma - x (rho = 1)
    const detail::DenseLU lu(std::move(A));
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
    normalize(s);
    return s;
}

}  // namespace

bool parabolic_uses_sine_map(Variant v, const LayerParameters& p, Nodes nodes, int n) {
    if (nodes != Nodes::automatic) {
        const bool mapped = uses_sine_map(v, p, 1.0, nodes);
        if (mapped && n > 2 * parabolic_sine_map_max_n)
            throw InvalidParameter("n", n, "<= " + std::to_string(2 * parabolic_sine_map_max_n) +
                                               " for sine-mapped nodes (O(n^3) set-up); use chebyshev nodes");
        return mapped;
    }
    return v == Variant::spectral && p.viscous() && p.mu >= separable_mu_min &&
           p.kl >= parabolic_sine_map_min_kl_over_mu * p.mu && n <= parabolic_sine_map_max_n &&
           !thin_layer_on_chebyshev_nodes(p);
}

double parabolic_sine_map_beta(const LayerParameters& p) {
    const double r = p.viscous() ? p.kl / p.mu : 0.0;
    if (r < 1000.0) return sine_map_beta(p);  // log10(kl/(100 mu)) in [0, 1)
    return std::min(1.0 + 2.0 * std::log10(r / 1000.0), 2.5);
}

ParabolicPunchSolution solve_parabolic_punch(const KernelTable& kernel, const ParabolicPunchOptions& opt) {
    if (opt.n < 2 || opt.n > ParabolicPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(ParabolicPunchOptions::max_n) + "]");
    require_solvable(kernel.parameters());
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    ParabolicPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.indentation, opt.nodes);
    s.error_estimate = std::nan("");
    const int min_n = parabolic_uses_sine_map(opt.variant, kernel.parameters(), opt.nodes, opt.n) ? 3 : 2;
    const int coarse = std::max(opt.n / 2, min_n);  // the sine-mapped grid needs 3 nodes
    if (opt.error_estimate && opt.n >= 4 && coarse < opt.n) {
        auto change = [&s, &opt](const ParabolicPunchSolution& h) {
            // gamma and e vanish for a symmetric contact (kl = 0): relative to max(|value|, 1e-3 a) there.
            auto rel = [floor = 1e-3 * std::fabs(s.a)](double a, double b, bool zero_possible = false) {
                return std::fabs(a - b) / std::max({std::fabs(a), zero_possible ? floor : 0.0, 1e-300});
            };
            return std::max({rel(s.a, h.a), rel(s.gamma, h.gamma, true), rel(s.e, h.e, true),
                             opt.indentation ? rel(s.g, h.g) : 0.0});
        };
        // A coarse solve that fails (non-positive force: n/2 far too small) means the case is unresolved.
        auto change_at = [&](int m) {
            try {
                return change(solve_once(kernel, m, opt.variant, opt.indentation, opt.nodes));
            } catch (const NumericalFailure&) {
                return 1.0;
            }
        };
        const double d_half = change_at(coarse);
        s.error_estimate = d_half;
        if (s.sine_mapped && opt.n >= 16) {
            // The mapped scheme converges so fast that the change from n/2 (the error at n/2) overstates the
            // error at n by orders of magnitude. With the change from 3n/4, geometric convergence gives
            // e(n) ~ d(3n/4)^2 / d(n/2); the rate still grows with n (kl/mu = 3e3: x2500 from 64 to 96, x600
            // from 96 to 128), hence a factor 10, and a rounding floor 5e-17 (1 + kl) (measured: up to 2.5e-13 at
            // kl = 1e4, N = 128, 9.5e-14 at N = 192). Used only while the changes decrease.
            const double d_tq = change_at(3 * opt.n / 4);
            const double floor = 5e-17 * (1.0 + kernel.parameters().kl);
            s.error_estimate = d_tq < d_half ? std::max(10.0 * d_tq * d_tq / d_half, floor) : std::max(d_tq, d_half);
        }
    }
    return s;
}

ParabolicPunchSolution solve_parabolic_punch_to_tolerance(const KernelTable& kernel, double tolerance,
                                                          ParabolicPunchOptions o, int max_n) {
    return detail::solve_doubling_n(
        o, tolerance, max_n, [&kernel](const ParabolicPunchOptions& opt) { return solve_parabolic_punch(kernel, opt); },
        [](const ParabolicPunchSolution& s) { return s.error_estimate; });
}

}  // namespace punchkit
