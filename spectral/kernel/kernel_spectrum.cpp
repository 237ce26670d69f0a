// KernelTable for a retardation spectrum (>= 2 viscous terms): one one-term table per term and the elastic
// table, the kernel functions as sums over the terms (F = F1 + sum_i kl_i K2(w; mu_i), exact by linearity).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "spectral/kernel/elastic_table.hpp"
#include "spectral/kernel/uniform_grid.hpp"
#include "spectral/kernel/viscous_table.hpp"

namespace punchkit {

struct KernelTable::Spectrum {
    std::vector<KernelTable> terms;  // one-term kernels (viscous tables shared through the cache)
    std::vector<double> kl;          // kl_i
    double kl_total = 0;
    std::unique_ptr<const KernelTable> elastic;  // kl = 0
    bool aligned = false;  // every term's viscous table on the first term's grid, with the spectrum's elastic table
    bool fused = false;    // aligned, and every term has the remainders' table bx_
    // aligned: the terms with bx_ combined, sum kl_i bx_i and sum (kl_i/mu_i) bx_i (one dot product for all of them),
    // sum kl_i, sum kl_i/mu_i and sum (kl_i/mu_i) ln(mu_i/eps) over those terms
    std::vector<double> bx_F, bx_G;
    double weight_F = 0, weight_G = 0, log_c_G = 0;
};

void KernelTable::build_spectrum(const KernelTableOptions& opt) {
    auto s = std::make_shared<Spectrum>();
    s->elastic = std::make_unique<const KernelTable>(LayerParameters{p_.kappa, p_.eps, 1.0, 0.0}, opt);
    elastic_ = s->elastic->elastic_;
    const int n = p_.term_count();
    s->terms.reserve(n);
    for (int i = 0; i < n; ++i) {
        s->terms.emplace_back(p_.term(i), opt);
        s->kl.push_back(s->terms.back().p_.kl);
        s->kl_total += s->kl.back();
    }
    log_eps_ = std::log(p_.eps);
    const KernelTable& first = s->terms.front();
    s->aligned = true;
    for (const KernelTable& t : s->terms) {
        const UniformGrid &g = t.viscous_->grid(), &g0 = first.viscous_->grid();
        s->aligned = s->aligned && t.elastic_ == elastic_ && g.step() == g0.step() && g.first() == g0.first() &&
                     g.last() == g0.last();
    }
    s->fused = s->aligned;
    for (const KernelTable& t : s->terms) {
        s->fused = s->fused && !t.bx_.empty();
        if (!s->aligned || t.bx_.empty()) continue;
        const double k = t.p_.kl, r = t.p_.kl / t.p_.mu;
        s->bx_F.resize(t.bx_.size()), s->bx_G.resize(t.bx_.size());
        for (std::size_t i = 0; i < t.bx_.size(); ++i) s->bx_F[i] += k * t.bx_[i], s->bx_G[i] += r * t.bx_[i];
        s->weight_F += k, s->weight_G += r, s->log_c_G += r * t.log_c_;
    }
    spectrum_ = std::move(s);
}

int KernelTable::term_count() const noexcept {
    if (spectrum_) return static_cast<int>(spectrum_->terms.size());
    return viscous_ ? 1 : 0;
}

const KernelTable& KernelTable::term_kernel(int i) const {
    if (!spectrum_ || i < 0 || i >= static_cast<int>(spectrum_->terms.size()))
        throw InvalidParameter("term", i, "a term index of a kernel with a spectrum of >= 2 terms");
    return spectrum_->terms[i];
}

const KernelTable& KernelTable::elastic_kernel() const {
    if (!spectrum_) throw InvalidParameter("spectrum", p_.describe(), "a kernel with a spectrum of >= 2 terms");
    return *spectrum_->elastic;
}

double KernelTable::spectrum_weighted(double w, double KernelValues::*field) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) sum += spectrum_->kl[i] * (spectrum_->terms[i].values_at(w, false).*field);
    return sum / spectrum_->kl_total;
}

KernelValues KernelTable::spectrum_all(double w, bool with_derivative) const {
    const KernelValues e = spectrum_->elastic->values_at(w, with_derivative);
    KernelValues v = e;
    v.F2 = v.F3 = v.F4 = v.K2 = 0.0;
    double k2 = 0.0;
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) {
        const KernelValues t = spectrum_->terms[i].values_at(w, with_derivative);
        const double kl = spectrum_->kl[i];
        v.F2 += kl * t.F2;
        v.F3 += kl * t.F3;
        v.F4 += kl * t.F4;
        k2 += kl * t.K2;
        v.dFdw += t.dFdw - e.dFdw;  // the viscous part of term i
        v.G += t.G - e.G;
    }
    v.F = e.F1 + k2;
    v.K2 = k2 / spectrum_->kl_total;
    v.F2 /= spectrum_->kl_total;
    v.F3 /= spectrum_->kl_total;
    v.F4 /= spectrum_->kl_total;
    return v;
}

bool KernelTable::spectrum_fused() const noexcept { return spectrum_ && spectrum_->fused; }

// The spectral remainders summed over the terms from one stencil at t = |w|/eps (one F1 lookup): the sum over i of the
// one-term derivative_regular_pair (derivative) or regular_pair, minus the elastic part counted once per term.
template <bool derivative>
KernelTable::Pair KernelTable::fused_spectrum_pair(double abs_w) const {
    check_w(abs_w);
    const double t = abs_w / p_.eps;
    const bool on_table = t <= ElasticTable::asymptotic_limit;  // beyond, F1 = ln t and F1' = 1/t
    const UniformGrid& vg = spectrum_->terms.front().viscous_->grid();
    const UniformGrid::Stencil st = on_table ? elastic_->grid().stencil(t) : vg.stencil(t);
    const double f1 = on_table ? elastic_->F1(st) : std::log(t);
    // sum_i w_i bx_i(+-t), w_i = kl_i/mu_i (derivative) or kl_i: the combined table, and sum_i w_i
    const std::vector<double>& bx = derivative ? spectrum_->bx_G : spectrum_->bx_F;
    const double plus = vg.apply(bx, st), minus = spectrum_->terms.front().viscous_->mirrored_apply(bx, st);
    const double weight = derivative ? spectrum_->weight_G : spectrum_->weight_F;
    if (!derivative) return {log_eps_ + f1 + plus, log_eps_ + f1 + minus};
    const double d = -(on_table ? elastic_->dF1dt(st) : 1.0 / t) / p_.eps, base = -f1 - log_eps_;
    return {d - weight * base - plus, -d - weight * base - minus};
}
template KernelTable::Pair KernelTable::fused_spectrum_pair<true>(double) const;
template KernelTable::Pair KernelTable::fused_spectrum_pair<false>(double) const;

// F (derivative = false) or G at signed points, all terms from one stencil at t = |w|/eps: term i adds kl_i x_i
// (F) or -(kl_i/mu_i)(x_i + ln(mu_i/eps) - F1) (G), x_i = B_i + F4(w/mu_i) - gamma (F at |t| >= the term's direct_t_:
// K2_i from its nodes, as the one-term routes; not for the terms with bx_), from bx_i + expm1(s) ln|w| where
// term i has it (bx = B + F4 - gamma - expm1(s) ln|w|, no F4 call; those terms' bx through their combined table, one
// dot product) and the closed form F4 otherwise. A split term (mu_i >= split_mu) drops its expm1(s) ln|w|.
template <bool derivative>
void KernelTable::spectrum_values(const double* w, int count, double* out, double split_mu) const {
    if (!spectrum_->aligned) {
        for (int i = 0; i < count; ++i) {
            const Pair v = spectrum_pair(std::fabs(w[i]), derivative ? &KernelTable::G_pair : &KernelTable::F_pair);
            out[i] = w[i] >= 0 ? v.plus : v.minus;
            for (const KernelTable& term : spectrum_->terms)  // the split terms' log parts
                if (term.p_.mu >= split_mu && w[i] != 0.0)
                    out[i] -= (derivative ? -term.p_.kl / term.p_.mu : term.p_.kl) * std::expm1(w[i] / term.p_.mu) *
                              std::log(std::fabs(w[i]));
        }
        return;
    }
    constexpr int B = 4;  // points at a time: the terms' F4 recurrences side by side (f4_minus_gamma_values)
    const Spectrum& sp = *spectrum_;
    thread_local std::vector<double> s, f4;  // B lanes per term without bx_
    s.resize(B * sp.terms.size()), f4.resize(B * sp.terms.size());
    const ViscousTable& v0 = *sp.terms.front().viscous_;
    const UniformGrid& vg = v0.grid();
    const std::vector<double>& bx = derivative ? sp.bx_G : sp.bx_F;
    for (int i0 = 0; i0 < count; i0 += B) {
        const int b = std::min(B, count - i0);
        double t[B], f1[B], log_w[B], sum[B] = {};
        UniformGrid::Stencil st[B];
        for (int j = 0; j < b; ++j) {
            const double abs_w = std::fabs(w[i0 + j]);
            check_w(abs_w);
            t[j] = abs_w / p_.eps;
            const bool on_table = t[j] <= ElasticTable::asymptotic_limit;  // beyond, F1 = ln t
            st[j] = on_table ? elastic_->grid().stencil(t[j]) : vg.stencil(t[j]);
            f1[j] = on_table ? elastic_->F1(st[j]) : std::log(t[j]);
            log_w[j] = std::log(abs_w);
        }
        if (!bx.empty())  // the terms with bx_: one dot product (their expm1(s) ln|w| below, where not split)
            for (int j = 0; j < b; ++j) {
                sum[j] = v0.signed_apply(bx, st[j], w[i0 + j] < 0);
                if (derivative) sum[j] += sp.log_c_G - sp.weight_G * f1[j];
            }
        int lanes = 0;  // F4 - gamma of the terms without bx_, all in one call (their recurrences side by side)
        for (const KernelTable& term : sp.terms)
            if (term.bx_.empty())
                for (int j = 0; j < b; ++j) s[lanes++] = w[i0 + j] / term.p_.mu;
        f4_minus_gamma_values(s.data(), lanes, f4.data());
        lanes = 0;
        for (const KernelTable& term : sp.terms) {
            const ViscousTable& v = *term.viscous_;
            const double mu = term.p_.mu, weight = derivative ? term.p_.kl / mu : term.p_.kl;
            const bool split = mu >= split_mu;  // x without expm1(s) ln|w|
            if (!term.bx_.empty()) {
                if (!split)
                    for (int j = 0; j < b; ++j)
                        if (w[i0 + j] != 0.0) sum[j] += weight * std::expm1(w[i0 + j] / mu) * log_w[j];
                continue;
            }
            for (int j = 0; j < b; ++j) {
                const bool direct = !derivative && t[j] >= term.direct_t_;  // K2 from its nodes, as one_term_value
                const std::vector<double>& nodes = direct ? v.K2_nodes() : v.B_nodes();
                double x = v.signed_apply(nodes, st[j], w[i0 + j] < 0) + (direct ? 0.0 : f4[lanes]);
                ++lanes;
                if (split && w[i0 + j] != 0.0) x -= std::expm1(w[i0 + j] / mu) * log_w[j];
                sum[j] += weight * (derivative ? x + term.log_c_ - f1[j] : x);
            }
        }
        for (int j = 0; j < b; ++j) {
            if (!derivative) {
                out[i0 + j] = f1[j] + sum[j];
                continue;
            }
            const bool on_table = t[j] <= ElasticTable::asymptotic_limit;
            const double d = -(on_table ? elastic_->dF1dt(st[j]) : 1.0 / t[j]) / p_.eps;  // -F1'(t)/eps at +|w|; odd
            out[i0 + j] = (w[i0 + j] < 0 ? -d : d) - sum[j];
        }
    }
}
template void KernelTable::spectrum_values<true>(const double*, int, double*, double) const;
template void KernelTable::spectrum_values<false>(const double*, int, double*, double) const;

KernelTable::Pair KernelTable::spectrum_pair(double abs_w, Pair (KernelTable::*f)(double) const) const {
    const Pair e = (spectrum_->elastic.get()->*f)(abs_w);
    Pair sum = e;
    for (const KernelTable& t : spectrum_->terms) {
        const Pair x = (t.*f)(abs_w);
        sum.plus += x.plus - e.plus;
        sum.minus += x.minus - e.minus;
    }
    return sum;
}

}  // namespace punchkit
