#pragma once
/// \file kernel.hpp
/// The layer kernel of eq (2.4), fast path: FFT-built tables, planned once per parameter set and
/// evaluated anywhere on |w| <= w_max in O(1). Public API.
///
/// Notation (paper, sections 1-2): t = w/eps, s = w/mu, c = mu/eps.
///  - Elastic part: K1(t) = int_0^inf L(u)/u cos(ut) du = -ln|t| + F1(t)                (eq 2.2)
///    computed as F1(t) = ln(|t| coth(pi|t|/4)) + int_0^inf r(u) cos(ut) du with
///    r = (L - tanh)/u even, analytic and exponentially decaying: one DCT-I (FFTW REDFT00) of
///    r sampled on u = j/32 gives F1 on t_k = k pi/256 to rounding; F1' by one DST-I (RODFT00).
///  - Viscous part (eq 2.3, equivalently eq 1.4): K2(w) = int_0^inf e^{-y} K1(t + c y) dy, an
///    exponential moving average of K1 along the wake, obtained by an exact exponential recursion
///    over the grid (c > 0.05, log singularity of K1 integrated in closed form) or by 20-point
///    Gauss–Laguerre (c <= 0.05). The table stores the analytic B = K2 - F4(w/mu) + gamma, small
///    where K2 is small, so K2 = B + (F4 - gamma) keeps its absolute accuracy (from |t| = 1 on, where K2
///    decays and B and F4 - gamma cancel, K2 comes from the recursion's own K2 nodes, for c > 0.05); with
///    K2 = F1 + F2 + F3 + F4(w/mu) - ln(mu/eps) (eq 2.4), F2 and F3 are the even and odd parts of
///    B + ln(mu/eps) - gamma - F1. F4 (eq 2.5) is a closed form.
///  - F(w) = F1(t) + kl K2(w) (eq 2.4); dF/dw = F1'(t)/eps + (kl/mu)(F2 + F3 + F4 + ln|w/mu|);
///    G(w) = -F1'(t)/eps - (kl/mu)(F2 + F3 + F4(w/mu))   (section 4, using dK2/dw = (K2 - K1)/mu).
///    dF/dw (KernelValues::dFdw, dFdw_pairs) is taken by its terms: F2 + F3 = c D with D the wake average of F1',
///    tabulated like B, and F4 + ln|s| = e^s Ei(-s) from the closed forms.
///
/// dF/dw (dFdw, all(), dFdw_pairs, dFdw_values) on a kernel with mu >= 1 builds a further table (D) on its first call
/// (thread-safe); G, F, F2, F3, K2 do not.
///
/// Accuracy (measured against the GSL reference path over the parameter box, see tests):
/// ~1e-15 absolute for F1, F2, F3, K2. With kl = 0 no viscous table is built.
///
/// Errors: InvalidParameter for invalid parameters or |w| > w_max. Thread safety: a KernelTable is
/// immutable after construction; evaluate one from any number of threads; construct them concurrently
/// (the table cache is locked).
#include <cmath>
#include <memory>
#include <vector>

#include "punchkit/parameters.hpp"

namespace punchkit {

class ElasticTable;  // spectral/kernel/elastic_table.hpp
class ViscousTable;  // spectral/kernel/viscous_table.hpp

/// A kernel value at +|w| and at -|w| (assembly uses w_kn = -w_nk).
struct ValuePair {
    double plus, minus;
};

struct KernelTableOptions {
    double w_max = 2.0;     ///< tables valid for |w| <= w_max (contact problems need 2)
    bool use_cache = true;  ///< share tables across KernelTable objects (thread-safe)
};

/// Every kernel function at one w (see KernelTable). F2, F3, K2 are NaN when kl = 0 (not computed);
/// dFdw is NaN at w = 0 when kl > 0 (logarithmic singularity).
struct KernelValues {
    double w, F1, F2, F3, F4, K2, F, dFdw, G;
};

/// The kernel of eq (2.4) for one parameter set. Construction is the expensive step
/// (~1 ms, tables are cached per kappa and per (kappa, mu/eps)); evaluation is O(1).
class KernelTable {
public:
    explicit KernelTable(const LayerParameters& p, const KernelTableOptions& opt = {});

    const LayerParameters& parameters() const noexcept { return p_; }
    double w_max() const noexcept { return w_max_; }
    bool has_viscous_table() const noexcept { return static_cast<bool>(viscous_) || static_cast<bool>(spectrum_); }

    // ---- Retardation spectra (LayerParameters::spectrum with >= 2 terms). The kernel is linear in the creep
    // function: F = F1 + sum_i kl_i K2(w; mu_i). Such a table holds one one-term table per term (their viscous
    // tables shared through the cache, keyed per (kappa, mu_i/eps)) and evaluates every function as the sum
    // over the terms; F2, F3, F4, K2 are then the kl-weighted means sum_i kl_i X_i / sum_i kl_i (so that
    // F = F1 + (sum kl_i) K2 still holds). The assembly superposes the terms' matrices (spectrum_superposition.hpp).
    /// Number of viscous terms with kl_i > 0 (0: elastic, 1: the paper's one retardation time).
    int term_count() const noexcept;
    /// Term i's one-term kernel (term_count() >= 2 only).
    const KernelTable& term_kernel(int i) const;
    /// The elastic kernel (kl = 0) on the same kappa, eps, w_max (term_count() >= 2 only).
    const KernelTable& elastic_kernel() const;

    double F1(double t) const;   ///< eq 2.2, t = w/eps, any finite t
    double F2(double t) const;   ///< eq 2.5 (F2), t = w/eps, |t| <= w_max/eps; requires kl > 0
    double F3(double t) const;   ///< eq 2.5 (F3), t = w/eps, |t| <= w_max/eps; requires kl > 0
    static double F4(double s);  ///< eq 2.5, s = w/mu, any finite s
    double K2(double w) const;   ///< eq 2.3; requires kl > 0
    double F(double w) const;    ///< eq 2.4
    double dFdw(double w) const; ///< dF/dw (NaN at w = 0 when kl > 0)
    double G(double w) const;    ///< section 4: -dF/dw + (kl/mu) ln|w/mu|, continuous
    KernelValues all(double w) const;

    // ---- Building blocks of the assembly (spectral/assembly): values at +|w| and -|w| sharing one table
    // lookup (w_kn = -w_nk), and the tables themselves.
    using Pair = ValuePair;
    const ElasticTable& elastic() const noexcept { return *elastic_; }
    /// F(|w|), F(-|w|) (eq 2.4), the kernel of the paper's scheme (3.7).
    Pair F_pair(double abs_w) const;
    /// The analytic remainder R of K(w) = -(1 + kl) ln|w| + kl e^{w/mu} ln|w| + R(w), i.e.
    /// R = ln eps + (1+kl) F1(t) + kl [F2 + F3 + E4(w/mu) + ln eps - e^{w/mu} ln mu] with
    /// E4(s) = F4(s) - (e^s - 1) ln|s| = e^s (gamma - Ein(s)) entire. The split multiplies by
    /// e^{|w|/mu}: it keeps full accuracy for mu >= 1 and loses ~ (2/mu)/ln(10) digits below.
    Pair regular_pair(double abs_w) const;
    /// G(|w|), G(-|w|): the paper's remainder G = -F1'(t)/eps - (kl/mu)(F2 + F3 + F4(w/mu)) (section 4).
    Pair G_pair(double abs_w) const;
    /// The analytic remainder H of dF(tau - xi)/dxi = -(kl/mu) e^{w/mu} ln|w| + H(w) (w = tau - xi):
    /// H = -F1'(t)/eps - (kl/mu)[F2 + F3 + E4(w/mu) - e^{w/mu} ln mu]; full accuracy for mu >= 1.
    Pair derivative_regular_pair(double abs_w) const;
    /// derivative_regular_pair at count points into out, and regular_pair at the first regular_count of them into
    /// `regular` (may be null when 0): the same values, one table lookup per point for both, and the lookups of
    /// neighbouring points interleaved (each is a chain of dependent multiplications).
    void derivative_regular_pairs(const double* abs_w, int count, Pair* out, Pair* regular = nullptr,
                                  int regular_count = 0) const;
    /// F_pair and G_pair at count points into out: the same values, the lookups four points at a time.
    void F_pairs(const double* abs_w, int count, Pair* out) const;
    void G_pairs(const double* abs_w, int count, Pair* out) const;
    /// F(w) and G(w) at count signed points w into out (the values of F_pair, G_pair). A spectrum whose terms share
    /// one grid evaluates all terms from one stencil and one F1 lookup per point (instead of a pair lookup per term).
    /// The terms with mu_i >= split_mu have their logarithmic part split off (the separable split of eq. 2.4):
    ///   F - sum kl_i expm1(w/mu_i) ln|w|,  G + sum (kl_i/mu_i) expm1(w/mu_i) ln|w|  (analytic in those terms).
    /// `reflected` (may be null): also the values at -w into it, bit for bit as at -w, from the same lookups (one
    /// stencil at |w| serves both signs).
    void F_values(const double* w, int count, double* out, double split_mu = HUGE_VAL, double* reflected = nullptr) const;
    void G_values(const double* w, int count, double* out, double split_mu = HUGE_VAL, double* reflected = nullptr) const;

    /// dF/dw at count points, without the cancellation of -G + (kl/mu) ln|w/mu| (which loses (kl/mu) ln|w/mu| against
    /// dF/dw ~ 1/w where |w| >> mu, eps: the noise of the parabolic punch in slow motion, docs/method.md section 6; what
    /// is left is (kl/eps) D against (kl/mu) W, both ~kl/|w| there):
    ///   dF/dw = F1'(t)/eps + (kl/eps) D(t) + (kl/mu) W(w/mu),   D = (F2 + F3)/c = int_0^inf e^{-y} F1'(t + c y) dy,
    /// W(s) = e^s Ei(-s) = F4'(s), each term to its own relative accuracy (D from a table of the wake average of F1',
    /// built with the kernel when mu < 1 and otherwise on first use; W from the closed forms without their logarithm).
    /// -inf at w = 0 when kl > 0. A spectrum: the sum over its terms. dFdw_pairs at +|w| and -|w|; dFdw_values at signed w, and at -w into `reflected` (may
    /// be null).
    void dFdw_pairs(const double* abs_w, int count, Pair* out) const;
    void dFdw_values(const double* w, int count, double* out, double* reflected = nullptr) const;

private:
    struct Spectrum;  // kernel_spectrum.cpp
    void build_spectrum(const KernelTableOptions& opt);
    double spectrum_weighted(double w, double KernelValues::*field) const;  // F2, F3, K2 (no dF/dw)
    KernelValues spectrum_all(double w, bool with_derivative) const;
    KernelValues values_at(double w, bool with_derivative) const;  // all(); without dF/dw for G, F, F2, F3, K2
    Pair spectrum_pair(double abs_w, Pair (KernelTable::*f)(double) const) const;
    bool spectrum_fused() const noexcept;  // every term has bx_ on one grid: one stencil serves all
    template <bool derivative>
    Pair fused_spectrum_pair(double abs_w) const;
    template <bool derivative>
    void spectrum_values(const double* w, int count, double* out, double split_mu) const;
    template <bool derivative>
    void values(const double* w, int count, double* out, double split_mu, double* reflected) const;
    template <bool derivative>
    void one_term_pairs(const double* abs_w, int count, Pair* out) const;
    struct Local;   // table values at +|w| shared by the pair functions (kernel_table.cpp)
    struct Lookup;  // the spectral remainders' table values at +|w| (bx_ present)
    template <bool derivative, int B>
    void lookups(const double* abs_w, Lookup* out, const std::vector<double>& nodes) const;
    template <bool derivative, class Visit>
    void pairs_by_lookup(const double* abs_w, int count, const std::vector<double>& nodes, const Visit& visit) const;
    template <bool derivative, class ClosedForm, class Visit>
    void pairs_with_closed_form(const double* abs_w, int count, const std::vector<double>& nodes, ClosedForm closed_form,
                                const Visit& visit) const;
    template <bool derivative>
    double one_term_value(const Lookup& l, double b, double f4, bool minus) const;
    Pair derivative_regular_of(const Lookup& l) const;
    Pair regular_of(const Lookup& l) const;
    struct Pieces;  // shared evaluation of one w
    Local local(double abs_w, bool need_b = true) const;
    Pair viscous_remainder(const Local& l) const;
    Pieces pieces(double w, bool need_derivative) const;
    double B(double t) const;
    double F2_of(double b_plus, double b_minus, double f1) const;  ///< from B(t), B(-t), F1(t)
    static double F3_of(double b_plus, double b_minus) { return 0.5 * (b_plus - b_minus); }
    double S(const Pieces& q) const;  ///< F2 + F3 at q.t
    void check_w(double w) const {  // inline: on every lookup
        if (!(std::fabs(w) <= w_max_)) reject_w(w);
    }
    [[noreturn]] void reject_w(double w) const;
    void check_t(double t) const;

    LayerParameters p_;
    double w_max_;
    double log_eps_ = 0, log_mu_ = 0, log_c_ = 0;
    // |t| from which K2 is the viscous table's own K2 nodes (wake_table_direct_t; never without them)
    double direct_t_ = HUGE_VAL;
    // B + (E4(t/c) - gamma) - expm1(t/c) ln mu on the viscous grid, when the exponential tables exist:
    // the whole viscous part of the spectral remainders in one interpolation.
    std::vector<double> bx_;
    std::shared_ptr<const ElasticTable> elastic_;
    std::shared_ptr<const ViscousTable> viscous_;
    std::shared_ptr<const Spectrum> spectrum_;  // term_count() >= 2 only
};

/// Counters of table builds (for tests and benchmarks: e.g. kl = 0 builds no viscous table).
struct KernelStatistics {
    long elastic_builds = 0;
    long viscous_builds = 0;
};
KernelStatistics kernel_statistics();
/// Drops all cached tables (they stay alive while a KernelTable uses them).
void clear_kernel_cache();

}  // namespace punchkit
