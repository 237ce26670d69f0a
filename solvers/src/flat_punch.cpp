#include "punchkit/flat_punch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "solvers/src/scheme_policy.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/extended_flat_matrix.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "solvers/src/dense_lu.hpp"
#include "solvers/src/doubling.hpp"
#include "solvers/src/estimate_levels.hpp"
#include "punchkit/supported_range.hpp"
#include "punchkit/errors.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "spectral/bases/mapped_log_matrix.hpp"

namespace punchkit {

double FlatPunchSolution::pressure(double x) const {
    if (!(std::fabs(x) < 1.0)) throw InvalidParameter("x", x, "in (-1, 1) (p is singular at the edges)");
    return Phi(x) / std::sqrt(1.0 - x * x);
}

namespace {

// Nodal Phi at g = 1 with the weights of int phi dxi = sum w_j Phi_j and int phi xi dxi = sum wx_j Phi_j, the
// Chebyshev coefficients (in the scheme's variable) of the normalized Phi: the solution's derived quantities.
struct Nodal {
    Eigen::VectorXd phi;
    std::vector<double> w, wx;
    double rcond = 0;
};

FlatPunchSolution from_nodal(const KernelTable& kernel, int n, Variant variant, const Nodal& d,
                             const std::function<std::vector<double>(const Eigen::VectorXd&)>& coefficients) {
    if (!d.phi.allFinite()) throw NumericalFailure("flat punch: the collocation system is singular");
    FlatPunchSolution s;
    s.parameters = kernel.parameters();
    s.n = n;
    s.variant = variant;
    s.condition_estimate = d.rcond;
    double P = 0.0, moment = 0.0;
    for (int j = 0; j < n; ++j) P += d.w[j] * d.phi(j), moment += d.wx[j] * d.phi(j);
    s.P_per_g = P;
    s.e_over_a = moment / P;
    s.Phi_series.coefficients = coefficients(d.phi / P);
    const std::vector<double>& c = s.Phi_series.coefficients;  // in the series' variable, which spans [-1, 1]
    s.sif_left = chebyshev_evaluate(c, -1.0);
    s.sif_right = chebyshev_evaluate(c, 1.0);
    double mn = std::min(s.sif_left, s.sif_right);
    const int samples = 8 * n + 1000;
    for (int i = 0; i <= samples; ++i) mn = std::min(mn, chebyshev_evaluate(c, std::cos(M_PI * i / samples)));
    s.min_Phi = mn;
    return s;
}

std::vector<double> nodal_chebyshev(const Eigen::VectorXd& v) {
    return chebyshev_coefficients(std::vector<double>(v.data(), v.data() + v.size()));
}

FlatPunchSolution solve_once(const KernelTable& kernel, int n, Variant variant, double l, Nodes nodes) {
    Nodal d;
    if (uses_sine_map(variant, kernel.parameters(), l, nodes, n)) {
        const double beta = sine_map_beta(kernel.parameters(), l);
        const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
        const SineMappedGrid& g = *grid;
        const detail::DenseLU lu(sine_mapped_flat_punch_matrix(kernel, n, l, beta));
        d.phi = lu.solve(Eigen::VectorXd::Ones(n));  // g = 1
        d.rcond = lu.rcond();
        NodalQuadrature q = sine_mapped_flat_punch_quadrature(kernel, n, l, beta);  // consistent with the matrix
        d.w = std::move(q.weight), d.wx = std::move(q.moment);
        FlatPunchSolution s = from_nodal(kernel, n, variant, d, [&g](const Eigen::VectorXd& v) {
            return chebyshev_coefficients_of_legendre_interpolant(g, v);
        });
        s.Phi_series.basis = Series::Basis::mapped_chebyshev;
        s.Phi_series.beta = beta;
        s.scheme = "sine-mapped";
        return s;
    }
    if (flat_matrix_is_extended(kernel.parameters(), l, variant, n)) {  // thin, every mu_i >= 1: the entries cancel (rounds 23, 24)
        const detail::ExtendedSolve solved = detail::solve_extended(
            extended_flat_punch_matrix(kernel, n, l), Eigen::Matrix<long double, Eigen::Dynamic, 1>::Constant(n, n));
        d.phi = solved.x, d.rcond = solved.rcond;
    } else {
        const detail::DenseLU lu(flat_punch_matrix(kernel, n, variant, l));
        d.phi = lu.solve(Eigen::VectorXd::Constant(n, static_cast<double>(n)));  // g = 1
        d.rcond = lu.rcond();
    }
    d.w.assign(n, M_PI / n);  // Gauss–Chebyshev, exact for the interpolant
    for (double x : chebyshev_nodes(n)) d.wx.push_back(x * M_PI / n);
    FlatPunchSolution s = from_nodal(kernel, n, variant, d, nodal_chebyshev);
    s.scheme = singular_scheme(variant, kernel.parameters(), l, Nodes::chebyshev);
    return s;
}

// Thin layers (kernel_cancellation_rounding, estimate_levels.hpp): measured (N = 256, the largest change of P and e under
// last-bit changes of eps, kl or kappa, and the scatter over N = 192 ... 384) at kappa = 1, eps = 0.0101: elastic
// 2.3e-10, mu = 10, kl = 100 7.6e-10, mu = 0.05, kl = 100 1.8e-10, mu = kl = 1000 1.2e-10; eps = 0.0311 4e-12; kappa =
// 1.2 and 1.8, eps = 0.0101: 2.7e-13, 1.1e-13 (estimates before: 5.5e-12, 2.3e-11, 5e-12, 2.3e-11, 3.8e-13, 1e-13,
// 1e-13): at most 0.57 times the scale (the case mu = 10, kl = 100).
// The thin elastic layer's matrix in long double (extended_flat_matrix.hpp) takes the same scale with long double's
// unit, 1.1e-19 (round 23, the same measure: kappa 1, 1.2, 1.8, 3, eps 0.0101, 0.0311, 0.1, 0.19: at most 3e-14, at
// kappa = 1, eps = 0.0101, 0.05 times it; elsewhere ~1e-15, below flat_rounding_floor); with viscous terms of mu >= 1
// too (round 24: kappa 1, eps 0.0101, mu 10 ... 1e6, kl 100 ... 1e4 and a three-term spectrum at most 0.08 times it).
constexpr double thin_layer_rounding_safety = 1.2;

// The floor of a solution's scheme: flat_estimate_floor, and on sine-mapped nodes with the windowed split the rounding
// of the kernel samples interpolated from a coarser grid (mapped_kernel_sample_size, collocation_matrix.hpp: at
// kl = 1e3, N = 256 errors of 1.1e-13 ... 2.6e-13 where samples at every fine point gave 5e-15 ... 7e-14).
constexpr double interpolated_samples_floor = 3e-13;
// A thin layer with every mu_i >= 1 on sine-mapped nodes (mapped_separable_uses_fine_grid): the separable split on the
// fine grid, whose log coefficient kl e^{w/mu} - 1 - kl and the regular part cancel terms of size ~kl e^{2 l/mu}
// (collocation_matrix.hpp). Measured (kappa 1, 1.8, 3; eps 0.01 ... 0.19; kl 1e3 ... 1e4, mu 1 ... 10; N = 128 ... 320,
// against Chebyshev nodes at N = 2048): up to 6.9e-12 at mu = 1, kl = 1e4; 2.4e-13 at mu = 3, kl = 1e3; 2.2e-12 at
// mu = 3, kl = 1e4; 1.5e-12 at mu = 10, kl = 1e4: at most 1.2e-16 kl e^{2 l/mu}, hence 2.5 times that.
constexpr double separable_fine_grid_noise = 3e-16;
// The windowed split on the fine grid (mu < 1 on sine-mapped nodes; mapped_flat_uses_window): P and e scatter over
// N = 192 ... 384 by up to 2.2e-16 kl against Chebyshev nodes at N = 4096 (kappa 1.8, eps 0.02, 0.25, 1, mu 0.2 ... 0.9,
// kl 5e3, 1e4: 2.2e-12 at eps = 0.02, mu = 0.5, kl = 1e4; 1e-16 kl at eps = 0.25 and 1, mu = 0.2), where the floor
// 5e-17 kl was below the error at 1 ... 4 of the 6 N in 10 of 24 cases (by up to 2.9x); the kl-sized log part and
// the regular part cancel there. Hence 5e-16 kl.
constexpr double windowed_fine_grid_noise = 5e-16;
// mapped: the solution's nodes are sine-mapped; P: its P_per_g.
double scheme_floor(const KernelTable& kernel, bool mapped, int n, double P, double l, Variant variant) {
    const LayerParameters& p = kernel.parameters();
    const bool interpolated = mapped && mapped_flat_interpolates_kernel(n, p, l);
    double fine_grid = 0.0;  // the fine grid's split (windowed, or separable with every mu_i >= 1)
    if (mapped && p.viscous() && mapped_flat_uses_window(p, l, n))
        fine_grid = has_windowed_term(p) ? windowed_fine_grid_noise * p.total_kl()
                                         : separable_fine_grid_noise * p.total_kl() * std::exp(2.0 * l / p.smallest_mu());
    const double unit = !mapped && flat_matrix_is_extended(p, l, variant, n) ? std::numeric_limits<long double>::epsilon()
                                                                          : std::numeric_limits<double>::epsilon();
    return std::max({flat_estimate_floor(p), interpolated ? interpolated_samples_floor : 0.0, fine_grid,
                     thin_layer_rounding_safety * detail::kernel_cancellation_rounding(p, l, P, unit)});
}
bool is_mapped(const FlatPunchSolution& s) { return s.Phi_series.basis == Series::Basis::mapped_chebyshev; }
double scheme_floor(const KernelTable& kernel, const FlatPunchSolution& s, double l) {
    return scheme_floor(kernel, is_mapped(s), s.n, s.P_per_g, l, s.variant);
}

// half: a solution at n/2 with the same options, if the caller has one (the doubling's previous n): the estimate's
// screen (the same numbers as solving n/2 again: solve_once is a function of its arguments). refine_below:
// screened_estimates.
FlatPunchSolution solve_with_estimate(const KernelTable& kernel, const FlatPunchOptions& opt, const FlatPunchSolution* half,
                                      const std::array<double, 3>& refine_below = {detail::unbounded, detail::unbounded,
                                                                                   detail::unbounded}) {
    if (opt.n < 2 || opt.n > FlatPunchOptions::max_n)
        throw InvalidParameter("n", opt.n, "an integer in [2, " + std::to_string(FlatPunchOptions::max_n) + "]");
    require_solvable(kernel.parameters());
    FlatPunchSolution s = solve_once(kernel, opt.n, opt.variant, opt.half_length, opt.nodes);
    s.error_estimate = s.error_P = s.error_e = s.error_Phi = std::nan("");
    const int min_n = uses_sine_map(opt.variant, kernel.parameters(), opt.half_length, opt.nodes, opt.n / 2) ? 3 : 2;
    const bool mapped = is_mapped(s);
    const bool geometric = opt.variant == Variant::spectral && (mapped || opt.nodes == Nodes::automatic);
    if (!opt.error_estimate || opt.n < 4 || std::max(opt.n / 2, min_n) >= opt.n) return s;
    // Never below the assembly's rounding: two solves agreeing to every digit do not make a result exact
    // (scheme_floor for P, relative, and e, absolute); Phi's is one unit of double precision of max |Phi|.
    const double floor = scheme_floor(kernel, s, opt.half_length);
    std::array<double, 65> x, phi;  // Phi at n on the points where the changes are taken
    double phi_max = 0.0;
    for (int i = 0; i <= 64; ++i) {
        x[i] = std::cos(M_PI * i / 64), phi[i] = s.Phi(x[i]);
        phi_max = std::max(phi_max, std::fabs(phi[i]));
    }
    auto changes_at = [&](int m) {  // P, e, Phi (estimate_levels.hpp)
        const FlatPunchSolution h = half && half->n == m ? *half : solve_once(kernel, m, opt.variant, opt.half_length, opt.nodes);
        double dphi = 0.0;
        for (int i = 0; i <= 64; ++i) dphi = std::max(dphi, std::fabs(phi[i] - h.Phi(x[i])));
        return std::array<double, 3>{std::fabs(s.P_per_g - h.P_per_g) / std::fabs(s.P_per_g), std::fabs(s.e_over_a - h.e_over_a), dphi};
    };
    const std::array<double, 3> e = detail::screened_estimates<3>(
        opt.n, geometric, min_n, {floor, floor, std::numeric_limits<double>::epsilon() * phi_max}, changes_at, refine_below);
    s.error_P = e[0], s.error_e = e[1], s.error_Phi = e[2];
    s.error_estimate = std::max({s.error_P, s.error_e, s.error_Phi});
    return s;
}

}  // namespace

FlatPunchSolution solve_flat_punch(const KernelTable& kernel, const FlatPunchOptions& opt) {
    return solve_with_estimate(kernel, opt, nullptr);
}

double flat_estimate_floor(const LayerParameters& p) { return std::max(flat_rounding_floor, 5e-17 * (1.0 + p.total_kl())); }

FlatPunchSolution solve_flat_punch_to_tolerance(const KernelTable& kernel, double tolerance, FlatPunchOptions o,
                                                int max_n) {
    return detail::solve_doubling_n_reusing_previous(
        o, tolerance, max_n,
        [&](const FlatPunchOptions& opt, const FlatPunchSolution* previous) {
            const double bound = detail::tolerance_refine_factor * tolerance;
            return solve_with_estimate(kernel, opt, previous, {bound, bound, 0.0});  // the tolerance judges P and e
        },
        [](const FlatPunchSolution& s) { return std::max(s.error_P, s.error_e); },
        [&](const FlatPunchSolution& s) {  // or the floor of the scheme 2n takes, if lower: it may reach the tolerance
            const bool next_mapped = uses_sine_map(o.variant, kernel.parameters(), o.half_length, o.nodes, 2 * s.n);
            return std::min(scheme_floor(kernel, s, o.half_length),
                            scheme_floor(kernel, next_mapped, 2 * s.n, s.P_per_g, o.half_length, o.variant));
        });
}

}  // namespace punchkit
