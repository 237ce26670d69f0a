#include "punchkit/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "punchkit/errors.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"
#include "spectral/kernel/extended_viscous_table.hpp"
#include "spectral/kernel/elastic_table.hpp"
#include "spectral/kernel/viscous_table.hpp"

namespace punchkit {

// ---------------------------------------------------------------- cache
namespace {
struct Cache {
    std::mutex m;
    std::map<double, std::shared_ptr<const ElasticTable>> elastic;
    std::map<std::tuple<double, double, long>, std::shared_ptr<const ViscousTable>> viscous;
};
Cache& cache() {
    static Cache c;
    return c;
}

std::shared_ptr<const ElasticTable> elastic_for(double kappa, bool use_cache) {
    if (!use_cache) return std::make_shared<const ElasticTable>(kappa);
    Cache& c = cache();
    return detail::shared_cached(c.elastic, c.m, kappa, [&] { return std::make_shared<const ElasticTable>(kappa); }, 64);
}

std::shared_ptr<const ViscousTable> viscous_for(const ElasticTable& e, double c_ratio, double t_max,
                                                bool use_cache) {
    if (!use_cache) return std::make_shared<const ViscousTable>(e, c_ratio, t_max);
    const long nodes = static_cast<long>(std::ceil(t_max / e.grid().step()));
    const auto key = std::make_tuple(e.kappa(), c_ratio, nodes);
    Cache& c = cache();
    return detail::shared_cached(
        c.viscous, c.m, key, [&] { return std::make_shared<const ViscousTable>(e, c_ratio, nodes * e.grid().step()); },
        256);
}
}  // namespace

KernelStatistics kernel_statistics() { return {ElasticTable::builds(), ViscousTable::builds()}; }

void clear_kernel_cache() {
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.m);
    c.elastic.clear();
    c.viscous.clear();
    ExtendedElasticTable::clear_cache();
    ExtendedViscousTable::clear_cache();
}

// ---------------------------------------------------------------- KernelTable
struct KernelTable::Local {  // table values at +|w| shared by the pair functions
    double t, f1, df1, b_plus, b_minus, s;
    UniformGrid::Stencil stencil;  // on the common grid (valid for the viscous table)
};

struct KernelTable::Pieces {  // shared evaluation of one w
    double t, f1, df1, b, f4;
    bool direct;           // |t| >= direct_t_: K2 from the table's K2 nodes (k2_direct)
    double k2_direct;
    UniformGrid::Stencil stencil;  // at |t|, on the common grid (valid for the viscous table when there is one)
    double k2() const { return direct ? k2_direct : b + (f4 - euler_gamma); }
};

KernelTable::KernelTable(const LayerParameters& p, const KernelTableOptions& opt) : p_(p), w_max_(opt.w_max) {
    p_.validate();
    require_positive("w_max", opt.w_max);
    if (!p_.spectrum.empty()) {  // a one-term spectrum is folded into (kl, mu): today's path, bit for bit
        p_ = p_.normalized();
        if (p_.term_count() > 1) {
            build_spectrum(opt);
            return;
        }
    }
    const double t_max = opt.w_max / p_.eps;
    if (p_.viscous() && t_max > 1e6)
        throw InvalidParameter("eps", p_.eps, "large enough that w_max/eps <= 1e6 (table size)");
    elastic_ = elastic_for(p_.kappa, opt.use_cache);
    log_eps_ = std::log(p_.eps);
    log_mu_ = std::log(p_.mu);
    log_c_ = std::log(p_.mu / p_.eps);
    if (!p_.viscous()) return;
    viscous_ = viscous_for(*elastic_, p_.mu / p_.eps, t_max, opt.use_cache);
    // The derivative rows of the windowed splits (mu < 1) take dF/dw by its terms (dFdw_pairs) from inside parallel
    // regions: its D table is built here, where an exception reaches the caller, not on first use there.
    if (p_.mu < 1.0) viscous_->D_nodes(*elastic_);
    if (!viscous_->K2_nodes().empty()) direct_t_ = wake_table_direct_t;
    if (viscous_->has_exponential_tables()) {  // same grid indexing for all three node arrays
        const std::vector<double>&b = viscous_->B_nodes(), &e4 = viscous_->e4_nodes(), &em1 = viscous_->expm1_nodes();
        bx_.resize(b.size());
        for (std::size_t i = 0; i < b.size(); ++i) bx_[i] = b[i] + e4[i] - em1[i] * log_mu_;
    }
}

void KernelTable::reject_w(double w) const {
    throw InvalidParameter("w", w, "in [-w_max, w_max] with w_max = " + std::to_string(w_max_));
}

double KernelTable::F1(double t) const {
    require_finite("t", t);
    return elastic_->F1(t);
}

void KernelTable::check_t(double t) const {
    if (!(std::fabs(t) <= w_max_ / p_.eps))  // t = w/eps is monotone in w: the table edge w = w_max passes
        throw InvalidParameter("t", t, "in [-w_max/eps, w_max/eps] with w_max/eps = " + std::to_string(w_max_ / p_.eps));
}

double KernelTable::B(double t) const { return viscous_->B(viscous_->grid().stencil(t)); }

double KernelTable::S(const Pieces& q) const { return q.b + std::log(viscous_->c()) - euler_gamma - q.f1; }

double KernelTable::F2(double t) const {
    if (spectrum_) return spectrum_weighted(t * p_.eps, &KernelValues::F2);
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    check_t(t);
    return F2_of(B(t), B(-t), elastic_->F1(t));
}

double KernelTable::F2_of(double b_plus, double b_minus, double f1) const {
    return 0.5 * (b_plus + b_minus) + std::log(viscous_->c()) - euler_gamma - f1;
}

double KernelTable::F3(double t) const {
    if (spectrum_) return spectrum_weighted(t * p_.eps, &KernelValues::F3);
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    check_t(t);
    return F3_of(B(t), B(-t));
}

double KernelTable::F4(double s) {
    require_finite("s", s);
    return f4(s);
}

KernelTable::Pieces KernelTable::pieces(double w, bool need_derivative) const {
    check_w(w);
    Pieces q{};
    q.t = w / p_.eps;
    const double at = std::fabs(q.t);
    // One stencil at |t| for both tables (same grid step, symmetric viscous grid): B at t < 0 from the
    // mirrored nodes, as in local().
    UniformGrid::Stencil& st = q.stencil;
    if (at <= ElasticTable::asymptotic_limit) {
        st = elastic_->grid().stencil(at);
        q.f1 = elastic_->F1(st);
        if (need_derivative) q.df1 = (q.t < 0 ? -1.0 : 1.0) * elastic_->dF1dt(st);
    } else {
        if (viscous_) st = viscous_->grid().stencil(at);
        q.f1 = std::log(at);
        q.df1 = 1.0 / q.t;
    }
    if (viscous_) {
        q.b = viscous_->signed_apply(viscous_->B_nodes(), st, q.t < 0);
        q.f4 = f4(w / p_.mu);
        q.direct = at >= direct_t_;
        if (q.direct) q.k2_direct = viscous_->signed_apply(viscous_->K2_nodes(), st, q.t < 0);
    }
    return q;
}

double KernelTable::K2(double w) const {
    if (spectrum_) return spectrum_weighted(w, &KernelValues::K2);
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    return pieces(w, false).k2();
}

double KernelTable::F(double w) const {
    if (spectrum_) return spectrum_all(w, false).F;
    if (!bx_.empty() && std::fabs(w) / p_.eps < direct_t_) {  // beyond, K2 from its nodes (pieces)
        // F = F1 + kl [B + F4(s) - gamma], F4(s) - gamma = E4(s) - gamma + expm1(s) ln|s|: with the table
        // bx = B + (E4 - gamma) - expm1 ln mu, F = F1 + kl [bx + expm1(s) ln|w|] (one stencil, two dot products).
        check_w(w);
        const double abs_w = std::fabs(w), t = abs_w / p_.eps;
        const bool near = t <= ElasticTable::asymptotic_limit;  // else F1 = ln t
        const UniformGrid::Stencil st = near ? elastic_->grid().stencil(t) : viscous_->grid().stencil(t);
        const double f1 = near ? elastic_->F1(st) : std::log(t);
        const double x = viscous_->signed_apply(bx_, st, w < 0);
        return f1 + p_.kl * (w == 0.0 ? x : x + std::expm1(w / p_.mu) * std::log(abs_w));
    }
    const Pieces q = pieces(w, false);
    return viscous_ ? q.f1 + p_.kl * q.k2() : q.f1;
}

double KernelTable::dFdw(double w) const { return all(w).dFdw; }

double KernelTable::G(double w) const { return values_at(w, false).G; }

KernelTable::Local KernelTable::local(double abs_w, bool need_b) const {
    check_w(abs_w);
    Local l{};
    l.t = abs_w / p_.eps;
    l.s = abs_w / p_.mu;
    // Elastic and viscous tables share the grid t_k = k pi/256, so one stencil serves both.
    if (l.t <= ElasticTable::asymptotic_limit) {
        l.stencil = elastic_->grid().stencil(l.t);
        l.f1 = elastic_->F1(l.stencil);
        l.df1 = elastic_->dF1dt(l.stencil);
    } else {
        l.stencil = viscous_ ? viscous_->grid().stencil(l.t) : UniformGrid::Stencil{};
        l.f1 = std::log(l.t);
        l.df1 = 1.0 / l.t;
    }
    if (viscous_ && need_b) {
        l.b_plus = viscous_->B(l.stencil);
        l.b_minus = viscous_->B_mirrored(l.stencil);
    }
    return l;
}

KernelTable::Pair KernelTable::viscous_remainder(const Local& l) const {
    // B + (E4(s) - gamma) - expm1(s) ln mu at +s and -s
    if (!bx_.empty()) {
        const UniformGrid& g = viscous_->grid();
        const double* v = bx_.data() + (-l.stencil.first - g.first());
        double minus = 0.0;
        for (int j = 0; j < UniformGrid::points; ++j) minus += l.stencil.weight[j] * v[-j];
        return {g.apply(bx_, l.stencil), minus};
    }
    const auto [e4_plus, e4_minus] = f4_regular_pair(l.s);
    return {l.b_plus + e4_plus - std::expm1(l.s) * log_mu_, l.b_minus + e4_minus - std::expm1(-l.s) * log_mu_};
}

// ---------------------------------------------------------------- the spectral remainders' fast path (bx_)
// local() and viscous_remainder() inlined by hand: one stencil at t = |w|/eps (the elastic and viscous grids
// share the step), then dot products: F1, F1' (when asked) and bx at +t and -t.
struct KernelTable::Lookup {
    double f1, df1, bx_plus, bx_minus;
    bool direct;              // F's lookups (derivative = false) at |t| >= direct_t_: K2 at +-t from the K2 nodes
    double k2_plus, k2_minus;
};

// B points at a time: their stencils side by side when all are on the elastic grid (B = 1: one lookup). nodes: bx_,
// or the viscous table's B (then bx_plus, bx_minus are B(t), B(-t)).
template <bool derivative, int B>
void KernelTable::lookups(const double* abs_w, Lookup* out, const std::vector<double>& nodes) const {
    constexpr double limit = ElasticTable::asymptotic_limit;  // beyond, F1 = ln t and F1' = 1/t
    double t[B];
    bool near = true;
    for (int l = 0; l < B; ++l) {
        check_w(abs_w[l]);
        t[l] = abs_w[l] / p_.eps;
        near = near && t[l] <= limit;
    }
    UniformGrid::Stencil st[B];
    if (near)
        elastic_->grid().stencils<B>(t, st);
    else
        for (int l = 0; l < B; ++l) st[l] = t[l] <= limit ? elastic_->grid().stencil(t[l]) : viscous_->grid().stencil(t[l]);
    for (int l = 0; l < B; ++l) {
        const bool on_table = t[l] <= limit;
        out[l].f1 = on_table ? elastic_->F1(st[l]) : std::log(t[l]);
        if (derivative) out[l].df1 = on_table ? elastic_->dF1dt(st[l]) : 1.0 / t[l];
        out[l].bx_plus = viscous_->grid().apply(nodes, st[l]);
        out[l].bx_minus = viscous_->mirrored_apply(nodes, st[l]);
        out[l].direct = !derivative && t[l] >= direct_t_ && &nodes == &viscous_->B_nodes();  // F's lookups, not bx_'s
        if (out[l].direct) {
            out[l].k2_plus = viscous_->grid().apply(viscous_->K2_nodes(), st[l]);
            out[l].k2_minus = viscous_->mirrored_apply(viscous_->K2_nodes(), st[l]);
        }
    }
}

inline KernelTable::Pair KernelTable::derivative_regular_of(const Lookup& l) const {
    const double d = -l.df1 / p_.eps, k = p_.kl / p_.mu, base = -l.f1 - log_eps_;
    return {d - k * (base + l.bx_plus), -d - k * (base + l.bx_minus)};
}

// F or G of one term at one sign from the lookup at |w| (bx_plus or bx_minus = B there) and f4 = F4 - gamma (less the
// split log part of F_values with split_mu): F = F1 + kl (B + F4 - gamma); from the K2 nodes (l.direct, where the closed
// forms left F4 - gamma at 0, so f4 is minus the split part) F = F1 + kl (K2 + f4); G = -F1'(t)/eps - (kl/mu)(B +
// ln(mu/eps) - F1 + F4 - gamma), -F1'/eps odd in w (F2 + F3 = B + ln c - gamma - F1).
template <bool derivative>
inline double KernelTable::one_term_value(const Lookup& l, double b, double f4, bool minus) const {
    if (!derivative && l.direct) return l.f1 + p_.kl * ((minus ? l.k2_minus : l.k2_plus) + f4);
    if (!derivative) return l.f1 + p_.kl * (b + f4);
    const double d = -l.df1 / p_.eps, k = p_.kl / p_.mu, base = log_c_ - l.f1;
    return (minus ? -d : d) - k * (b + base + f4);
}

inline KernelTable::Pair KernelTable::regular_of(const Lookup& l) const {
    const double base = log_eps_ + l.f1;
    return {base + p_.kl * l.bx_plus, base + p_.kl * l.bx_minus};
}

KernelTable::Pair KernelTable::G_pair(double abs_w) const {
    if (spectrum_) return spectrum_pair(abs_w, &KernelTable::G_pair);
    if (!viscous_) {
        const double d = -local(abs_w).df1 / p_.eps;  // -F1'(t)/eps at +|w|; odd in w
        return {d, -d};
    }
    Pair out;
    G_pairs(&abs_w, 1, &out);
    return out;
}

KernelTable::Pair KernelTable::derivative_regular_pair(double abs_w) const {
    if (spectrum_) return spectrum_fused() ? fused_spectrum_pair<true>(abs_w) : spectrum_pair(abs_w, &KernelTable::derivative_regular_pair);
    if (!bx_.empty()) {
        Lookup l;
        lookups<true, 1>(&abs_w, &l, bx_);
        return derivative_regular_of(l);
    }
    const Local l = local(abs_w, bx_.empty());
    const double d = -l.df1 / p_.eps;
    if (!viscous_) return {d, -d};
    const double k = p_.kl / p_.mu, base = -l.f1 - log_eps_;
    const Pair x = viscous_remainder(l);
    return {d - k * (base + x.plus), -d - k * (base + x.minus)};
}

void KernelTable::derivative_regular_pairs(const double* abs_w, int count, Pair* out, Pair* regular,
                                           int regular_count) const {
    if (spectrum_ || bx_.empty()) {
        for (int i = 0; i < count; ++i) {
            out[i] = derivative_regular_pair(abs_w[i]);
            if (i < regular_count) regular[i] = regular_pair(abs_w[i]);
        }
        return;
    }
    pairs_by_lookup<true>(abs_w, count, bx_, [&](const Lookup& l, int i) {
        out[i] = derivative_regular_of(l);
        if (i < regular_count) regular[i] = regular_of(l);
    });
}

namespace {
// closed_form(s, count, out, reflected) at the points i with need(i) only (gathered, the values scattered back, 0 at the
// others): a closed form's lanes are independent of each other, so the values are those of one call over all points.
template <class ClosedForm, class Need>
void closed_form_where(ClosedForm closed_form, const double* s, int count, double* out, double* reflected, const Need& need) {
    thread_local std::vector<int> at;
    thread_local std::vector<double> gathered, values, reflected_values;
    at.clear();
    for (int i = 0; i < count; ++i)
        if (need(i)) at.push_back(i);
    const int k = static_cast<int>(at.size());
    if (k == count) return closed_form(s, count, out, reflected);
    gathered.resize(k), values.resize(k), reflected_values.resize(reflected ? k : 0);
    for (int j = 0; j < k; ++j) gathered[j] = s[at[j]];
    closed_form(gathered.data(), k, values.data(), reflected ? reflected_values.data() : nullptr);
    std::fill(out, out + count, 0.0);
    if (reflected) std::fill(reflected, reflected + count, 0.0);
    for (int j = 0; j < k; ++j) {
        out[at[j]] = values[j];
        if (reflected) reflected[at[j]] = reflected_values[j];
    }
}
}  // namespace

// count points through lookups() on the node table `nodes` (bx_ or the viscous table's B), four at a time;
// visit(lookup, i) for each point i.
template <bool derivative, class Visit>
void KernelTable::pairs_by_lookup(const double* abs_w, int count, const std::vector<double>& nodes, const Visit& visit) const {
    constexpr int B = 4;
    Lookup l[B];
    for (int i = 0; i < count; i += B) {
        const int m = std::min(B, count - i);
        if (m == B)
            lookups<derivative, B>(abs_w + i, l, nodes);
        else
            for (int j = 0; j < m; ++j) lookups<derivative, 1>(abs_w + i + j, l + j, nodes);
        for (int j = 0; j < m; ++j) visit(l[j], i + j);
    }
}

// count points in chunks of 64: a closed form of s at +-s = |w|/mu for the chunk (closed_form(s, c, plus, minus): the
// recurrences side by side), then the lookups on `nodes`; visit(lookup, i, closed form at +s, at -s) for each point i.
template <bool derivative, class ClosedForm, class Visit>
void KernelTable::pairs_with_closed_form(const double* abs_w, int count, const std::vector<double>& nodes,
                                         ClosedForm closed_form, const Visit& visit) const {
    constexpr int chunk = 64;  // a multiple of the lookups' 4
    double s[chunk], plus[chunk], minus[chunk];
    for (int i0 = 0; i0 < count; i0 += chunk) {
        const int c = std::min(chunk, count - i0);
        for (int i = 0; i < c; ++i) s[i] = abs_w[i0 + i] / p_.mu;
        // F (derivative = false) takes K2 from its nodes from |t| = direct_t_ (lookups): no closed form there
        closed_form_where(closed_form, s, c, plus, minus, [&](int i) { return derivative || abs_w[i0 + i] / p_.eps < direct_t_; });
        pairs_by_lookup<derivative>(abs_w + i0, c, nodes, [&](const Lookup& l, int i) { visit(l, i0 + i, plus[i], minus[i]); });
    }
}

// F_pairs, G_pairs of one viscous term: F4 - gamma at +-s (f4_minus_gamma_values, the same values as
// f4_minus_gamma_pair), then the lookups.
template <bool derivative>
void KernelTable::one_term_pairs(const double* abs_w, int count, Pair* out) const {
    pairs_with_closed_form<derivative>(abs_w, count, viscous_->B_nodes(), f4_minus_gamma_values,
                                       [&](const Lookup& l, int i, double plus, double minus) {
                                           out[i] = Pair{one_term_value<derivative>(l, l.bx_plus, plus, false),
                                                         one_term_value<derivative>(l, l.bx_minus, minus, true)};
                                       });
}

void KernelTable::F_pairs(const double* abs_w, int count, Pair* out) const {
    if (spectrum_ || !viscous_) {
        for (int i = 0; i < count; ++i) out[i] = F_pair(abs_w[i]);
        return;
    }
    one_term_pairs<false>(abs_w, count, out);
}

void KernelTable::G_pairs(const double* abs_w, int count, Pair* out) const {
    if (spectrum_ || !viscous_) {
        for (int i = 0; i < count; ++i) out[i] = G_pair(abs_w[i]);
        return;
    }
    one_term_pairs<true>(abs_w, count, out);
}

void KernelTable::dFdw_pairs(const double* abs_w, int count, Pair* out) const {
    if (spectrum_) {  // F1'/eps once, then each term's viscous part
        elastic_kernel().dFdw_pairs(abs_w, count, out);
        thread_local std::vector<Pair> term, elastic;
        term.resize(count), elastic.assign(out, out + count);
        for (int i = 0; i < term_count(); ++i) {
            term_kernel(i).dFdw_pairs(abs_w, count, term.data());
            for (int q = 0; q < count; ++q)
                out[q].plus += term[q].plus - elastic[q].plus, out[q].minus += term[q].minus - elastic[q].minus;
        }
        return;
    }
    if (!viscous_) {
        for (int i = 0; i < count; ++i) {
            const double d = local(abs_w[i]).df1 / p_.eps;
            out[i] = {d, -d};
        }
        return;
    }
    const double ke = p_.kl / p_.eps, km = p_.kl / p_.mu;
    pairs_with_closed_form<true>(abs_w, count, viscous_->D_nodes(*elastic_), wake_log_derivative_values,
                                 [&](const Lookup& l, int i, double plus, double minus) {
                                     const double d = l.df1 / p_.eps;
                                     out[i] = Pair{d + ke * l.bx_plus + km * plus, -d + ke * l.bx_minus + km * minus};
                                 });
}

void KernelTable::dFdw_values(const double* w, int count, double* out, double* reflected) const {
    thread_local std::vector<double> abs_w;
    thread_local std::vector<Pair> pairs;
    abs_w.resize(count), pairs.resize(count);
    for (int i = 0; i < count; ++i) abs_w[i] = std::fabs(w[i]);
    dFdw_pairs(abs_w.data(), count, pairs.data());
    for (int i = 0; i < count; ++i) {
        out[i] = w[i] >= 0 ? pairs[i].plus : pairs[i].minus;
        if (reflected) reflected[i] = w[i] >= 0 ? pairs[i].minus : pairs[i].plus;
    }
}

// The signed values: one table lookup per point (both signs' dot products, the sign's kept; with `reflected`, the other
// sign's too) and F4 - gamma at the signed s = w/mu four points at a time (f4_minus_gamma_values); one_term_value, as
// F_pairs, G_pairs. A spectrum, or no viscous part: its own path, the reflected values by a second call at -w.
template <bool derivative>
void KernelTable::values(const double* w, int count, double* out, double split_mu, double* reflected) const {
    if (reflected && (spectrum_ || !viscous_)) {
        thread_local std::vector<double> minus_w;
        minus_w.assign(w, w + count);
        for (double& x : minus_w) x = -x;
        values<derivative>(w, count, out, split_mu, nullptr);
        return values<derivative>(minus_w.data(), count, reflected, split_mu, nullptr);
    }
    if (spectrum_) return spectrum_values<derivative>(w, count, out, split_mu);
    thread_local std::vector<double> abs_w, s, f4, f4_reflected;
    abs_w.resize(count), s.resize(count), f4.resize(count);
    for (int i = 0; i < count; ++i) abs_w[i] = std::fabs(w[i]);
    if (!viscous_) {
        for (int i = 0; i < count; ++i) {
            const Pair v = derivative ? G_pair(abs_w[i]) : F_pair(abs_w[i]);
            out[i] = w[i] >= 0 ? v.plus : v.minus;
        }
        return;
    }
    for (int i = 0; i < count; ++i) s[i] = w[i] / p_.mu;
    f4_reflected.resize(reflected ? count : 0);
    // and at -s; F takes K2 from its nodes from |t| = direct_t_ (lookups): no F4 there
    closed_form_where(f4_minus_gamma_values, s.data(), count, f4.data(), reflected ? f4_reflected.data() : nullptr,
                      [&](int i) { return derivative || abs_w[i] / p_.eps < direct_t_; });
    const bool split = p_.mu >= split_mu;
    pairs_by_lookup<derivative>(abs_w.data(), count, viscous_->B_nodes(), [&](const Lookup& l, int i) {
        const double log_w = split && w[i] != 0.0 ? std::log(abs_w[i]) : 0.0;
        double x = f4[i];  // F4 - gamma (0 where F takes K2 from its nodes), less the split log part
        if (split && w[i] != 0.0) x -= std::expm1(w[i] / p_.mu) * log_w;
        const bool minus = w[i] < 0;
        out[i] = one_term_value<derivative>(l, minus ? l.bx_minus : l.bx_plus, x, minus);
        if (!reflected) return;
        double y = f4_reflected[i];
        if (split && w[i] != 0.0) y -= std::expm1(-w[i] / p_.mu) * log_w;
        const bool reflected_minus = -w[i] < 0;
        reflected[i] = one_term_value<derivative>(l, reflected_minus ? l.bx_minus : l.bx_plus, y, reflected_minus);
    });
}

void KernelTable::F_values(const double* w, int count, double* out, double split_mu, double* reflected) const {
    values<false>(w, count, out, split_mu, reflected);
}
void KernelTable::G_values(const double* w, int count, double* out, double split_mu, double* reflected) const {
    values<true>(w, count, out, split_mu, reflected);
}

KernelValues KernelTable::all(double w) const { return values_at(w, true); }

// with_derivative = false: dFdw left NaN (G, F and the spectra's weighted fields need neither its lookups nor, for
// mu >= 1, the D table).
KernelValues KernelTable::values_at(double w, bool with_derivative) const {
    if (spectrum_) return spectrum_all(w, with_derivative);
    const Pieces q = pieces(w, true);
    const double nan = std::nan("");
    // F4: pieces() has it when there is a viscous part (the same call)
    KernelValues v{w, q.f1, nan, nan, viscous_ ? q.f4 : f4(w / p_.mu), nan, q.f1, q.df1 / p_.eps, -q.df1 / p_.eps};
    if (viscous_) {
        const double s = S(q);  // F2 + F3
        check_t(q.t);
        const double b_plus = B(q.t), b_minus = B(-q.t);  // shared by F2 and F3 (F1(t) is q.f1)
        v.F2 = F2_of(b_plus, b_minus, q.f1);
        v.F3 = F3_of(b_plus, b_minus);
        v.K2 = q.k2();
        v.F = bx_.empty() || q.direct ? q.f1 + p_.kl * v.K2 : F(w);  // the same value as F(w), without a second lookup
        // dF/dw by its terms, as dFdw_pairs (the same operations, from this stencil): as -G + (kl/mu) ln|w/mu| it
        // carried (kl/mu) ln|w/mu| times the rounding where it is ~1/w (1.2e-10 at kappa 1, eps 0.03, mu 0.05, kl 3000
        // against mpmath; by its terms 5.7e-12)
        v.dFdw = nan;
        if (w != 0.0 && with_derivative) {
            const double s_w = w / p_.mu;
            double W = 0.0;
            wake_log_derivative_values(&s_w, 1, &W);
            const std::vector<double>& d = viscous_->D_nodes(*elastic_);
            const double D = viscous_->signed_apply(d, q.stencil, q.t < 0);
            v.dFdw = q.df1 / p_.eps + (p_.kl / p_.eps) * D + (p_.kl / p_.mu) * W;
        }
        v.G = -q.df1 / p_.eps - (p_.kl / p_.mu) * (s + q.f4);
    }
    return v;
}

KernelTable::Pair KernelTable::F_pair(double abs_w) const {
    if (spectrum_) return spectrum_pair(abs_w, &KernelTable::F_pair);
    if (!viscous_) {
        const double f1 = local(abs_w).f1;
        return {f1, f1};
    }
    Pair out;
    F_pairs(&abs_w, 1, &out);
    return out;
}

KernelTable::Pair KernelTable::regular_pair(double abs_w) const {
    if (spectrum_) return spectrum_fused() ? fused_spectrum_pair<false>(abs_w) : spectrum_pair(abs_w, &KernelTable::regular_pair);
    // R = ln eps + F1 + kl [B + (E4(s) - gamma) - (e^s - 1) ln mu]: every bracketed term is small
    // when mu is large, so nothing cancels.
    if (!bx_.empty()) {  // without F1' (not needed here)
        Lookup l;
        lookups<false, 1>(&abs_w, &l, bx_);
        return regular_of(l);
    }
    const Local l = local(abs_w, bx_.empty());
    const double base = log_eps_ + l.f1;
    if (!viscous_) return {base, base};
    const Pair x = viscous_remainder(l);
    return {base + p_.kl * x.plus, base + p_.kl * x.minus};
}

}  // namespace punchkit
