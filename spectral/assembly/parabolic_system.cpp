#include "spectral/assembly/parabolic_system.hpp"
#include "spectral/assembly/spectrum_superposition.hpp"

#include <fftw3.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "spectral/assembly/coefficient_matrices.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/bases/chebyshev.hpp"
#include "spectral/bases/windowed_log.hpp"
#include "spectral/detail/fftw_plan.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"

namespace punchkit {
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

// Windowed split (mu < 1): dF/dxi = -(kl/mu) chi(s) e^s ln|w| + H_w(w), H_w = -dF/dw + (kl/mu) chi e^s ln|w|
// (w = tau - xi, s = w/mu; = G + (kl/mu)[(chi e^s - 1) ln|w| + ln mu], which rounded (kl/mu) ln|w/mu| where H_w ~ 1/w:
// KernelTable::dFdw_pairs). The first part enters as S(xi) = (kl/(mu M)) sum_q c_q phi(cos th_q) sin th_q with
// c = WindowedLogRow::row(psi, chi e^s), projected on v_m by the midpoint rule over Q angles psi_i.
// log_part (may be null): receives the exact log part alone, (n+1) x n (M = remainder/pi + log part).
Eigen::MatrixXd windowed_system_matrix(const KernelTable& kernel, int n, Eigen::MatrixXd* log_part) {
    const LayerParameters& p = kernel.parameters();
    const int Q = grid_size(p, n, false);
    const double k = p.kl / p.mu, at_zero = -windowed_derivative_limit_at_zero(kernel);
    const PairKernelRow hw = [&kernel, k, at_zero, mu = p.mu](int, const double* abs_w, int count, KernelTable::Pair* out) {
        kernel.dFdw_pairs(abs_w, count, out);  // a row at a time: the lookups and the recurrences interleaved
        for (int t = 0; t < count; ++t) {
            const double d = abs_w[t], l = d == 0.0 ? 0.0 : std::log(d);
            out[t].plus = d == 0.0 ? at_zero : k * windowed_exp(d / mu) * l - out[t].plus;
            out[t].minus = d == 0.0 ? at_zero : k * windowed_exp(-d / mu) * l - out[t].minus;
        }
    };
    Eigen::MatrixXd M = kernel_coefficient_matrix(hw, n + 1, n, Q) / M_PI;
    WindowedLogRow fine(windowed_log_size(p, n));
    const int m = fine.size();
    const std::vector<double>& th = fine.angles();
    std::vector<double> y(m), Y(m), col(Q), colc(Q), sin_th(m);
    for (int q = 0; q < m; ++q) sin_th[q] = std::sin(th[q]);
    const FftwPlan to_sin([&] { return fftw_plan_r2r_1d(m, y.data(), Y.data(), FFTW_RODFT10, FFTW_ESTIMATE); });
    const FftwPlan to_cos([&] { return fftw_plan_r2r_1d(Q, col.data(), colc.data(), FFTW_REDFT10, FFTW_ESTIMATE); });
    Eigen::MatrixXd T(Q, n);  // S(xi_i) = sum_n T_in phi_n
    auto h1 = [mu = p.mu](double w) { return windowed_exp(w / mu); };
    for (int i = 0; i < Q; ++i) {
        const std::vector<double>& c = fine.row(M_PI * (i + 0.5) / Q, h1, log_window_support * p.mu);
        for (int q = 0; q < m; ++q) y[q] = c[q] * sin_th[q];
        to_sin.execute();  // Y_{n-1} = 2 sum_q y_q sin(n th_q)
        for (int j = 1; j <= n; ++j) T(i, j - 1) = (k / m) * std::sqrt(2.0 / M_PI) * 0.5 * Y[j - 1];
    }
    Eigen::MatrixXd L(n + 1, n);
    for (int j = 0; j < n; ++j) {  // project S on v_m: (pi/Q) sum_i v_m(psi_i) T_ij
        for (int i = 0; i < Q; ++i) col[i] = T(i, j);
        to_cos.execute();  // colc_m = 2 sum_i col_i cos(m psi_i)
        for (int r = 0; r <= n; ++r) L(r, j) = (M_PI / Q) * (r == 0 ? 1.0 / std::sqrt(M_PI) : std::sqrt(2.0 / M_PI)) * 0.5 * colc[r];
    }
    M += L;
    if (log_part) *log_part = std::move(L);
    return M;
}

// k e^{-xi/mu} Log[phi e^{tau/mu}] is k times E' a E (the separable split's log part, mu >= 1), with intermediate
// sizes large enough that the Bessel tails vanish; all three factors are banded (I_k(1/mu) < 1e-17 I_0 for
// k > ~25 when mu >= 1), so the product is formed sparsely in O(n * band^2) instead of O(n^3).
Eigen::SparseMatrix<double> separable_log_product(int n, double mu) {
    const int pad = 40, mid = n + pad;
    const double z = 1.0 / mu;
    const Eigen::SparseMatrix<double> E = sine_exponential_multiplier_sparse(mid, n, z);
    const Eigen::SparseMatrix<double> a = log_coefficient_matrix_sparse(mid + 1, mid, 1.0);
    const Eigen::SparseMatrix<double> Ep = cosine_exponential_multiplier_sparse(n + 1, mid + 1, z);
    return Ep * (a * E);
}

// The product depends on (n, mu) alone: a sweep solves many cases per mu, each at n and n/2, so it is built once per
// (n, mu) and shared (the same computation, so the same bits). Only up to n = 256 (at most ~0.2 MB an entry).
constexpr int separable_cache_max_n = 256;
std::shared_ptr<const Eigen::SparseMatrix<double>> shared_separable_log_product(int n, double mu) {
    using Product = Eigen::SparseMatrix<double>;
    auto build = [&] { return std::make_shared<const Product>(separable_log_product(n, mu)); };
    if (n > separable_cache_max_n) return build();
    static std::mutex m;
    static std::map<std::pair<int, double>, std::shared_ptr<const Product>> cache;
    return detail::shared_cached(cache, m, std::make_pair(n, mu), build, 256);
}

}  // namespace

bool windowed_system_resolves_wake(const LayerParameters& p, int n) {
    if (!p.viscous() || p.term_count() != 1 || p.mu >= separable_mu_min) return true;
    return grid_size(p, n, false) >= std::ceil(parabolic_points_per_mu / p.mu);
}

std::shared_ptr<const Eigen::SparseMatrix<double>> separable_log_part(const LayerParameters& p, int n, Variant variant) {
    if (variant != Variant::spectral || p.term_count() != 1 || p.mu < separable_mu_min) return nullptr;
    return shared_separable_log_product(n, p.mu);
}

namespace {
// Adds k E' a E to M: the product's non-zeros in place.
void add_separable_log_part(Eigen::MatrixXd& M, int n, double k, double mu) {
    const std::shared_ptr<const Eigen::SparseMatrix<double>> product = shared_separable_log_product(n, mu);
    for (int c = 0; c < product->outerSize(); ++c)
        for (Eigen::SparseMatrix<double>::InnerIterator it(*product, c); it; ++it) M(it.row(), it.col()) += k * it.value();
}

// Samples kept for the kernel moment only up to this grid size (16 MB of them); beyond, the LU dominates anyway.
constexpr int force_samples_max_q = 2048;

// Rows m = 0..n of M (row 0 gives gamma), columns n = 1..n.
Eigen::MatrixXd system_matrix_of(const KernelTable& kernel, int n, Variant variant, ForceKernelSamples* force,
                                 Eigen::MatrixXd* log_part) {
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
    if (p.viscous() && p.mu < separable_mu_min) return windowed_system_matrix(kernel, n, log_part);
    if (force && q <= force_samples_max_q) force->reset(q);
    else force = nullptr;
    // Row i's first q - 2i points are those of the moment's row i (its mirror half): R from the same lookups.
    const PairKernelRow derivative_rows = [&kernel, force](int i, const double* abs_w, int count, KernelTable::Pair* out) {
        const int keep = force ? std::max(0, force->q() - 2 * i) : 0;
        kernel.derivative_regular_pairs(abs_w, count, out, keep ? force->row(i) : nullptr, keep);
    };
    Eigen::MatrixXd M = kernel_coefficient_matrix(derivative_rows, n + 1, n, q);
    M /= M_PI;
    if (p.viscous()) add_separable_log_part(M, n, k, p.mu);
    return M;
}

// A retardation spectrum whose terms all take the separable split (or the paper variant): the regular part's
// coefficient matrix is linear in the kernel, so one 2-D transform of the summed samples (KernelTable sums the
// terms' pairs) serves all terms; only the log parts are per term. Equal to the superposition up to rounding.
Eigen::MatrixXd fused_spectrum_system_matrix(const KernelTable& kernel, int n, Variant variant) {
    const LayerParameters& p = kernel.parameters();
    const int q = variant == Variant::paper ? coefficient_grid_size(n, false) : grid_size(p, n, true);
    Eigen::MatrixXd M = kernel_coefficient_matrix(
        [&kernel, variant](double w) { return variant == Variant::paper ? kernel.G_pair(w) : kernel.derivative_regular_pair(w); },
        n + 1, n, q);
    M /= M_PI;
    for (const ViscousTerm& t : p.terms()) {
        if (variant == Variant::paper) M += (t.kl / t.mu) * log_coefficient_matrix(n + 1, n, t.mu);
        else add_separable_log_part(M, n, t.kl / t.mu, t.mu);
    }
    return M;
}

// A table that depends on one number only, built once and shared: a sweep asks for the same few again and again.
// One cache per call site (each passes its own lambda type).
using SharedTable = std::shared_ptr<const std::vector<double>>;
template <class Key, class Build>
SharedTable shared_table(const Key& key, Build build) {
    static std::mutex m;
    static std::map<Key, SharedTable> cache;
    return detail::shared_cached(cache, m, key, [&] { return std::make_shared<const std::vector<double>>(build()); }, 256);
}

// sin(pi m/(2q)) for m = 0..4q-1: sin(k th_j) = sin(pi k (2j+1)/(2q)) and cos(k th_j) by index, for the
// midpoint angles th_j = pi (j + 1/2)/q, with 4q sines instead of one per (k, j).
SharedTable quarter_angle_sines(int q) {
    return shared_table(q, [q] {
        std::vector<double> t(4 * static_cast<std::size_t>(q));
        for (int m = 0; m < 4 * q; ++m) t[m] = std::sin(M_PI * m / (2.0 * q));
        return t;
    });
}

// (1/pi) int_0^pi phi(cos th) sin(th) Psi(cos th) dth by the midpoint rule on the q angles th_j = pi (j+1/2)/q.
// Psi and the sum in extended precision: on thin layers each Psi_j sums q = 16/eps terms of size ~|ln eps| into g0's
// cancellation (parabolic_punch.cpp, estimate_floors), where double sums moved g by up to 4e-15 |ln 2eps|/(pi a g).
template <class Sum>
double density_moment(const Eigen::VectorXd& phi, const std::vector<double>& th, const std::vector<Sum>& psi,
                      const std::vector<double>& sines) {
    const int q = static_cast<int>(th.size());
    const long period = 4L * q;
    Sum sum = 0.0;
    for (int j = 0; j < q; ++j) {
        double f = 0.0;
        const long step = 2L * j + 1;  // sin((k+1) th_j) = sines[(k+1)(2j+1) mod 4q]
        long m = step;
        for (int k = 0; k < phi.size(); ++k) {
            f += phi(k) * sines[m];
            m += step;
            if (m >= period) m -= period;
        }
        sum += static_cast<Sum>((M_PI / q) * std::sqrt(2.0 / M_PI) * f * sines[step]) * psi[j];
    }
    return static_cast<double>(sum / M_PI);
}

// Psi(tau_j) gets plus = (pi/q) F(x_j - x_i) and Psi(tau_i) minus = (pi/q) F(x_i - x_j) (i >= j, x_j >= x_i), and the
// mirror pair (q-1-i, q-1-j) the same (x_{q-1-k} = -x_k: the same difference to rounding, one lookup for both).
template <class Sum>
void add_mirrored(std::vector<Sum>& psi, int j, int i, double plus, double minus) {
    const int q = static_cast<int>(psi.size());
    psi[j] += plus;
    if (i != j) psi[i] += minus;
    if (i + j != q - 1) {
        psi[q - 1 - i] += plus;
        if (i != j) psi[q - 1 - j] += minus;
    }
}
// The moment on the windowed split (mu < 1): Psi = sum_i (pi/q) F_w(tau - x_i) - kl (pi/M) sum_q Lg^M(tau, x_q)
// h2(tau - x_q), with h2 = chi(s) expm1(s) and F_w = F - kl h2 ln|w| (C^8): windowed_log.hpp.
double windowed_moment(const KernelTable& kernel, const Eigen::VectorXd& phi) {
    const int n = static_cast<int>(phi.size());
    const LayerParameters& p = kernel.parameters();
    const int q = std::max(2 * n + 32, thin_layer_size(p));
    const std::vector<double> th = chebyshev_angles(q), x = chebyshev_nodes(q);
    std::vector<double> psi(q, 0.0), abs_w(q);
    std::vector<KernelTable::Pair> f(q);
    for (int j = 0; 2 * j < q; ++j) {  // a row's band i in [j, q-1-j] at once; its mirror as in the spectral case
        const int count = q - 2 * j;
        for (int t = 0; t < count; ++t) abs_w[t] = x[j] - x[j + t];  // tau_j - x_i >= 0
        kernel.F_pairs(abs_w.data(), count, f.data());
        for (int t = 0; t < count; ++t) {
            const double d = abs_w[t], l = d > 0 ? p.kl * std::log(d) : 0.0;
            const WindowedPair h2 = d > 0 ? windowed_expm1_pair(d / p.mu) : WindowedPair{0.0, 0.0};
            add_mirrored(psi, j, j + t, (M_PI / q) * (f[t].plus - h2.plus * l), (M_PI / q) * (f[t].minus - h2.minus * l));
        }
    }
    WindowedLogRow fine(windowed_log_size(p, n));
    auto h2_reflected = [mu = p.mu](double w) { return windowed_expm1(-w / mu); };
    for (int j = 0; j < q; ++j) {
        const std::vector<double>& c = fine.row(th[j], h2_reflected, log_window_support * p.mu);
        double sum = 0.0;
        for (double v : c) sum += v;
        psi[j] -= p.kl * (M_PI / fine.size()) * sum;
    }
    return density_moment(phi, th, psi, *quarter_angle_sines(q));
}

// folded: Psi + pi ln(2 eps) in place of Psi (the moment then includes P_hat ln(2 eps), density_moment of the
// constant pi being P_hat), so that the two cancel in the sums' precision, not in double after them.
template <class Sum>
double spectral_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, const ForceKernelSamples* force,
                       bool folded = false) {
    const int n = static_cast<int>(phi.size());
    const LayerParameters& p = kernel.parameters();
    // Spectral: Psi = sum_i (pi/q) F_reg(tau - x_i) + kl [pi ln 2 - pi e^{tau/mu} L(tau)], where
    // L(tau) = I_0 ln 2 + 2 sum_k (-1)^k I_k T_k(tau)/k is the log potential of e^{-x/mu} (exact),
    // and F_reg = R - ln eps (KernelTable::regular_pair). Psi is analytic: Gauss rules converge fast.
    const int q = grid_size(p, n, true);  // the assembly's grid (system_matrix_of): the same resolution of the kernel
    const std::vector<double> th = chebyshev_angles(q), x = chebyshev_nodes(q);
    const SharedTable shared_sines = quarter_angle_sines(q);
    const std::vector<double>& sines = *shared_sines;
    const double log_eps = std::log(p.eps), h = M_PI / q;
    const bool sampled = force && force->q() == q;
    std::vector<Sum> psi(q, 0.0);
    // x_{q-1-k} = -x_k, so the pair (j, i) and its mirror (q-1-i, q-1-j) have the same difference (to
    // rounding): one lookup serves both.
    for (int j = 0; j < q; ++j)
        for (int i = j; i + j <= q - 1; ++i) {
            const KernelTable::Pair r = sampled ? force->at(j, i) : kernel.regular_pair(x[j] - x[i]);  // x_j >= x_i
            add_mirrored(psi, j, i, h * (r.plus - log_eps), h * (r.minus - log_eps));
        }
    for (const ViscousTerm& t : p.terms()) {
        const double z = 1.0 / t.mu;
        const SharedTable shared_b = shared_table(z, [z] { return exponential_chebyshev_coefficients(60, z); });
        const std::vector<double>& b = *shared_b;  // e^{-x/mu}
        const long period = 4L * q;
        const double i0_minus_one = bessel_i0_minus_one(z);
        for (int j = 0; j < q; ++j) {
            double S = 0.0;  // L - I_0 ln 2
            const long step = 2L * j + 1;  // cos(m th_j) = sin(pi (m (2j+1) + q)/(2q))
            long a = q + step;
            if (a >= period) a -= period;
            for (int m = 1; m < 60; ++m) {
                S += b[m] * sines[a] / m;
                a += step;
                if (a >= period) a -= period;
            }
            psi[j] += t.kl * wake_log_potential(x[j], z, i0_minus_one, S);
        }
    }
    if (folded)  // double pi, as in h = M_PI/q and density_moment: density_moment of it is then P_hat exactly
        for (Sum& v : psi) v += static_cast<Sum>(M_PI) * std::log(static_cast<Sum>(2) * static_cast<Sum>(p.eps));
    return density_moment(phi, th, psi, sines);
}

}  // namespace

bool force_kernel_moment_is_extended(const LayerParameters& p) {
    return long_double_is_wider && p.eps < fine_grid_eps_max && !(p.viscous() && p.mu < separable_mu_min);
}

double parabolic_force_kernel_moment(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant,
                                     const ForceKernelSamples* force) {
    const int n = static_cast<int>(phi.size());
    const LayerParameters& p = kernel.parameters();
    // Linear in the kernel: a spectrum whose terms all split separably takes one pass (the summed regular part,
    // each term's log part below), otherwise one pass per term (spectrum_superposition.hpp).
    bool separable = variant == Variant::spectral;
    for (const ViscousTerm& t : p.terms()) separable = separable && t.mu >= separable_mu_min;
    if (kernel.term_count() > 1 && !separable)
        return superpose_spectrum(kernel, [&](const KernelTable& k) { return parabolic_force_kernel_moment(k, phi, variant); });
    if (variant == Variant::paper) {
        const Eigen::MatrixXd F =
            kernel_coefficient_matrix([&kernel](double w) { return kernel.F_pair(w); }, 1, n, coefficient_grid_size(n, false));
        return std::sqrt(M_PI) * F.row(0).dot(phi) / M_PI;  // int int phi sin F = sqrt(pi) sum F_0n phi_n
    }
    // Extended-precision sums on thin layers (density_moment); above, double sums cost less (the parabolic sweep of
    // eps 0.25 ... 8 computed g at 1.21x the cost without it in long double, 1.14x in double).
    if (p.viscous() && p.mu < separable_mu_min) return windowed_moment(kernel, phi);  // its own cancellation dominates
    return force_kernel_moment_is_extended(p) ? spectral_moment<long double>(kernel, phi, force)
                                              : spectral_moment<double>(kernel, phi, force);
}


bool indentation_kernel_sum_is_folded(const LayerParameters& p, Variant variant) {
    return variant == Variant::spectral && p.terms().size() <= 1 && force_kernel_moment_is_extended(p);
}

double parabolic_indentation_kernel_sum(const KernelTable& kernel, const Eigen::VectorXd& phi, Variant variant,
                                        const ForceKernelSamples* force) {
    const LayerParameters& p = kernel.parameters();
    if (indentation_kernel_sum_is_folded(p, variant)) return spectral_moment<long double>(kernel, phi, force, true);
    return std::sqrt(M_PI / 2.0) * phi(0) * std::log(2.0 * p.eps) + parabolic_force_kernel_moment(kernel, phi, variant, force);
}

Eigen::MatrixXd parabolic_system_matrix(const KernelTable& kernel, int n, Variant variant, ForceKernelSamples* force,
                                        Eigen::MatrixXd* windowed_log_part) {
    if (windowed_log_part) windowed_log_part->resize(0, 0);
    if (kernel.term_count() > 1) {  // one transform for all terms when they all split separably, else one pass per term
        bool separable = true;
        for (const ViscousTerm& t : kernel.parameters().terms()) separable = separable && t.mu >= separable_mu_min;
        if (separable || variant == Variant::paper) return fused_spectrum_system_matrix(kernel, n, variant);
        return superpose_spectrum(kernel, [&](const KernelTable& k) { return system_matrix_of(k, n, variant, nullptr, nullptr); });
    }
    return system_matrix_of(kernel, n, variant, force, windowed_log_part);
}

}  // namespace punchkit
