#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/spectrum_superposition.hpp"
#include "spectral/assembly/windowed_samples.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include "spectral/bases/chebyshev.hpp"
#include "spectral/detail/fast_dct.hpp"
#include "spectral/detail/huge_pages.hpp"
#include "spectral/detail/openblas.hpp"
#include "punchkit/errors.hpp"
#include "spectral/detail/parallel_policy.hpp"
#include "spectral/bases/legendre.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/bases/mapped_derivative_rows.hpp"
#include "spectral/bases/mapped_log_matrix.hpp"
#include "spectral/bases/mapped_window_rows.hpp"
#include "spectral/bases/windowed_log.hpp"
#include "spectral/detail/fft_sizes.hpp"

namespace punchkit {

namespace {
using detail::derivative_smooth_part_samples, detail::log_coefficients_at_samples, detail::SmoothPartTable,
    detail::smooth_part_samples, detail::thread_sample_points, detail::windowed_reach;
using detail::power_of_two_at_least;
// The least 2^k {1, 5/4, 3/2, 7/4} (k >= 6) >= m: FFT-friendly (FFTW's codelets for 5 and 7), few distinct sizes for the
// caches keyed by it, at most 25% above m (a power of two: up to 100%, and the fine grid's cost is linear in it).
int quarter_octave_at_least(double m) {
    const int p = power_of_two_at_least(m);
    for (int q : {p * 5 / 8, p * 3 / 4, p * 7 / 8})
        if (q >= std::max(m, 64.0)) return q;
    return p;
}
}  // namespace

int fine_grid_size(int n, double eps, double mu) {
    const double by_mu = mu < separable_mu_min ? std::min(fine_points_per_mu / mu, fine_grid_mu_cap) : 0.0;
    const double m = std::max({2.0 * n, fine_points_per_eps / eps, by_mu});
    return power_of_two_at_least(m);
}

bool uses_fine_grid(const LayerParameters& p, double l) { return p.eps / l < fine_grid_eps_max; }

namespace {

// Adds to row k of A (system A Phi = N g) the fine-grid integral (pi/M) sum_q c_q Phi(x_q) of the
// degree-(n-1) interpolant of the nodal Phi at the M zeros of T_M (M > n, a power of 2, so no fine
// node is a coarse node), as (N/M) r_i with r = I^T c (I the interpolation, by two DCTs per row).
// fill(k, x_fine, theta_fine, c) writes the M samples of row k.
template <class Fill>
void add_fine_rows(int n, int m, Eigen::MatrixXd& A, const Fill& fill) {
    const std::vector<double> thf = chebyshev_angles(m), xf = chebyshev_nodes(m);
    struct Workspace {  // per thread; planned here, outside the parallel region (a failed plan throws)
        std::vector<double> c, v, head, r;
        detail::Dct to_cos, to_nodes;
    };
    std::vector<Workspace> ws(omp_get_max_threads());
    for (Workspace& w : ws) {
        w.c.resize(m), w.v.resize(m), w.head.resize(n), w.r.resize(n);
        w.to_cos = detail::Dct(m, FFTW_REDFT10, w.c.data(), w.v.data());
        w.to_nodes = detail::Dct(n, FFTW_REDFT01, w.head.data(), w.r.data());
    }
#pragma omp parallel if (n >= detail::parallel_min_row_n)
    {
        Workspace& w = ws[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 4)
        for (int k = 0; k < n; ++k) {
            fill(k, xf, thf, w.c);
            w.to_cos.execute();  // v_j = 2 sum_q c_q cos(j psi_q)
            for (int j = 0; j < n; ++j) w.head[j] = 0.5 * w.v[j];
            w.to_nodes.execute();  // r_i = head_0 + 2 sum_j head_j cos(j theta_i)
            for (int i = 0; i < n; ++i) A(k, i) += w.r[i] / m;
        }
    }
}

// K(w) at w = l (x_q - x_k) from a pair lookup at |w|.
template <class Lookup>
double signed_lookup(const Lookup& f, double w) {
    const KernelTable::Pair v = f(std::fabs(w));
    return w >= 0 ? v.plus : v.minus;
}

// The calling thread's windowed log row of size m (planned once per thread and size).
WindowedLogRow& thread_windowed_log_row(int m) {
    thread_local std::unique_ptr<WindowedLogRow> fine;
    if (!fine || fine->size() != m) fine = std::make_unique<WindowedLogRow>(m);
    return *fine;
}

// v[q], or 0 for an empty v: the separable log coefficients E a SmoothPartTable leaves empty without a separable term.
inline double or_zero(const std::vector<double>& v, int q) { return v.empty() ? 0.0 : v[q]; }

// The calling thread's upsampling from the zeros of T_from to those of T_to, and the zeros of T_m (planned or computed
// once per thread and size).
ChebyshevUpsampling& thread_upsampling(int from, int to) {
    thread_local std::unique_ptr<ChebyshevUpsampling> u;
    if (!u || u->from() != from || u->to() != to) u = std::make_unique<ChebyshevUpsampling>(from, to);
    return *u;
}
const std::vector<double>& thread_chebyshev_nodes(int m) {
    thread_local std::vector<double> x;
    if (static_cast<int>(x.size()) != m) x = chebyshev_nodes(m);
    return x;
}

// The smooth part of a fine-grid row, smooth(xs, s, r) at the points xs, at the m fine points xf into c (and its
// reflection, the same at -w, into r when r is not null): directly when coarse >= m, else at the zeros of T_coarse and
// carried to xf by the interpolant (ChebyshevUpsampling). It is the kernel's part (from the kernel, or its table,
// SmoothPartTable): on the scales mu and eps, resolved by the kernel's own grid (mapped_kernel_sample_size), while the
// fine grid's size is set by the edge layer of the interpolated Phi.
template <class Smooth>
void smooth_samples(const std::vector<double>& xf, int coarse, double* c, double* r, const Smooth& smooth) {
    const int m = static_cast<int>(xf.size());
    if (coarse >= m) return smooth(xf, c, r);
    thread_local std::vector<double> sc, sr;
    sc.resize(coarse), sr.resize(r ? coarse : 0);
    smooth(thread_chebyshev_nodes(coarse), sc.data(), r ? sr.data() : nullptr);
    ChebyshevUpsampling& u = thread_upsampling(coarse, m);
    u.apply(sc.data(), c);
    if (r) u.apply(sr.data(), r);
}

// A row's samples at x = cos(theta) and, when `mirror` is not null, the mirrored row's at -x (theta' = pi - theta) in
// the same pass: on the symmetric fine grid (x_{m-1-q} = -x_q) the mirrored row's sample m-1-q is the row's expression
// at v -> -v (Lg^m(-x, -x_q) = Lg^m(x, x_q)), so one kernel stencil (or table point), one window and one log row serve
// both rows.
// put(m, q, own, reflected): the row's sample q and the reflected one (at -w), which is the mirrored row's m-1-q.
struct RowPair {
    double* c;
    double* mirror;  // may be null
    void put(int m, int q, double own, double reflected) const {
        c[q] = own;
        if (mirror) mirror[m - 1 - q] = reflected;
    }
};

// The m fine-grid samples c_q of the windowed split's row at x = cos(theta) (x_q = xf[q], zeros of T_m): the row's
// part beyond the exact -ln|v| is (1/m) sum_q c_q Phi(x_q) (Gauss–Chebyshev in x), with (v = x_q - x, w = l v)
//   c_q = ln(eps/l) + S(v) + E ln l - (H + E) Lg^m(x, x_q),   S = F_s(w) - H ln|v|,
// F_s = F - E ln|w| (KernelTable::F_values with the separable terms split), H, E the windowed and separable log
// coefficients (log_coefficients_at_samples): the windowed log part H ln|v| and the separable E ln|v| integrated
// exactly for the fine interpolant (windowed_log.hpp); S, C^8 on the scale mu, from coarse points (smooth_samples),
// and S, H, E from `table` when not null (SmoothPartTable: one point per sample instead of the kernel's stencil,
// closed forms, window and logarithm). A spectrum in one pass: F_s from one stencil per sample, one log row for all
// terms (the superposition of the terms' samples). The mirrored row too when out.mirror is set (RowPair).
void windowed_row_samples(const KernelTable& kernel, double l, double theta, const std::vector<double>& xf, int coarse,
                          const RowPair& out, const SmoothPartTable* table = nullptr) {
    const LayerParameters& p = kernel.parameters();
    const int m = static_cast<int>(xf.size());
    const bool pair = out.mirror != nullptr;
    const double log_eps = std::log(p.eps / l), log_l = std::log(l), x = std::cos(theta);
    const std::vector<ViscousTerm> terms = p.terms();
    thread_local std::vector<double> H, E, Hr, Er, reflected;
    reflected.resize(pair ? m : 0);
    smooth_samples(xf, coarse, out.c, pair ? reflected.data() : nullptr, [&](const std::vector<double>& xs, double* s, double* r) {
        if (table)
            table->samples(x, xs, s, r, H, E, Hr, Er);
        else
            smooth_part_samples(kernel, l, x, terms, xs, s, r, H, E, Hr, Er);
    });
    if (terms.empty()) {  // elastic: no log coefficient
        for (int q = 0; q < m; ++q) out.put(m, q, out.c[q] + log_eps, pair ? reflected[q] + log_eps : 0.0);
        return;
    }
    if (coarse < m)  // else at xf already
        log_coefficients_at_samples<false>(terms, thread_sample_points(xf, x, l), H, E, pair ? &Hr : nullptr, pair ? &Er : nullptr);
    const std::vector<double>& lg = thread_windowed_log_row(m).log_row(theta);  // Lg^m(x, x_q)
    for (int q = 0; q < m; ++q) {
        const double e = or_zero(E, q), er = or_zero(Er, q);
        out.put(m, q, out.c[q] + log_eps + e * log_l - (H[q] + e) * lg[q],
                pair ? reflected[q] + log_eps + er * log_l - (Hr[q] + er) * lg[q] : 0.0);
    }
}


// The fine-grid derivative rows' window (windowed_derivative_row_samples): chi_8.
constexpr int fine_derivative_window_power = 8;

// The same for the x-derivative of the row (contact zone [-1, 1], v = w): d/dx (1/pi) int phi K dxi beyond the exact
// Cauchy part is -(1/m) sum_q c_q Phi(x_q) with c_q = K_w'(x_q - x), where K' = 1/v + dF/dw, dF/dw = -G + sum_i
// (kl_i/mu_i) ln|v/mu_i| (KernelTable::G), the windowed log part H' ln|v| (H' = sum kl_i h_i', h' = (1/mu) d/ds[chi
// expm1]) and the separable E' ln|v| (E' = sum (kl_i/mu_i) e^{v/mu_i}) integrated exactly:
//   c_q = -G_s(v) - sum_i (kl_i/mu_i) ln mu_i + (sum_windowed kl_i/mu_i - H') ln|v| - (H' + E') Lg^m(x, x_q),
// G_s = G + sum_separable (kl_i/mu_i) expm1(v/mu_i) ln|v| (KernelTable::G_values with the separable terms split); with
// every term windowed c_q = dF/dw - H' ln|v| - H' Lg^m (derivative_smooth_part_samples). The mirrored row too when
// out.mirror is set (RowPair).
void windowed_derivative_row_samples(const KernelTable& kernel, double theta, const std::vector<double>& xf,
                                     const RowPair& out, double exact_reach, const SmoothPartTable* table) {
    const int m = static_cast<int>(xf.size());
    const bool pair = out.mirror != nullptr;
    const std::vector<ViscousTerm> terms = kernel.parameters().terms();
    thread_local std::vector<double> H, E, Hr, Er, g, gr;
    g.resize(m), gr.resize(pair ? m : 0);
    if (table) {
        table->samples(std::cos(theta), xf, g.data(), pair ? gr.data() : nullptr, H, E, Hr, Er);
    } else {
        derivative_smooth_part_samples(kernel, std::cos(theta), terms, xf, g.data(), pair ? gr.data() : nullptr, H, E, Hr,
                                       Er, fine_derivative_window_power);
    }
    if (terms.empty()) {
        for (int q = 0; q < m; ++q) out.put(m, q, g[q], pair ? gr[q] : 0.0);
        return;
    }
    if (exact_reach > 0.0 && window_meets_edge(std::cos(theta), exact_reach)) {  // H's part exact in c (add_exact_edge_windows)
        if (every_term_windowed(kernel.parameters())) {  // no separable E either: no log row to weigh
            for (int q = 0; q < m; ++q) out.put(m, q, g[q], pair ? gr[q] : 0.0);
            return;
        }
        std::fill(H.begin(), H.end(), 0.0);
        if (pair) std::fill(Hr.begin(), Hr.end(), 0.0);
    }
    const std::vector<double>& lg = thread_windowed_log_row(m).log_row(theta);
    for (int q = 0; q < m; ++q)
        out.put(m, q, g[q] - (H[q] + or_zero(E, q)) * lg[q], pair ? gr[q] - (Hr[q] + or_zero(Er, q)) * lg[q] : 0.0);
}

// Windowed split (mu < 1): A_kj = Lg_kj + [fine-grid integral of F_w(l(x_q - x_k)) - kl h ln|x_q - x_k|]_kj,
// F_w = ln(eps/l) + F - kl h ln|v| with h(v) = chi(l v/mu) expm1(l v/mu) (windowed_log.hpp): the windowed
// log part is integrated exactly for the fine interpolant, the C^8 remainder F_w by the fine Gauss rule,
// both on M >= windowed_fine_size points (the remainder on the n coarse nodes erred like (spacing/mu)^10).
void add_windowed_part(const KernelTable& kernel, int n, double l, Eigen::MatrixXd& A) {
    const LayerParameters& p = kernel.parameters();
    const std::vector<double> theta = chebyshev_angles(n);
    const int m = std::max(windowed_fine_size(n, p.mu / l), fine_grid_size(n, p.eps / l, p.mu / l));
    add_fine_rows(n, m, A, [&](int k, const std::vector<double>& xf, const std::vector<double>&, std::vector<double>& c) {
        windowed_row_samples(kernel, l, theta[k], xf, m, RowPair{c.data(), nullptr});
    });
}

// Separable split with the regular part on the fine grid (thin layers: R(w) has structure on the scale
// eps, analytic only in |Im w| < ~2 eps, so the coarse Gauss rule errs like exp(-4 n eps)).
void add_fine_regular_part(const KernelTable& kernel, int n, double l, Eigen::MatrixXd& A) {
    const LayerParameters& p = kernel.parameters();
    const std::vector<double> x = chebyshev_nodes(n);
    const double log_l = std::log(l);
    const int m = fine_grid_size(n, p.eps / l, p.mu / l);
    auto R = [&kernel](double a) { return kernel.regular_pair(a); };
    add_fine_rows(n, m, A, [&](int k, const std::vector<double>& xf, const std::vector<double>&, std::vector<double>& c) {
        for (int q = 0; q < m; ++q) {
            const double w = l * (xf[q] - x[k]);
            const double coef = p.viscous() ? p.kl * std::exp(w / p.mu) - 1.0 - p.kl : -1.0;
            c[q] = signed_lookup(R, w) + log_l * coef;
        }
    });
}

}  // namespace

void require_contact_zone(const KernelTable& kernel, double l) {
    if (!(l > 0 && l <= 1)) throw InvalidParameter("half_length", l, "in (0, 1]");
    if (kernel.w_max() < 2.0 * l) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 half_length");
}

Eigen::MatrixXd flat_punch_matrix(const KernelTable& kernel, int n, Variant variant, double l) {
    if (kernel.term_count() > 1)
        return superpose_spectrum(kernel, [&](const KernelTable& k) { return flat_punch_matrix(k, n, variant, l); });
    require_contact_zone(kernel, l);
    const LayerParameters& p = kernel.parameters();
    const std::vector<double> x = chebyshev_nodes(n);
    Eigen::MatrixXd A = log_operator_matrix(n);
    if (variant == Variant::paper) {
        const double log_eps = std::log(p.eps / l);
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_lookup_n)
        for (int k = 0; k < n; ++k)
            for (int j = k; j < n; ++j) {  // one lookup serves (k, j) and (j, k): w_jk = -w_kj
                const KernelTable::Pair f = kernel.F_pair(l * (x[k] - x[j]));
                A(k, j) += log_eps + f.minus;
                if (j != k) A(j, k) += log_eps + f.plus;
            }
        return A;
    }
    if (p.viscous() && p.mu < separable_mu_min) {
        add_windowed_part(kernel, n, l, A);
        return A;
    }
    // K(l v) = -(1 + kl) ln|v| + kl e^{l v/mu} ln|v| + [R(l v) - (1 + kl) ln l + kl e^{l v/mu} ln l].
    const double log_l = std::log(l);
    const bool fine = uses_fine_grid(p, l);
    // Spectral split: A_kj = (1 + kl - kl e^{(x_j - x_k)/mu}) Lg_kj + R(x_j - x_k).
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_lookup_n)
    for (int k = 0; k < n; ++k)
        for (int j = k; j < n; ++j) {
            const double d = x[k] - x[j];  // = -(x_j - x_k) >= 0
            const KernelTable::Pair r = kernel.regular_pair(l * d);
            double e = 1.0;
            if (p.viscous()) {
                e = std::exp(-l * d / p.mu);  // e^{l (x_j - x_k)/mu}
                A(k, j) *= 1.0 + p.kl - p.kl * e;
                if (j != k) A(j, k) *= 1.0 + p.kl - p.kl / e;
            }
            if (fine) continue;
            A(k, j) += r.minus + log_l * (p.kl * e - 1.0 - p.kl);
            if (j != k) A(j, k) += r.plus + log_l * (p.kl / e - 1.0 - p.kl);
        }
    if (fine) add_fine_regular_part(kernel, n, l, A);
    return A;
}

namespace {

// The log coefficient at w for the viscous terms (one, or a spectrum's):
// sum_i kl_i e^{w/mu_i} - 1 - sum_i kl_i (-1 without terms).
double log_coefficient_at(const std::vector<ViscousTerm>& terms, double w) {
    double s = 0.0, k = 0.0;
    for (const ViscousTerm& t : terms) s += t.kl * std::exp(w / t.mu), k += t.kl;
    return s - 1.0 - k;
}
// At +d and -d (d >= 0), e^{-d/mu} as 1/e^{d/mu}.
KernelTable::Pair log_coefficients(const std::vector<ViscousTerm>& terms, double d) {
    double plus = 0.0, minus = 0.0, k = 0.0;
    for (const ViscousTerm& t : terms) {
        const double e = std::exp(d / t.mu);
        plus += t.kl * e, minus += t.kl * (1.0 / e), k += t.kl;
    }
    return {plus - 1.0 - k, minus - 1.0 - k};
}
// The sine-mapped entry from the log coefficient kl e^{w/mu} - 1 - kl at w = l (x_j - x_k) (e = e^{w/mu}),
// the exact log weight L_kj, the quadrature weight w_j and the regular part R_kj.
double mapped_entry(double coefficient, double L, double w, double R, double log_l) {
    return 0.5 * (coefficient * L + w * (R + log_l * coefficient));
}

// Rows whose nodes lie within edge_band of x = +-1 are up to ~1/n^4 apart in x, so their smooth parts
// (R and the log coefficient, functions of x_k) differ by less than their rounding: the differences,
// which carry the edge value, would be noise. Resampling those parts from a 16-point Chebyshev
// interpolant in x on the band makes their errors a smooth (polynomial) function of x_k.
// Measured at n = 1024, kl = 0: edge-value noise 2.5e-11 -> (see tests).
void resample_edge_rows(const KernelTable& kernel, const SineMappedGrid& g, const Eigen::MatrixXd& L, double l,
                        Eigen::MatrixXd& A) {
    const LayerParameters& p = kernel.parameters();
    const int n = static_cast<int>(g.x.size()), m = 16;
    const double band = 1e-3 * std::min(1.0, p.eps / l), log_l = std::log(l);
    const std::vector<ViscousTerm> terms = p.terms();
    std::vector<double> lambda(m), y(m);  // Chebyshev points of the second kind, barycentric weights
    for (int i = 0; i < m; ++i) lambda[i] = (i % 2 ? -1.0 : 1.0) * (i == 0 || i == m - 1 ? 0.5 : 1.0);
    for (int side : {-1, 1}) {
        for (int i = 0; i < m; ++i) y[i] = side * (1.0 - 0.5 * band * (1.0 - std::cos(M_PI * i / (m - 1))));
        std::vector<int> rows;
        for (int k = 0; k < n; ++k)
            if (1.0 - std::fabs(g.x[k]) < band && (g.x[k] > 0) == (side > 0)) rows.push_back(k);
        if (rows.empty()) continue;
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_lookup_n)
        for (int j = 0; j < n; ++j) {
            double R[16], C[16];
            for (int i = 0; i < m; ++i) {
                const double w = l * (g.x[j] - y[i]);
                const KernelTable::Pair r = kernel.regular_pair(std::fabs(w));
                R[i] = w >= 0 ? r.plus : r.minus;
                C[i] = log_coefficient_at(terms, w);
            }
            for (int k : rows) {
                double num_r = 0, num_c = 0, den = 0;
                int exact = -1;
                for (int i = 0; i < m; ++i) {
                    if (g.x[k] == y[i]) {
                        exact = i;  // a node on the band's grid (x = +-1): no division by zero
                        break;
                    }
                    const double t = lambda[i] / (g.x[k] - y[i]);
                    num_r += t * R[i], num_c += t * C[i], den += t;
                }
                const double r = exact >= 0 ? R[exact] : num_r / den, c = exact >= 0 ? C[exact] : num_c / den;
                A(k, j) = mapped_entry(c, L(k, j), g.weight[j], r, log_l);
            }
        }
    }
}

}  // namespace

namespace {
// max(2n, 16/eps, points_per_mu/mu f, (kl/30)^2) on the zone of half-length l, at most m, to a quarter octave; f = 1:
// the zone's middle (split_derivative_row_sample_size). kl_noise = false: without the kl term (the derivative rows
// from eps = derivative_rows_kl_noise_eps_max).
int kernel_sample_size(int n, const LayerParameters& p, double l, int m, double points_per_mu, bool kl_noise, double f = 1.0) {
    const double mu = p.smallest_mu() / l, eps = p.eps / l, kl = kl_noise ? p.total_kl() / kernel_sample_kl_per_sqrt_point : 0.0;
    const double a = std::max({2.0 * n, fine_points_per_eps / eps, points_per_mu / mu * f, kl * kl});
    return std::min(m, quarter_octave_at_least(a));
}

// Whether the parabolic punch's rows keep the flat rows' (kl/30)^2 samples (derivative_rows_kl_noise_eps_max).
bool parabolic_rows_kl_noise(const LayerParameters& p) { return p.eps < derivative_rows_kl_noise_eps_max; }

// The split derivative rows' samples at the point x: the window's edge (|v| ~ 1.5 ... 2.2 mu) needs the density of
// mapped_derivative_points_per_mu/mu zeros of T_a in the middle (mapped_derivative_sample_size); towards the edges the
// zeros are denser by 1/sqrt(1 - x^2), so a row whose window (|v| <= split_row_margin_per_mu mu) lies where that
// fraction is f = sqrt(1 - y^2), y = max(0, |x| - margin), needs f times as many, rounded up to a quarter octave (the
// other requirements are global: kernel_sample_size with f). Quarter octaves, not only full and full/2: 5 ms less at
// mu = 0.03, N = 256 (53 -> 48 ms, the audit's errors and flags unchanged), for ~30 ms more set-up in a --tol run.
int split_derivative_row_sample_size(int n, const LayerParameters& p, int m, double x) {
    const double y = std::max(0.0, std::fabs(x) - split_row_margin_per_mu * p.smallest_mu());
    const double f = std::sqrt(std::max(0.0, 1.0 - y * y));
    return kernel_sample_size(n, p, 1.0, m, mapped_derivative_points_per_mu, parabolic_rows_kl_noise(p), f);
}
}  // namespace

int mapped_kernel_sample_size(int n, const LayerParameters& p, double l, int m) {
    return kernel_sample_size(n, p, l, m, windowed_fine_points_per_mu, true);
}

int mapped_derivative_sample_size(int n, const LayerParameters& p, int m) {
    return kernel_sample_size(n, p, 1.0, m, mapped_derivative_points_per_mu, parabolic_rows_kl_noise(p));
}

bool derivative_rows_exact_edges(const LayerParameters& p) {
    return has_windowed_term(p) && p.total_kl_over_mu() >= exact_edge_min_kl_over_mu;
}

bool mapped_flat_interpolates_kernel(int n, const LayerParameters& p, double l) {
    if (!mapped_flat_uses_window(p, l, n)) return false;
    const int m = mapped_fine_grid_size(n, p, l);
    return mapped_kernel_sample_size(n, p, l, m) < m;
}

int mapped_fine_grid_size(int n, const LayerParameters& p, double l, bool derivative) {
    const double ratio = p.total_kl_over_mu(), mu = p.smallest_mu();  // a spectrum: the layer of sum kl_i/mu_i
    const double points = derivative ? mapped_fine_points_per_layer : mapped_flat_fine_points_per_layer;
    const double layer = std::min(points * std::sqrt(ratio * l), mapped_fine_grid_cap);
    const int m = std::max(windowed_fine_size(n, mu / l), fine_grid_size(n, p.eps / l, mu / l));
    return std::max(m, derivative ? power_of_two_at_least(layer) : quarter_octave_at_least(layer));
}

bool mapped_separable_uses_fine_grid(const LayerParameters& p, double l, int n) {
    const double eps = p.eps / l;
    return eps < mapped_separable_fine_grid_eps_max && (n <= 0 || n * eps < mapped_separable_fine_grid_n_eps);
}

bool has_windowed_term(const LayerParameters& p) {
    for (const ViscousTerm& t : p.terms())
        if (t.mu < separable_mu_min) return true;
    return false;
}

bool every_term_windowed(const LayerParameters& p) {
    const std::vector<ViscousTerm> terms = p.terms();
    return !terms.empty() && std::all_of(terms.begin(), terms.end(), [](const ViscousTerm& t) { return t.mu < separable_mu_min; });
}

double windowed_derivative_limit_at_zero(const KernelTable& kernel) {
    double at_zero = -kernel.G(0.0);
    for (const ViscousTerm& t : kernel.parameters().terms()) at_zero -= t.kl / t.mu * std::log(t.mu);
    return at_zero;
}

bool mapped_flat_uses_window(const LayerParameters& p, double l, int n) {
    if (!has_windowed_term(p)) return mapped_separable_uses_fine_grid(p, l, n);
    const double mu = p.smallest_mu() / l;
    return mu < mapped_separable_mu_min || p.eps / l < fine_grid_eps_max ||
           std::exp(2.0 / mu) > mapped_separable_noise_ratio * p.total_kl();
}

namespace {

// dgemm from blas_min_product multiply-adds on (below, loading OpenBLAS would cost more than it saves).
constexpr double blas_min_product = 1 << 24;

// The rows' points paired with their mirror images: (k, k') with c_k' = -c_k exactly, k' = -1 for a point without
// one (or its own, c = 0); each point once.
std::vector<std::pair<int, int>> mirrored_pairs(const std::vector<double>& c) {
    std::map<double, int> index;
    for (int k = 0; k < static_cast<int>(c.size()); ++k) index.emplace(c[k], k);
    std::vector<std::pair<int, int>> pairs;
    std::vector<char> done(c.size(), 0);
    for (int k = 0; k < static_cast<int>(c.size()); ++k) {
        if (done[k]) continue;
        const auto it = c[k] == 0.0 ? index.end() : index.find(-c[k]);
        const int partner = it == index.end() || done[it->second] ? -1 : it->second;
        done[k] = 1;
        if (partner >= 0) done[partner] = 1;
        pairs.emplace_back(k, partner);
    }
    return pairs;
}

// A row-blocked product of rows x inner x cols multiply-adds on two threads (parallel_policy.hpp).
bool parallel_product(Eigen::Index rows, Eigen::Index inner, Eigen::Index cols) {
    return rows >= detail::parallel_min_row_n ||
           static_cast<double>(rows) * static_cast<double>(inner) * static_cast<double>(cols) >= detail::parallel_min_multiply_adds;
}

// A = alpha X^T P (column k of X: row k's samples; X overwritten by the fold, product_transposed) in blocks of rows,
// each a single-threaded product: the result does not depend on the thread count (one multi-threaded product differed
// at rounding level between 1 and 2 threads, measured). An even number of blocks of at most 128 rows, set by the rows
// alone: each call packs all of P's halves (16 MB at 16384 x 256), and two threads get equal shares (fixed blocks of
// 128 left the third of 319 rows to one thread).
Eigen::MatrixXd blocked_product_transposed(double alpha, Eigen::MatrixXd& X, const CentrosymmetricMatrix& P, bool blas) {
    const int rows = static_cast<int>(X.cols());
    const int blocks = rows <= 128 ? 1 : 2 * ((rows + 255) / 256), block = (rows + blocks - 1) / blocks;
    Eigen::MatrixXd A(rows, P.cols());
#pragma omp parallel for schedule(dynamic, 1) if (parallel_product(rows, X.rows(), P.cols() / 2))
    for (int k0 = 0; k0 < rows; k0 += block) {
        const int b = std::min(block, rows - k0);
        product_transposed(alpha, X.middleCols(k0, b), P, A.middleRows(k0, b), blas);
    }
    return A;
}

// theta with x(c) = cos theta, from the distance to the nearer edge (the map is odd: -c is at -x).
double mapped_point_angle(const EdgeMap& map, double c) {
    return 0.5 * M_PI * (c >= 0 ? map.one_minus_h(c) : 2.0 - map.one_plus_h(c));
}

// visit(theta_k, k, k') for the points c_k of the map with their mirror images k' (mirrored_pairs; -1: none), in
// parallel (from parallel_min_samples kernel samples, `samples` per row): x_k = cos theta_k (mapped_point_angle).
template <class Visit>
void for_mirrored_points(const EdgeMap& map, const std::vector<double>& c, int samples, const Visit& visit) {
    const std::vector<std::pair<int, int>> pairs = mirrored_pairs(c);
    const int count = static_cast<int>(pairs.size());
    const bool parallel = static_cast<int>(c.size()) >= detail::parallel_min_row_n ||
                          static_cast<double>(c.size()) * samples >= detail::parallel_min_samples;
#pragma omp parallel for schedule(dynamic, 2) if (parallel)
    for (int i = 0; i < count; ++i) {
        const auto [k, partner] = pairs[i];
        visit(mapped_point_angle(map, c[k]), k, partner);
    }
}

// The rows (1/m) sum_q c_kq ell_j(x_q) at the points c_k of the map, from fill(theta_k, x_fine, RowPair) (the mirrored
// point's row in the same call, for_mirrored_points); I: the m x n interpolation of the nodal values to the fine grid,
// folded (folded_lobatto_interpolation_at_chebyshev_zeros).
template <class Fill>
Eigen::MatrixXd fine_rows_on_mapped_nodes(const EdgeMap& map, const std::vector<double>& c, const CentrosymmetricMatrix& I,
                                          const Fill& fill) {
    const int m = static_cast<int>(I.rows()), rows = static_cast<int>(c.size());
    const std::vector<double> xf = chebyshev_nodes(m);
    Eigen::MatrixXd C(m, rows);  // column k: the samples of row k
    detail::advise_huge_pages(C.data(), C.size());
    for_mirrored_points(map, c, m, [&](double theta, int k, int partner) {
        fill(theta, xf, RowPair{C.col(k).data(), partner >= 0 ? C.col(partner).data() : nullptr});
    });
    return blocked_product_transposed(1.0 / m, C, I, static_cast<double>(rows) * m * I.cols() >= blas_min_product);
}

// The fine indices [first, end) of the zeros x_q = cos(pi (q + 1/2)/m) (descending) with |x_q - x| <= d, and a point
// of margin on each side (for the rounding of acos).
std::pair<int, int> fine_window(int m, double x, double d) {
    const double hi = std::min(1.0, x + d), lo = std::max(-1.0, x - d);
    const int first = static_cast<int>(std::floor(m * std::acos(hi) / M_PI - 0.5)) - 1;
    const int end = static_cast<int>(std::ceil(m * std::acos(lo) / M_PI - 0.5)) + 2;
    return {std::clamp(first, 0, m), std::clamp(end, 0, m)};
}

// The split derivative rows' window (windowed_expm1_derivative_pair): with chi (power 8) the remainder is C^7 and did
// not interpolate (1e-12 ... 4e-11); power 16 left a window edge too steep for the fine grid at kl = 10 (2e-8).
constexpr int split_derivative_window_power = 12;

// Windowed rows without separable terms whose smooth part is sampled coarsely: their fine samples split as
// c = U s + w, s the coarse samples of ln(eps/l) + S (U their upsampling to the fine grid) and w = -H Lg^m, nonzero only
// where the window is (|l v| <= window_reach), so a row is (1/m)[s^T (U^T I) + w^T I] (upsampled_lobatto_interpolation):
// a coarse product and one over the window's rows of I, instead of an upsampling and a product over every fine point.
// The windows are packed (row k's fine points [first_k, end_k) from offset_k): an m x rows matrix, nonzero on a few
// percent, was the largest fresh memory of a cold solve (25 MB at n = 256, m = 8192), and a first touch costs ~2 ms
// per MB on this machine (memory.hpp).
struct SplitRows {
    Eigen::MatrixXd smooth;  // coarse x rows
    std::vector<int> first, end;
    std::vector<std::size_t> offset;
    std::unique_ptr<double[]> window;  // row k's values at q = first_k ... end_k - 1 from window[offset_k], each written once

    // The windows of the rows at the points c of the map as split_windowed_row_samples finds them (for_mirrored_points'
    // pairs and angles; a mirrored row's window mirrored), reach as there.
    // exact_reach > 0: the rows whose window (that far) meets an edge get none (add_exact_edge_windows integrates theirs
    // in c).
    SplitRows(int coarse, const EdgeMap& map, const std::vector<double>& c, int m, double reach, double exact_reach)
        : smooth(coarse, static_cast<Eigen::Index>(c.size())), first(c.size()), end(c.size()), offset(c.size() + 1, 0) {
        for (const auto& [k, partner] : mirrored_pairs(c)) {
            const double x = std::cos(mapped_point_angle(map, c[k]));
            const bool exact = exact_reach > 0 && window_meets_edge(x, exact_reach);
            std::tie(first[k], end[k]) = exact ? std::pair{0, 0} : fine_window(m, x, reach);
            if (partner >= 0) first[partner] = m - end[k], end[partner] = m - first[k];
        }
        for (std::size_t k = 0; k < c.size(); ++k) offset[k + 1] = offset[k] + static_cast<std::size_t>(end[k] - first[k]);
        window.reset(new double[offset.back()]);  // not zeroed: every value is written (split_windowed_row_samples)
        detail::advise_huge_pages(smooth.data(), smooth.size());  // fresh memory, written in parallel (huge_pages.hpp)
        detail::advise_huge_pages(window.get(), offset.back());
    }
    double* window_of(int k) { return window.get() + offset[k]; }
};

// Row k at x = cos(theta) and, for partner >= 0, its mirror image at -x (as RowPair: the coarse and the fine grids are
// symmetric) into out, on the windows out holds (SplitRows). derivative: the derivative rows' samples (l = 1; with the
// flatter window of power split_derivative_window_power their smooth part is C^11), else the flat rows' (ln(eps/l) in
// the smooth part).
template <bool derivative>
void split_windowed_row_samples(const KernelTable& kernel, double l, double theta, const std::vector<double>& xf,
                                int k, int partner, SplitRows& out, const SmoothPartTable* table) {
    const LayerParameters& p = kernel.parameters();
    const int m = static_cast<int>(xf.size()), a = static_cast<int>(out.smooth.rows());
    const double x = std::cos(theta), constant = derivative ? 0.0 : std::log(p.eps / l);
    const std::vector<ViscousTerm> terms = p.terms();
    thread_local std::vector<double> r, H, E, Hr, Er, w;
    r.resize(a);
    double* s = out.smooth.col(k).data();
    double* reflected = partner >= 0 ? r.data() : nullptr;
    const std::vector<double>& xs = thread_chebyshev_nodes(a);
    if (table)
        table->samples(x, xs, s, reflected, H, E, Hr, Er);
    else if (derivative)
        derivative_smooth_part_samples(kernel, x, terms, xs, s, reflected, H, E, Hr, Er, split_derivative_window_power);
    else
        smooth_part_samples(kernel, l, x, terms, xs, s, reflected, H, E, Hr, Er);
    for (int q = 0; q < a; ++q) s[q] += constant;
    if (partner >= 0)
        for (int q = 0; q < a; ++q) out.smooth(a - 1 - q, partner) = r[q] + constant;
    const int first = out.first[k], end = out.end[k];  // fine_window at x (SplitRows); the mirror's is [m - end, m - first)
    if (end <= first) return;  // an edge row whose window is exact in c (add_exact_edge_windows)
    w.resize(end - first);
    for (int q = first; q < end; ++q) w[q - first] = l * (xf[q] - x);
    log_coefficients_at_samples<derivative>(terms, w, H, E, partner >= 0 ? &Hr : nullptr, partner >= 0 ? &Er : nullptr,
                                            derivative ? split_derivative_window_power : 8);
    const std::vector<double>& lg = thread_windowed_log_row(m).log_row(theta);  // Lg^m(x, x_q)
    double* own = out.window_of(k);
    for (int q = first; q < end; ++q) own[q - first] = -H[q - first] * lg[q];
    if (partner < 0) return;
    double* mirrored = out.window_of(partner);  // fine point m - 1 - q, stored from m - end
    for (int q = first; q < end; ++q) mirrored[end - 1 - q] = -Hr[q - first] * lg[q];
}

// At least `size` doubles of v, growing it by at least half when it grows.
double* grown(std::vector<double>& v, std::size_t size) {
    if (v.size() < size) v.resize(std::max(size, v.size() + v.size() / 2));
    return v.data();
}

// (1/m)[S^T P + W^T I] in blocks of rows (each single-threaded: the result does not depend on the thread count). The
// smooth part as blocked_product_transposed (with 16 rows a call, the packing of P had cost 1/3 of the product), the
// window's in blocks of 16 over the union of the block's windows (zeros between).
Eigen::MatrixXd split_rows_product(SplitRows& s, const CentrosymmetricMatrix& P, const CentrosymmetricMatrix& I, bool blas) {
    const int rows = static_cast<int>(s.smooth.cols()), m = static_cast<int>(I.rows());
    constexpr int block = 16;
    Eigen::MatrixXd A = blocked_product_transposed(1.0 / m, s.smooth, P, blas);
    // Blocks of up to 16 consecutive rows whose windows overlap: a group's rows near both edges (split_rows_on_mapped_nodes)
    // would otherwise share one block whose union is every fine point.
    std::vector<std::array<int, 4>> blocks;  // first row, rows, [lo, hi)
    for (int k = 0; k < rows; ++k) {
        if (blocks.empty() || blocks.back()[1] == block || s.first[k] >= blocks.back()[3] || s.end[k] <= blocks.back()[2]) {
            blocks.push_back({k, 1, s.first[k], s.end[k]});
            continue;
        }
        std::array<int, 4>& b = blocks.back();
        ++b[1], b[2] = std::min(b[2], s.first[k]), b[3] = std::max(b[3], s.end[k]);
    }
#pragma omp parallel for schedule(dynamic, 1) if (rows >= detail::parallel_min_row_n)
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const auto [k0, b, lo, hi] = blocks[i];
        if (hi <= lo) continue;
        const int h = hi - lo;
        // the block's windows on [lo, hi), zeros between, in a buffer that only grows (`grown`: an exact resize per
        // block would take fresh pages each time it grew by a little)
        thread_local std::vector<double> w;
        double* wb = grown(w, static_cast<std::size_t>(h) * b);
        std::fill_n(wb, static_cast<std::size_t>(h) * b, 0.0);
        for (int k = k0; k < k0 + b; ++k)
            std::copy_n(s.window_of(k), s.end[k] - s.first[k], wb + static_cast<std::size_t>(k - k0) * h + (s.first[k] - lo));
        add_rows_product_transposed(1.0 / m, Eigen::Map<const Eigen::MatrixXd>(wb, h, b), lo, I, A.middleRows(k0, b), blas);
    }
    return A;
}

// Where the windows of the derivative rows' chi_12 (power 12) and the others' chi_8 are below 1e-21 of their peak
// (chi_12(2.1) = 2e-25, chi_8(2.5) = 1e-26, times the derivative's slope and e^s): the support the rows' exact window
// parts take (add_exact_edge_windows), and which rows do (window_meets_edge).
double exact_window_reach(const LayerParameters& p, double l, int power) {
    return windowed_reach(p, l, power == 12 ? 2.1 : 2.5);
}

// The windowed log part of the rows at the points c of the grid g whose window (exact_window_reach) meets an edge, exact
// in c (mapped_window_rows.hpp), added to A: on the fine grid in x it converged only algebraically in the grid's size
// for them. H as log_coefficients_at_samples (power: the window), at w = l v; a row and its mirror image in one pass.
template <bool derivative>
void add_exact_edge_windows(const KernelTable& kernel, double l, const SineMappedGrid& g, const std::vector<double>& c,
                            int power, Eigen::MatrixXd& A) {
    const std::vector<ViscousTerm> terms = kernel.parameters().terms();
    const double reach = exact_window_reach(kernel.parameters(), l, power);
    double scale = HUGE_VAL;  // the finest window's scale in x (a spread spectrum: panels on it over the widest reach)
    for (const ViscousTerm& t : terms)
        if (t.mu < separable_mu_min) scale = std::min(scale, t.mu / l);
    std::vector<std::pair<int, int>> edge;
    for (const auto& [k, partner] : mirrored_pairs(c))
        if (window_meets_edge(std::cos(mapped_point_angle(g.map, c[k])), reach)) edge.emplace_back(k, partner);
    const int n = static_cast<int>(g.c.size()), count = static_cast<int>(edge.size());
    const WindowCoefficient H = [&](const std::vector<double>& v, std::vector<double>& h, std::vector<double>* reflected) {
        thread_local std::vector<double> w, E, Er;
        w.resize(v.size());
        for (std::size_t q = 0; q < v.size(); ++q) w[q] = l * v[q];
        log_coefficients_at_samples<derivative>(terms, w, h, E, reflected, reflected ? &Er : nullptr, power);
    };
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 2 * count);  // columns 2i, 2i + 1: edge row i and its mirror image (Legendre basis)
#pragma omp parallel for schedule(dynamic, 1) if (count >= 8)  // a pair: some hundred points x n
    for (int i = 0; i < count; ++i)
        exact_window_log_moments(g, c[edge[i].first], reach, scale, H, B.col(2 * i).data(),
                                 edge[i].second >= 0 ? B.col(2 * i + 1).data() : nullptr);
    Eigen::MatrixXd R(2 * count, n);
    detail::product_transposed(1.0, B, *lobatto_transform(g), R, 2.0 * count * n * n >= blas_min_product);
    for (int i = 0; i < count; ++i) {
        A.row(edge[i].first) += R.row(2 * i);
        if (edge[i].second >= 0) A.row(edge[i].second) += R.row(2 * i + 1);
    }
}

// The split rows at the points c of the map (SplitRows), in groups of one coarse sample count coarse_at(x)
// (split_derivative_row_sample_size, or one count for all), each group's coarse samples, windows and two products. I: the m x n interpolation of the
// nodal values to the fine grid (of the grid (n, beta) whose map is `map`), folded.
template <bool derivative, class CoarseAt>
Eigen::MatrixXd split_rows_on_mapped_nodes(const KernelTable& kernel, double l, const SineMappedGrid& g, const CentrosymmetricMatrix& I,
                                           const CoarseAt& coarse_at, double reach, const std::vector<double>& c,
                                           bool exact_edges, const SmoothPartTable* table = nullptr) {
    const EdgeMap& map = g.map;
    const int power = derivative ? split_derivative_window_power : 8;
    const int m = static_cast<int>(I.rows()), n = static_cast<int>(I.cols());
    std::map<int, std::vector<int>> groups;  // coarse sample count -> the points (indices into c)
    for (int k = 0; k < static_cast<int>(c.size()); ++k) groups[coarse_at(map.x(c[k]))].push_back(k);
    const std::vector<double> xf = chebyshev_nodes(m);
    Eigen::MatrixXd A(c.size(), n);
    for (const auto& [coarse, index] : groups) {
        const int count = static_cast<int>(index.size());
        std::vector<double> at(count);
        for (int r = 0; r < count; ++r) at[r] = c[index[r]];
        SplitRows s(coarse, map, at, m, reach, exact_edges ? exact_window_reach(kernel.parameters(), l, power) : 0.0);
        for_mirrored_points(map, at, coarse, [&](double theta, int k, int partner) {
            split_windowed_row_samples<derivative>(kernel, l, theta, xf, k, partner, s, table);
        });
        const Eigen::MatrixXd rows = split_rows_product(s, *upsampled_lobatto_interpolation(n, map.beta, m, coarse), I,
                                                        static_cast<double>(count) * m * n >= blas_min_product);
        for (int r = 0; r < count; ++r) A.row(index[r]) = rows.row(r);
    }
    if (exact_edges) add_exact_edge_windows<derivative>(kernel, l, g, c, power, A);
    return A;
}

// Every term windowed (mu_i < separable_mu_min): no separable log coefficient E. Then per_mu max mu_i / l, else 0:
// 3 for the flat rows' window (chi_8(3) = e^-256; windowed_log.hpp cuts it there), 2.5 for the derivative rows'
// chi_12 (e^-459 at 2.5: nothing a double sum of O(1) terms can hold).
double window_reach(const LayerParameters& p, double l, double per_mu) {
    return every_term_windowed(p) ? windowed_reach(p, l, per_mu) : 0.0;
}

// Windowed split on the sine-mapped nodes (mu < 1): A_kj = -(1/2) L_kj h'_j + (1/m) sum_q c_kq ell_j(x_q), the exact
// -ln|v| in c and the rest on the fine Chebyshev grid in x (windowed_row_samples), where the coarse nodal Phi is
// carried by its Lobatto interpolant ell_j in c: the fine grid resolves the scale mu, the mapped nodes the edge layer.
// m: the fine grid, one for all terms of a spectrum (their superposition is exact for one discretization).
// rows: the matrix's rows at these nodes; coarse: the kernel samples per row (0: mapped_kernel_sample_size).
Eigen::MatrixXd windowed_sine_mapped_flat_punch_rows(const KernelTable& kernel, int n, double l, double beta, int m,
                                                     const std::vector<int>& rows, int coarse = 0) {
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    const std::shared_ptr<const Eigen::MatrixXd> L = sine_mapped_log_matrix(n, beta);
    const std::shared_ptr<const CentrosymmetricMatrix> I = folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    if (coarse == 0) coarse = mapped_kernel_sample_size(n, kernel.parameters(), l, m);
    std::vector<double> at;
    for (int k : rows) at.push_back(g.c[k]);
    const double reach = window_reach(kernel.parameters(), l, 3.0);
    const double samples = static_cast<double>(rows.size()) * std::min(coarse, m);
    const std::unique_ptr<const SmoothPartTable> table =
        SmoothPartTable::pays(kernel.parameters(), l, m, samples) ? std::make_unique<const SmoothPartTable>(kernel, l, m) : nullptr;
    Eigen::MatrixXd A;
    if (coarse < m && reach > 0) {  // SplitRows, every row at `coarse` (the local density is the derivative rows' only:
        // their measured 144/mu; the flat rows' 48/mu was measured for the middle and is kept for every row)
        A = split_rows_on_mapped_nodes<false>(kernel, l, g, *I, [coarse](double) { return coarse; }, reach, at, false, table.get());
    } else {
        A = fine_rows_on_mapped_nodes(g.map, at, *I,
                                      [&](double theta, const std::vector<double>& xf, const RowPair& c) {
            windowed_row_samples(kernel, l, theta, xf, coarse, c, table.get());  // a spectrum: every term in one pass
        });
    }
    for (int j = 0; j < n; ++j) A.col(j) -= 0.5 * g.dh[j] * (*L)(rows, j);
    return A;
}

// windowed: every term of the spectrum (and its elastic part) on the fine grid m, as soon as one term has mu < 1.
// Separable (every term mu >= 1): one pass for all terms of a spectrum (the log coefficient and the regular part
// are sums over the terms).
Eigen::MatrixXd mapped_flat_punch_matrix_of(const KernelTable& kernel, int n, double l, double beta, int m,
                                                       bool windowed) {
    const LayerParameters& p = kernel.parameters();
    if (windowed) {
        std::vector<int> all(n);
        std::iota(all.begin(), all.end(), 0);
        return windowed_sine_mapped_flat_punch_rows(kernel, n, l, beta, m, all);
    }
    const std::vector<ViscousTerm> terms = p.terms();
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    const std::shared_ptr<const Eigen::MatrixXd> L = sine_mapped_log_matrix(n, beta);
    const double log_l = std::log(l);
    Eigen::MatrixXd A(n, n);
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_lookup_n)
    for (int k = 0; k < n; ++k)
        for (int j = k; j < n; ++j) {  // x ascending: d = x_j - x_k >= 0
            const double d = l * (g.x[j] - g.x[k]);
            const KernelTable::Pair r = kernel.regular_pair(d), c = log_coefficients(terms, d);
            A(k, j) = mapped_entry(c.plus, (*L)(k, j), g.weight[j], r.plus, log_l);
            if (j != k) A(j, k) = mapped_entry(c.minus, (*L)(j, k), g.weight[k], r.minus, log_l);
        }
    resample_edge_rows(kernel, g, *L, l, A);
    for (int j = 0; j < n; ++j) A.col(j) *= g.dh[j];  // density Phi h' in c
    return A;
}
}  // namespace

Eigen::MatrixXd sine_mapped_flat_punch_matrix(const KernelTable& kernel, int n, double l, double beta) {
    require_contact_zone(kernel, l);
    const LayerParameters& p = kernel.parameters();
    const int m = mapped_fine_grid_size(n, p, l);
    const bool windowed = mapped_flat_uses_window(p, l, n);
    // A spectrum in one pass: summed log coefficients (separable) or summed fine-grid samples (windowed).
    return mapped_flat_punch_matrix_of(kernel, n, l, beta, m, windowed);
}

namespace {
// The rows of sine_mapped_flat_punch_matrix at the nodes `rows` (checked); with the windowed split on the fine grid m
// with `coarse` kernel samples per row (0: mapped_kernel_sample_size), else the matrix's own.
Eigen::MatrixXd mapped_flat_rows(const KernelTable& kernel, int n, const std::vector<int>& rows, double l, double beta,
                                 int m, int coarse) {
    for (int k : rows)
        if (k < 0 || k >= n)
            throw std::invalid_argument("sine_mapped_flat_punch_rows / sine_mapped_indentation_rows: row index out of range");
    if (!mapped_flat_uses_window(kernel.parameters(), l, n)) return sine_mapped_flat_punch_matrix(kernel, n, l, beta)(rows, Eigen::all);
    require_contact_zone(kernel, l);
    return windowed_sine_mapped_flat_punch_rows(kernel, n, l, beta, m, rows, coarse);
}

// Whether sine_mapped_derivative_matrix takes the fine grid (and its interpolation matrix).
bool derivative_rows_use_fine_grid(const LayerParameters& p, int n) {
    return has_windowed_term(p) || mapped_separable_uses_fine_grid(p, 1.0, n);
}
}  // namespace

Eigen::MatrixXd sine_mapped_flat_punch_rows(const KernelTable& kernel, int n, const std::vector<int>& rows,
                                            double l, double beta) {
    return mapped_flat_rows(kernel, n, rows, l, beta, mapped_fine_grid_size(n, kernel.parameters(), l), 0);
}

Eigen::MatrixXd sine_mapped_indentation_rows(const KernelTable& kernel, int n, const std::vector<int>& rows, double beta) {
    const LayerParameters& p = kernel.parameters();
    const int own = mapped_fine_grid_size(n, p, 1.0), derivative = mapped_fine_grid_size(n, p, 1.0, true);
    const int m = derivative_rows_use_fine_grid(p, n) && derivative >= own ? derivative : own;
    return mapped_flat_rows(kernel, n, rows, 1.0, beta, m,
                            kernel_sample_size(n, p, 1.0, m, windowed_fine_points_per_mu, parabolic_rows_kl_noise(p)));
}

NodalQuadrature sine_mapped_flat_punch_quadrature(const KernelTable& kernel, int n, double l, double beta) {
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    NodalQuadrature r;
    if (!mapped_flat_uses_window(kernel.parameters(), l, n)) {
        for (int j = 0; j < n; ++j) r.weight.push_back(grid->density_weight(j)), r.moment.push_back(grid->density_weight(j) * grid->x[j]);
        return r;
    }
    const int m = mapped_fine_grid_size(n, kernel.parameters(), l);
    const std::shared_ptr<const CentrosymmetricMatrix> I = folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    const std::vector<double> x = chebyshev_nodes(m);  // the fine grid of the matrix's rows
    Eigen::VectorXd column(m);
    for (int j = 0; j < n; ++j) {
        I->column(j, column.data());
        r.weight.push_back(M_PI / m * column.sum());
        r.moment.push_back(M_PI / m * column.dot(Eigen::Map<const Eigen::VectorXd>(x.data(), m)));
    }
    return r;
}

namespace {
// The derivative rows' smooth part (derivative_smooth_part_samples with the window of `power`) as a table on the fine
// grid m, where `samples` of them pay for it (SmoothPartTable::pays), else null.
std::unique_ptr<const SmoothPartTable> derivative_smooth_part_table(const KernelTable& kernel, int m, double samples, int power) {
    const double per_mu = power == split_derivative_window_power ? SmoothPartTable::derivative_nodes_per_mu
                                                                 : SmoothPartTable::nodes_per_mu;
    if (!SmoothPartTable::pays(kernel.parameters(), 1.0, m, samples, per_mu)) return nullptr;
    return std::make_unique<const SmoothPartTable>(
        kernel.parameters(), 1.0, m,
        [&kernel, power](const std::vector<double>& v, double* s, double* r, std::vector<double>& H, std::vector<double>& E,
                         std::vector<double>& Hr, std::vector<double>& Er) {
            derivative_smooth_part_samples(kernel, 0.0, kernel.parameters().terms(), v, s, r, H, E, Hr, Er, power);
        },
        per_mu);
}

// Windowed split (mu < 1): D_kj = (1/2) h'_j C_kj - (1/m) sum_q c'_kq ell_j(x_q), the exact Cauchy part of -ln|v| in c
// and the rest on the fine grid (windowed_derivative_row_samples), as windowed_sine_mapped_flat_punch_rows; the smooth
// part from a table where it pays (derivative_smooth_part_table).
Eigen::MatrixXd windowed_sine_mapped_derivative_matrix(const KernelTable& kernel, int n, double beta, int m) {
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const std::shared_ptr<const SineMappedCollocationRows> rows = sine_mapped_derivative_rows(n, beta);
    const std::shared_ptr<const CentrosymmetricMatrix> I = folded_lobatto_interpolation_at_chebyshev_zeros(n, beta, m);
    const int coarse = mapped_derivative_sample_size(n, kernel.parameters(), m);
    const double reach = window_reach(kernel.parameters(), 1.0, 2.5);
    const bool split = coarse < m && reach > 0;  // SplitRows
    const std::unique_ptr<const SmoothPartTable> table = derivative_smooth_part_table(
        kernel, m, static_cast<double>(rows->c.size()) * std::min(coarse, m),
        split ? split_derivative_window_power : fine_derivative_window_power);
    Eigen::MatrixXd D;
    if (split) {
        const auto coarse_at = [&](double x) { return split_derivative_row_sample_size(n, kernel.parameters(), m, x); };
        D = -split_rows_on_mapped_nodes<true>(kernel, 1.0, *grid, *I, coarse_at, reach, rows->c,
                                              derivative_rows_exact_edges(kernel.parameters()), table.get());
    } else {
        const double edge_reach = derivative_rows_exact_edges(kernel.parameters())
                                      ? exact_window_reach(kernel.parameters(), 1.0, fine_derivative_window_power)
                                      : 0.0;
        D = fine_rows_on_mapped_nodes(grid->map, rows->c, *I,
                                      [&](double theta, const std::vector<double>& xf, const RowPair& c) {
            windowed_derivative_row_samples(kernel, theta, xf, c, edge_reach, table.get());
        });
        if (edge_reach > 0) add_exact_edge_windows<true>(kernel, 1.0, *grid, rows->c, fine_derivative_window_power, D);
        D = -D;
    }
    for (int j = 0; j < n; ++j) D.col(j) += 0.5 * grid->dh[j] * rows->cauchy.col(j);
    return D;
}


Eigen::MatrixXd mapped_derivative_matrix_of(const KernelTable& kernel, int n, double beta, int fine, bool windowed) {
    if (windowed) return windowed_sine_mapped_derivative_matrix(kernel, n, beta, fine);
    const LayerParameters& p = kernel.parameters();
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    const std::shared_ptr<const SineMappedCollocationRows> rows = sine_mapped_derivative_rows(n, beta);
    const int m = static_cast<int>(rows->c.size());
    const std::vector<ViscousTerm> terms = p.terms();  // one pass for all terms of a spectrum
    Eigen::MatrixXd D(m, n);
#pragma omp parallel for schedule(dynamic, 8) if (n >= detail::parallel_min_lookup_n)
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < n; ++j) {
            const double w = g.x[j] - rows->x[k];
            const KernelTable::Pair hp = kernel.derivative_regular_pair(std::fabs(w));
            double a = 0.0, k_total = 0.0, da = 0.0, dr = -(w >= 0 ? hp.plus : hp.minus);
            for (const ViscousTerm& t : terms) {
                const double e = std::exp(w / t.mu);
                a += t.kl * e, k_total += t.kl;
                da += t.kl / t.mu * e;
                dr -= t.kl * (w == 0.0 ? 1.0 / t.mu : std::expm1(w / t.mu) / w);  // c = 0 can be a node and a point
            }
            a = a - 1.0 - k_total;
            D(k, j) = -0.5 * g.dh[j] * (a * rows->cauchy(k, j) + da * rows->log(k, j) + g.weight[j] * dr);
        }
    return D;
}
}  // namespace

Eigen::MatrixXd sine_mapped_derivative_matrix(const KernelTable& kernel, int n, double beta) {
    if (kernel.w_max() < 2.0) throw InvalidParameter("w_max", kernel.w_max(), ">= 2 for contact on [-1, 1]");
    const LayerParameters& p = kernel.parameters();
    const int m = mapped_fine_grid_size(n, p, 1.0, true);
    return mapped_derivative_matrix_of(kernel, n, beta, m, derivative_rows_use_fine_grid(p, n));  // a spectrum in one pass, as above
}

}  // namespace punchkit
