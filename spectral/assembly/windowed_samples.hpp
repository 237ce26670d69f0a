#pragma once
/// \file windowed_samples.hpp
/// The kernel's samples on a windowed row (mu < 1 on sine-mapped nodes, collocation_matrix.cpp): its log coefficients
/// and its smooth part S = F_s - H ln|v|, directly from the kernel or from a SmoothPartTable.
#include <functional>
#include <vector>

#include "punchkit/kernel.hpp"
#include "punchkit/parameters.hpp"
#include "spectral/bases/taylor_table.hpp"

namespace punchkit::detail {

/// The sample points w_q = l (xf[q] - x) in the calling thread's buffer.
const std::vector<double>& thread_sample_points(const std::vector<double>& xf, double x, double l);

/// A spectrum's log coefficients at the samples w: the windowed terms' (mu_i < separable_mu_min), H_q = sum_i kl_i
/// h(w_q/mu_i) with h = chi expm1 (derivative: (1/mu_i) d/ds[chi expm1]), and the separable terms' (mu_i >=
/// separable_mu_min, split globally as on the Chebyshev nodes: no window, whose exp and expm1 per sample they would
/// cost), E_q = sum_i kl_i expm1(w_q/mu_i) (derivative: (kl_i/mu_i) e^{w_q/mu_i}; from a Chebyshev fit of the sum).
/// Reflected (Hr, Er not null): the same at -w into Hr, Er (windowed_expm1_pair: one window and expm1 for both).
/// power: the derivative's window (windowed_expm1_derivative_pair; 12 for the split derivative rows).
template <bool derivative>
void log_coefficients_at_samples(const std::vector<ViscousTerm>& terms, const std::vector<double>& w, std::vector<double>& H,
                                 std::vector<double>& E, std::vector<double>* Hr = nullptr, std::vector<double>* Er = nullptr,
                                 int power = 8);

/// The smooth part S = F_s(w) - H ln|v| of a windowed row at x (v = xs_q - x, w = l v) at the points xs into s, and the
/// same at -w (v -> -v) into r when r is not null; H, E (and Hr, Er) are left at xs (log_coefficients_at_samples).
void smooth_part_samples(const KernelTable& kernel, double l, double x, const std::vector<ViscousTerm>& terms,
                         const std::vector<double>& xs, double* s, double* r, std::vector<double>& H, std::vector<double>& E,
                         std::vector<double>& Hr, std::vector<double>& Er);

/// The derivative rows' smooth part -G_s(v) - sum_i (kl_i/mu_i) ln mu_i + (sum_windowed kl_i/mu_i - H') ln|v| (with
/// every term windowed: dF/dw - H' ln|v|, the same function by KernelTable::dFdw_values) at the points xs (v = xs_q - x)
/// into s, and at -v into r when r is not null; H', E' (Hr, Er) left at xs. power: the window of H'
/// (windowed_expm1_derivative_pair).
void derivative_smooth_part_samples(const KernelTable& kernel, double x, const std::vector<ViscousTerm>& terms,
                                    const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                                    std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er, int power);

/// per_mu max mu_i / l over the windowed terms (mu_i < separable_mu_min), 0 without one: where their windows reach.
double windowed_reach(const LayerParameters& p, double l, double per_mu);

/// The windowed rows' smooth part S with its log coefficients H and E (smooth_part_samples, as functions of w for one
/// half-length l) on w_j = j h, |w_j| <= 2 l (TaylorTable; H only where a window is, E only with a separable term): a
/// row reads its samples from one point per sample instead of the kernel's lookups, closed forms, windows and
/// logarithm (n m samples from 2 l / h nodes). The step h is the least of
///   step_per_fine_spacing times the fine points' mean spacing 2 l/m: the nodes' rounding is what the samples average
///     (a sample carries that of the nodes around it), so a row must span at least as many nodes as it has fine
///     points where they are sparsest (pi l/m);
///   the kernel's scales: eps/nodes_per_eps (F1 is analytic in |Im w| < 2 eps) and mu_i/nodes_per_mu for a windowed
///     term (the window chi(w/mu) and the e^{w/mu} of the wake),
/// so that the table's own error is below the samples' rounding. Measured (table against direct samples at 2000 points
/// of a row, kappa 1 ... 3, eps 0.01 ... 100, mu 0.01 ... 0.9, kl 1 ... 1e4; tests/test_windowed_samples.cpp): the
/// difference is the samples' rounding (0.35 ... 1.7 times its rms) up to 2x these steps, and rises above it at 4x
/// (3.7 ... 2e5 times in 16 of 18 cases). The samples whose nearest node has a one-sided stencil (|w| > 2 l - 5.5 h)
/// are taken directly.
class SmoothPartTable {
public:
    static constexpr double step_per_fine_spacing = 1.0, nodes_per_eps = 60.0, nodes_per_mu = 300.0;
    /// For the split derivative rows' window chi_12: at 2x the step (mu/300) their table erred by 63 ... 100x the
    /// samples' rounding in 4 of 6 cases (chi_8's: within 1.9x), hence twice the nodes.
    static constexpr double derivative_nodes_per_mu = 600.0;
    SmoothPartTable(const KernelTable& kernel, double l, int m);
    /// The same table of another smooth part with its log coefficients (the derivative rows'): fill(v, s, r, H, E, Hr,
    /// Er) as smooth_part_samples at the points v of the row at x = 0 (H nonzero on |w| <= 3 max mu_i at most).
    using Fill = std::function<void(const std::vector<double>& v, double* s, double* r, std::vector<double>& H,
                                    std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er)>;
    /// per_mu: nodes per mu_i (the derivative rows' window of power 12 is steeper: derivative_nodes_per_mu).
    SmoothPartTable(const LayerParameters& p, double l, int m, const Fill& fill, double per_mu = nodes_per_mu);
    /// J: the table's nodes w_j, |j| <= J, for a fine grid of m points.
    static long half_count(const LayerParameters& p, double l, int m, double per_mu = nodes_per_mu);
    /// Whether `samples` kernel samples (rows x points) are worth a table: its cost is that of ~6 J samples (the
    /// kernel's at J node pairs, the Taylor coefficients of 2 J + 1 nodes), a sample from it ~1/6 of one from the kernel.
    /// Its memory, 128 bytes per node pair for S (and E), is not counted: ~15 MB at mu = 0.01 with chi_12.
    static bool pays(const LayerParameters& p, double l, int m, double samples, double per_mu = nodes_per_mu) {
        return 8.0 * half_count(p, l, m, per_mu) < samples;
    }
    /// smooth_part_samples' S (into s, and at -w into r when not null), H and E (Hr, Er) at the points xs of the row at
    /// x; E (Er) empty without a separable term (then 0). A sample carries the rounding of the nodes around it, so the
    /// samples of the edges' clusters (the zeros denser than the nodes) share theirs: measured on 47 flat cases (kl 1e3
    /// ... 1e4, N = 224, 256, 320, against Chebyshev nodes at N = 4096), the errors' rms is within 12% of the kernel's
    /// own samples' (and of samples from the kernel where the zeros are denser than 2 per node).
    void samples(double x, const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                 std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er) const;
    double step() const noexcept { return s_.step(); }

private:
    double l_;
    Fill fill_;              // the direct samples, for the points read at a one-sided stencil
    TaylorTable s_, h_, e_;  // S; H on |w| <= reach_ (empty: no windowed term); E (empty: no separable term)
    double reach_ = 0.0;
};

}  // namespace punchkit::detail
