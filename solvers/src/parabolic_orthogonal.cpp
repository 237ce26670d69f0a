#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "punchkit/errors.hpp"
#include "solvers/src/dense_lu.hpp"
#include "solvers/src/gmres.hpp"
#include "solvers/src/parabolic_schemes.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/extended_parabolic_system.hpp"
#include "spectral/assembly/parabolic_system.hpp"
#include "spectral/kernel/extended_grid.hpp"

namespace punchkit {
namespace {

// Phi = p sqrt(1 - x^2) from p = sum c_n u_n(theta) (c = phi/P_hat): sin(n th) sin(th) = (T_{n-1} - T_{n+1})/2,
// u_n = sqrt(2/pi) sin(n th); as a Chebyshev series c_0/2 + sum d_m T_m.
Series chebyshev_Phi(const Eigen::VectorXd& phi, double P_hat) {
    const int n = static_cast<int>(phi.size());
    Series s;
    s.coefficients.assign(n + 2, 0.0);
    const double f = 1.0 / (std::sqrt(2.0 * M_PI) * P_hat);
    for (int k = 1; k <= n; ++k) {
        s.coefficients[k - 1] += (k == 1 ? 2.0 : 1.0) * f * phi(k - 1);
        s.coefficients[k + 1] -= f * phi(k - 1);
    }
    return s;
}

// From gmres_min_n on, for layers not thinner than gmres_min_eps, GMRES preconditioned by the exact log part where
// the system has one (separable split); the dense LU otherwise and when GMRES does not converge within its 20
// iterations (then it cost less than the LU). Measured (bench_iterative, one thread, CPU ms at N = 128 / 256 / 512 /
// 1024 / 2048, paper's case): LU 0.137 / 1.39 / 2.80 / 18.5 / 134, GMRES (13 iterations) 0.264 / 0.626 / 1.97 / 5.77 /
// 36.1. The iteration count does not depend on N but grows for thin layers (test
// ParabolicPunch.GmresAgreesWithTheDenseLUOverTheBox: 4-13 for eps >= 0.25, 38 at eps = 0.05, 69 or more at 0.01).
constexpr int gmres_min_n = 256;
constexpr double gmres_min_eps = 0.2;

Eigen::VectorXd solve_system(Eigen::MatrixXd A, const Eigen::VectorXd& rhs, const KernelTable& kernel, Variant variant) {
    const int n = static_cast<int>(A.rows());
    const LayerParameters& p = kernel.parameters();
    if (n >= gmres_min_n && p.eps >= gmres_min_eps)
        if (const auto L = separable_log_part(p, n, variant)) {
            Eigen::SparseMatrix<double> P(n, n);
            P.setIdentity();
            P -= (p.kl / p.mu) * Eigen::SparseMatrix<double>(L->bottomRows(n));
            if (const auto r = detail::preconditioned_gmres(A, rhs, P)) return r->x;
        }
    return detail::DenseLU(std::move(A)).solve(rhs);
}

// The windowed split's remainder cancels its exact log part L to (3.5 ... 7.7)e-16 of the parts' size in row 0, and
// systematically (always the same sign, and the same at n = 1024, 2048, 4096, whose grids are powers of two apart: the
// changes over n do not see it; measured against the sine-mapped scheme and an independent fit of the undifferentiated
// equation, docs/method.md section 6, round 11). So each row r of M phi carries about split_rounding |(L phi)_r|, which
// reaches phi through the system: delta phi = A^{-1} (split_rounding |L phi|), rows 1..n.
constexpr double split_rounding = 2e-15;

// The relative rounding of a, gamma, e (each as the estimate measures it: a relative, gamma and e relative to
// max(|v|, 1e-3 a)) from the windowed split's cancellation, given the solve's LU.
double windowed_split_rounding(const Eigen::MatrixXd& M, const Eigen::MatrixXd& L, const detail::DenseLU& lu,
                               const Eigen::VectorXd& phi, const ParabolicPunchSolution& s) {
    const int n = static_cast<int>(phi.size());
    const Eigen::VectorXd v = split_rounding * (L * phi).cwiseAbs();
    const Eigen::VectorXd d = lu.solve(v.tail(n)).cwiseAbs();
    const double dP = std::fabs(d(0) / phi(0));  // relative, of P_hat
    const double d_gamma = (v(0) + std::fabs(M.row(0).dot(d))) / std::sqrt(M_PI) + 0.5 * dP * std::fabs(s.rho_gamma);
    const double d_e = (n >= 2 ? d(1) : 0.0) * std::sqrt(2.0 * M_PI) / 4.0 / s.P_hat + dP * std::fabs(s.e_over_a);
    return std::max({0.5 * dP, d_gamma / std::max(std::fabs(s.rho_gamma), 1e-3), d_e / std::max(std::fabs(s.e_over_a), 1e-3)});
}

// The solution from the density phi (phi_1..phi_n) and rho gamma = (M phi)_0/sqrt(pi) (eq 4.5, second).
// kernel_sum: parabolic_indentation_kernel_sum of phi (null: g not computed).
using KernelSum = std::function<double(const Eigen::VectorXd& phi)>;
ParabolicPunchSolution from_density(const KernelTable& kernel, Variant variant, Eigen::VectorXd phi, double rho_gamma,
                                    const KernelSum& kernel_sum) {
    const LayerParameters& p = kernel.parameters();
    const int n = static_cast<int>(phi.size());
    if (!phi.allFinite()) throw NumericalFailure("parabolic punch: the system (4.14) is singular");
    // An elastic layer's kernel is even, so the contact is symmetric: phi_n = 0 for even n (u_n odd in x), gamma = e = 0
    // exactly; what the solve leaves there is rounding (gamma/a up to 6e-13 at kappa = 1, eps = 0.0101, which relative
    // to the estimate's 1e-3 a was its largest part).
    const bool symmetric = !p.viscous();
    if (symmetric)
        for (int k = 1; k < n; k += 2) phi(k) = 0.0;
    ParabolicPunchSolution s;
    s.parameters = p;
    s.n = n;
    s.variant = variant;
    s.scheme = singular_scheme(variant, p, 1.0, Nodes::chebyshev);
    s.P_hat = std::sqrt(M_PI / 2.0) * phi(0);
    if (!(s.P_hat > 0)) throw NumericalFailure("parabolic punch: non-positive force; no contact solution");
    s.rho_gamma = symmetric ? 0.0 : rho_gamma;
    s.e_over_a = (n >= 2 ? phi(1) : 0.0) * std::sqrt(2.0 * M_PI) / 4.0 / s.P_hat;
    s.rho_g0 = kernel_sum ? (M_PI / 4.0 + kernel_sum(phi)) / M_PI : std::nan("");
    s.Phi_series = chebyshev_Phi(phi, s.P_hat);
    set_paper_normalization(s);
    return s;
}

// The thin layer's system in long double (extended_parabolic_system.hpp): M, the solve and (M phi)_0.
ParabolicPunchSolution solve_extended_system(const KernelTable& kernel, int n, bool indentation) {
    const ExtendedMatrix M = extended_parabolic_system_matrix(kernel, n);
    Eigen::Matrix<long double, Eigen::Dynamic, 1> rhs = Eigen::Matrix<long double, Eigen::Dynamic, 1>::Zero(n);
    rhs(0) = sqrtl(0.5L * extended_pi);
    detail::ExtendedSolve solved = detail::solve_extended(ExtendedMatrix::Identity(n, n) - M.bottomRows(n), rhs);
    if (!kernel.parameters().viscous())  // the symmetric contact's exact zeros (from_density), here too
        for (int k = 1; k < n; k += 2) solved.x_extended(k) = 0.0L;
    const long double rho_gamma = M.row(0).dot(solved.x_extended) / sqrtl(extended_pi);
    const KernelSum kernel_sum = [&](const Eigen::VectorXd&) {  // the density in long double
        return extended_parabolic_indentation_kernel_sum(kernel, solved.x_extended);
    };
    return from_density(kernel, Variant::spectral, solved.x, static_cast<double>(rho_gamma), indentation ? kernel_sum : KernelSum());
}

}  // namespace

ParabolicPunchSolution solve_parabolic_orthogonal(const KernelTable& kernel, int n, Variant variant, bool indentation) {
    const LayerParameters& p = kernel.parameters();
    if (parabolic_system_is_extended(p, variant, n)) return solve_extended_system(kernel, n, indentation);
    ForceKernelSamples force;  // kernel samples for g, kept from the assembly
    Eigen::MatrixXd L;         // the windowed split's exact log part (mu < 1), else empty
    const Eigen::MatrixXd M = parabolic_system_matrix(kernel, n, variant, indentation ? &force : nullptr, &L);
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) - M.bottomRows(n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    rhs(0) = std::sqrt(M_PI / 2.0);  // -g_1 with g'(x) = gamma - x (rho = 1)
    std::optional<detail::DenseLU> lu;  // kept for the split's rounding (the windowed split never takes GMRES)
    if (L.size()) lu.emplace(std::move(A));
    const Eigen::VectorXd phi = lu ? lu->solve(rhs) : solve_system(std::move(A), rhs, kernel, variant);
    const KernelSum kernel_sum = [&](const Eigen::VectorXd& v) { return parabolic_indentation_kernel_sum(kernel, v, variant, &force); };
    ParabolicPunchSolution s =
        from_density(kernel, variant, phi, M.row(0).dot(phi) / std::sqrt(M_PI), indentation ? kernel_sum : KernelSum());
    if (lu)  // mu < 1/32 and n < ~64/mu: the kernel grid is capped below the scale mu, the changes over n cannot see it
        s.error_floor = windowed_system_resolves_wake(p, n) ? windowed_split_rounding(M, L, *lu, phi, s)
                                                            : std::numeric_limits<double>::infinity();
    return s;
}

}  // namespace punchkit
