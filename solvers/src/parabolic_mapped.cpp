#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "punchkit/errors.hpp"
#include "solvers/src/least_squares.hpp"
#include "solvers/src/parabolic_schemes.hpp"
#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"

namespace punchkit {

// Sine-mapped scheme: the x-derivative of (1/pi) int phi K dxi = g0 + gamma x - x^2/2 at m = ceil(1.5 (n - 1))
// (1.25 above n = 224: sine_mapped_collocation_points) Gauss–Legendre points in c (sine_mapped_derivative_matrix),
// solved in the least-squares sense (Householder QR: least_squares_solve) for the unknowns Phi(x_j) at the interior Gauss–Lobatto
// nodes (Phi(+-1) = 0, eq 4.9) and gamma; g0 from the undifferentiated equation, averaged over (every stride-th of)
// the nodes with the weight of int phi (no edge values involved).
// Square collocation (m = n - 1) stalls at 1.6e-10 at n = 128, kl/mu = 1e4; the oversampled system reaches
// 1.6e-13 there (measured against the orthogonal-polynomial method at n = 2048).
ParabolicPunchSolution solve_parabolic_mapped(const KernelTable& kernel, int n, bool indentation) {
    const double beta = parabolic_sine_map_beta(kernel.parameters());
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    const Eigen::MatrixXd D = sine_mapped_derivative_matrix(kernel, n, beta);
    if (!D.allFinite()) throw NumericalFailure("parabolic punch: non-finite sine-mapped collocation matrix");
    const std::shared_ptr<const SineMappedCollocationRows> rows = sine_mapped_derivative_rows(n, beta);
    const int m = static_cast<int>(rows->c.size());
    Eigen::MatrixXd A(m, n - 1);
    A.leftCols(n - 2) = D.middleCols(1, n - 2);
    A.col(n - 2).setConstant(-1.0);  // gamma
    Eigen::VectorXd rhs(m);
    for (int k = 0; k < m; ++k) rhs(k) = -rows->x[k];
    const Eigen::VectorXd u = detail::least_squares_solve(std::move(A), rhs);
    if (!u.allFinite()) throw NumericalFailure("parabolic punch: the collocation system is singular");
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(n);
    phi.segment(1, n - 2) = u.head(n - 2);
    ParabolicPunchSolution s;
    s.parameters = kernel.parameters();
    s.n = n;
    s.variant = Variant::spectral;
    s.scheme = "sine-mapped";
    s.rho_gamma = u(n - 2);
    double P = 0.0, moment = 0.0;
    for (int j = 0; j < n; ++j) P += g.density_weight(j) * phi(j), moment += g.density_weight(j) * phi(j) * g.x[j];
    s.P_hat = P;
    if (!(s.P_hat > 0)) throw NumericalFailure("parabolic punch: non-positive force; no contact solution");
    s.e_over_a = moment / P;
    s.rho_g0 = std::nan("");
    if (indentation) {
        // With the windowed split every row costs m kernel samples: every stride-th node is enough, g0 is
        // superconvergent (against Chebyshev n = 2048 at n = 128, 256, mu = 0.03 ... 0.3: g to 1e-15 … 6e-15
        // with 32 rows as with all n, BM_HardRegionParabolicSolve). 16 rows from n = 128 (g within 2.4e-14 of 32 rows
        // on 35 audit cases, docs/method.md §6 round 15); below, 32: there 16 rows erred up to 70x more (n = 40).
        const int flat_rows = n >= 128 ? 16 : 32;
        const int stride = mapped_flat_uses_window(kernel.parameters(), 1.0, n) ? std::max(1, n / flat_rows) : 1;
        std::vector<int> at;
        for (int j = stride / 2; j < n; j += stride) at.push_back(j);
        const Eigen::VectorXd lhs = sine_mapped_indentation_rows(kernel, n, at, beta) * phi;
        double sum = 0.0, weight = 0.0;
        for (std::size_t r = 0; r < at.size(); ++r) {
            const int j = at[r];
            sum += g.density_weight(j) * (lhs(r) - s.rho_gamma * g.x[j] + 0.5 * g.x[j] * g.x[j]);
            weight += g.density_weight(j);
        }
        s.rho_g0 = sum / weight;
    }
    s.Phi_series.basis = Series::Basis::mapped_chebyshev;
    s.Phi_series.beta = beta;
    s.Phi_series.coefficients = chebyshev_coefficients_of_legendre_interpolant(g, phi / P);
    set_paper_normalization(s);
    return s;
}

}  // namespace punchkit
