// KernelTable for a retardation spectrum (>= 2 viscous terms): one one-term table per term and the elastic
// table, the kernel functions as sums over the terms (F = F1 + sum_i kl_i K2(w; mu_i), exact by linearity).
#include <cmath>
#include <memory>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "spectral/kernel/elastic_table.hpp"

namespace punchkit {

struct KernelTable::Spectrum {
    std::vector<KernelTable> terms;  // one-term kernels (viscous tables shared through the cache)
    std::vector<double> kl;          // kl_i
    double kl_total = 0;
    std::unique_ptr<const KernelTable> elastic;  // kl = 0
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
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) sum += spectrum_->kl[i] * (spectrum_->terms[i].all(w).*field);
    return sum / spectrum_->kl_total;
}

KernelValues KernelTable::spectrum_all(double w) const {
    const KernelValues e = spectrum_->elastic->all(w);
    KernelValues v = e;
    v.F2 = v.F3 = v.F4 = v.K2 = 0.0;
    double k2 = 0.0;
    for (std::size_t i = 0; i < spectrum_->terms.size(); ++i) {
        const KernelValues t = spectrum_->terms[i].all(w);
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
