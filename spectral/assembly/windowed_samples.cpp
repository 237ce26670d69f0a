#include "spectral/assembly/windowed_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/bases/windowed_log.hpp"

namespace punchkit::detail {

namespace {
// sum_i a_i f(w/mu_i) over the separable terms (mu_i >= separable_mu_min) for |w| <= 2 as its degree-23 Chebyshev
// interpolant in w/2: entire with |w/mu_i| <= 2, its coefficients fall like 1/k! (below 1e-22 of the sum from
// degree 23), so one Clenshaw recurrence per sample replaces an expm1 (or exp) per term and sample.
class SeparableCoefficientFit {
public:
    static constexpr int size = 24;
    template <class F, class Weight>
    SeparableCoefficientFit(const std::vector<ViscousTerm>& terms, const F& f, const Weight& weight) {
        static const std::array<std::array<double, size>, size> cosines = [] {  // cos(k theta_j), theta_j zeros of T_24
            std::array<std::array<double, size>, size> t{};
            for (int k = 0; k < size; ++k)
                for (int j = 0; j < size; ++j) t[k][j] = std::cos(k * M_PI * (j + 0.5) / size);
            return t;
        }();
        std::array<double, size> v{};
        for (const ViscousTerm& t : terms) {
            if (t.mu < separable_mu_min) continue;
            any_ = true;
            for (int j = 0; j < size; ++j) v[j] += weight(t) * f(2.0 * cosines[1][j] / t.mu);
        }
        for (int k = 0; k < size; ++k) {
            double c = 0.0;
            for (int j = 0; j < size; ++j) c += v[j] * cosines[k][j];
            c_[k] = (k == 0 ? 1.0 : 2.0) * c / size;
        }
    }
    bool empty() const { return !any_; }
    // The fit at w_q into out and, when reflected is not null, at -w_q into reflected: Clenshaw at x = w/2, four points
    // at a time, their recurrences side by side (one alone is bound by its latency).
    void values(const double* w, int count, double* out, double* reflected) const {
        constexpr int lanes = 4;
        const int chains = reflected ? 2 * lanes : lanes;
        for (int i = 0; i < count; i += lanes) {
            const int b = std::min(lanes, count - i);
            double x[2 * lanes], b1[2 * lanes] = {}, b2[2 * lanes] = {};
            for (int l = 0; l < lanes; ++l) {
                x[l] = l < b ? 0.5 * w[i + l] : 0.0;
                x[lanes + l] = 0.5 * -(l < b ? w[i + l] : 0.0);
            }
            for (int k = size - 1; k >= 1; --k)
                for (int l = 0; l < chains; ++l) {
                    const double next = 2.0 * x[l] * b1[l] - b2[l] + c_[k];
                    b2[l] = b1[l], b1[l] = next;
                }
            for (int l = 0; l < b; ++l) {
                out[i + l] = x[l] * b1[l] - b2[l] + c_[0];
                if (reflected) reflected[i + l] = x[lanes + l] * b1[lanes + l] - b2[lanes + l] + c_[0];
            }
        }
    }

private:
    std::array<double, size> c_{};
    bool any_ = false;
};

}  // namespace

const std::vector<double>& thread_sample_points(const std::vector<double>& xf, double x, double l) {
    thread_local std::vector<double> w;
    w.resize(xf.size());
    for (std::size_t q = 0; q < xf.size(); ++q) w[q] = l * (xf[q] - x);
    return w;
}


template <bool derivative>
void log_coefficients_at_samples(const std::vector<ViscousTerm>& terms, const std::vector<double>& w, std::vector<double>& H,
                                 std::vector<double>& E, std::vector<double>* Hr, std::vector<double>* Er, int power) {
    H.assign(w.size(), 0.0), E.assign(w.size(), 0.0);
    if (Hr) Hr->assign(w.size(), 0.0);
    if (Er) Er->assign(w.size(), 0.0);
    for (const ViscousTerm& t : terms) {
        if (t.mu >= separable_mu_min) continue;
        // kl/mu and w/mu rounded as the kernel rounds them (KernelTable): H' ln|v| cancels the kernel's (kl/mu) ln|v|
        // at v = 0, and kl (1/mu) differs from kl/mu in the last bit
        const double mu = t.mu, a = derivative ? t.kl / mu : t.kl;
        if (!Hr && power == 8) {
            for (std::size_t q = 0; q < w.size(); ++q)
                H[q] += derivative ? a * windowed_expm1_derivative(w[q] / mu) : t.kl * windowed_expm1(w[q] / mu);
            continue;
        }
        for (std::size_t q = 0; q < w.size(); ++q) {
            const WindowedPair h = derivative ? windowed_expm1_derivative_pair(w[q] / mu, power) : windowed_expm1_pair(w[q] / mu);
            H[q] += a * h.plus;
            if (Hr) (*Hr)[q] += a * h.minus;
        }
    }
    const SeparableCoefficientFit fit = derivative
        ? SeparableCoefficientFit(terms, [](double s) { return std::exp(s); }, [](const ViscousTerm& t) { return t.kl / t.mu; })
        : SeparableCoefficientFit(terms, [](double s) { return std::expm1(s); }, [](const ViscousTerm& t) { return t.kl; });
    if (fit.empty()) return;
    fit.values(w.data(), static_cast<int>(w.size()), E.data(), Er ? Er->data() : nullptr);
}


template void log_coefficients_at_samples<false>(const std::vector<ViscousTerm>&, const std::vector<double>&, std::vector<double>&,
                                                 std::vector<double>&, std::vector<double>*, std::vector<double>*, int);
template void log_coefficients_at_samples<true>(const std::vector<ViscousTerm>&, const std::vector<double>&, std::vector<double>&,
                                                std::vector<double>&, std::vector<double>*, std::vector<double>*, int);

void smooth_part_samples(const KernelTable& kernel, double l, double x, const std::vector<ViscousTerm>& terms,
                         const std::vector<double>& xs, double* s, double* r, std::vector<double>& H, std::vector<double>& E,
                         std::vector<double>& Hr, std::vector<double>& Er) {
    const std::vector<double>& w = thread_sample_points(xs, x, l);
    kernel.F_values(w.data(), static_cast<int>(w.size()), s, separable_mu_min, r);
    if (terms.empty()) return;
    log_coefficients_at_samples<false>(terms, w, H, E, r ? &Hr : nullptr, r ? &Er : nullptr);
    for (std::size_t q = 0; q < xs.size(); ++q) {
        const double v = xs[q] - x;
        if (v == 0.0) continue;
        const double log_v = std::log(std::fabs(v));
        s[q] -= H[q] * log_v;
        if (r) r[q] -= Hr[q] * log_v;
    }
}


void derivative_smooth_part_samples(const KernelTable& kernel, double x, const std::vector<ViscousTerm>& terms,
                                    const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                                    std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er, int power) {
    const int count = static_cast<int>(xs.size());
    const std::vector<double>& w = thread_sample_points(xs, x, 1.0);
    if (every_term_windowed(kernel.parameters())) {
        // dF/dw - H' ln|v| with dF/dw by its terms (KernelTable::dFdw_values). As -G - (kl/mu) ln mu + (kl/mu) ln|v| it
        // carried the rounding of (kl/mu) ln|v/mu| where it is ~1/v (|v| >> mu): the parabolic punch's slow-motion noise
        // (docs/method.md section 6). At v = 0 the limit, -G(0) - sum_i (kl_i/mu_i) ln mu_i.
        kernel.dFdw_values(w.data(), count, s, r);
        log_coefficients_at_samples<true>(terms, w, H, E, r ? &Hr : nullptr, r ? &Er : nullptr, power);
        const double at_zero = windowed_derivative_limit_at_zero(kernel);
        for (int q = 0; q < count; ++q) {
            const double v = xs[q] - x, log_v = v == 0.0 ? 0.0 : std::log(std::fabs(v));
            s[q] = v == 0.0 ? at_zero : s[q] - H[q] * log_v;
            if (r) r[q] = v == 0.0 ? at_zero : r[q] - Hr[q] * log_v;
        }
        return;
    }
    kernel.G_values(w.data(), count, s, separable_mu_min, r);
    if (terms.empty()) {
        for (int q = 0; q < count; ++q) s[q] = -s[q];
        if (r)
            for (int q = 0; q < count; ++q) r[q] = -r[q];
        return;
    }
    double shift = 0.0, slope = 0.0;  // sum_i (kl_i/mu_i) ln mu_i, sum over the windowed terms of kl_i/mu_i
    for (const ViscousTerm& t : terms) shift += t.kl / t.mu * std::log(t.mu), slope += t.mu < separable_mu_min ? t.kl / t.mu : 0.0;
    log_coefficients_at_samples<true>(terms, w, H, E, r ? &Hr : nullptr, r ? &Er : nullptr, power);
    for (int q = 0; q < count; ++q) {
        const double v = xs[q] - x, log_v = v == 0.0 ? 0.0 : std::log(std::fabs(v));
        s[q] = -s[q] - shift + (v == 0.0 ? 0.0 : (slope - H[q]) * log_v);
        if (r) r[q] = -r[q] - shift + (v == 0.0 ? 0.0 : (slope - Hr[q]) * log_v);
    }
}

double windowed_reach(const LayerParameters& p, double l, double per_mu) {
    double mu = 0.0;
    for (const ViscousTerm& t : p.terms())
        if (t.mu < separable_mu_min) mu = std::max(mu, t.mu);
    return per_mu * mu / l;
}


long SmoothPartTable::half_count(const LayerParameters& p, double l, int m, double per_mu) {
    double h = std::min(step_per_fine_spacing * 2.0 * l / m, p.eps / nodes_per_eps);
    for (const ViscousTerm& t : p.terms())
        if (t.mu < separable_mu_min) h = std::min(h, t.mu / per_mu);
    return std::max(static_cast<long>(std::ceil(2.0 * l / h)), static_cast<long>(TaylorTable::taps));
}

SmoothPartTable::SmoothPartTable(const KernelTable& kernel, double l, int m)
    : SmoothPartTable(kernel.parameters(), l, m, [&kernel, l](const std::vector<double>& v, double* s, double* r, std::vector<double>& H,
                                                             std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er) {
          smooth_part_samples(kernel, l, 0.0, kernel.parameters().terms(), v, s, r, H, E, Hr, Er);
      }) {}

SmoothPartTable::SmoothPartTable(const LayerParameters& p, double l, int m, const Fill& fill, double per_mu)
    : l_(l), fill_(fill) {
    const std::vector<ViscousTerm> terms = p.terms();
    const long J = half_count(p, l, m, per_mu);
    const double h = 2.0 * l / static_cast<double>(J);
    std::vector<double> v(J + 1), s(J + 1), r(J + 1), H, E, Hr, Er;
    for (long j = 0; j <= J; ++j) v[j] = (j == J ? 2.0 * l : static_cast<double>(j) * h) / l;
    fill(v, s.data(), r.data(), H, E, Hr, Er);
    const std::size_t nodes = v.size();
    if (!terms.empty() && (H.size() != nodes || E.size() != nodes || Hr.size() != nodes || Er.size() != nodes))
        throw std::logic_error("SmoothPartTable: the fill left H, E (Hr, Er) not at every node");
    s_ = TaylorTable(h, J, s.data(), r.data());
    if (terms.empty()) return;
    reach_ = windowed_reach(p, l, log_window_support) * l;  // H = 0 beyond
    if (reach_ > 0) {  // the nodes up to reach_ and a stencil beyond: every read there centred
        const long J_H = std::min(J, static_cast<long>(std::ceil(reach_ / h)) + TaylorTable::taps);
        h_ = TaylorTable(h, J_H, H.data(), Hr.data());
    }
    if (std::any_of(terms.begin(), terms.end(), [](const ViscousTerm& t) { return t.mu >= separable_mu_min; }))
        e_ = TaylorTable(h, J, E.data(), Er.data());
}

void SmoothPartTable::samples(double x, const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                              std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er) const {
    const int count = static_cast<int>(xs.size());
    H.resize(count), E.resize(e_.empty() ? 0 : count);
    if (r) Hr.resize(count), Er.resize(e_.empty() ? 0 : count);
    thread_local std::vector<int> ends;  // the points whose nearest node's stencil is one-sided
    ends.clear();
    for (int q = 0; q < count; ++q) {
        const double w = l_ * (xs[q] - x);
        const TaylorTable::Point p = s_.point(w);
        if (!s_.centred(p)) {
            ends.push_back(q);
            continue;
        }
        s[q] = s_.at(p);
        const bool windowed = !h_.empty() && std::fabs(w) <= reach_;  // h_'s stencils are centred there
        H[q] = windowed ? h_.at(p) : 0.0;
        if (r) r[q] = s_.mirrored(p), Hr[q] = windowed ? h_.mirrored(p) : 0.0;
        if (e_.empty()) continue;
        E[q] = e_.at(p);
        if (r) Er[q] = e_.mirrored(p);
    }
    if (ends.empty()) return;
    // Directly (fill_, the row at x = 0 at v = w/l): a one-sided stencil carries up to 30x its nodes' rounding (the
    // last node; 25x, 5.9x, 2.8x, 1.9x at the next four), the centred ones at most 1.62x. Few: the edge rows' samples
    // near the opposite edge (|w| > 2 l - 5.5 h).
    thread_local std::vector<double> v, sd, rd, Hd, Ed, Hrd, Erd;
    v.resize(ends.size()), sd.resize(ends.size()), rd.resize(ends.size());
    for (std::size_t i = 0; i < ends.size(); ++i) v[i] = xs[ends[i]] - x;
    Hd.clear(), Ed.clear(), Hrd.clear(), Erd.clear();  // left empty by an elastic fill
    fill_(v, sd.data(), rd.data(), Hd, Ed, Hrd, Erd);
    const bool viscous = Hd.size() == ends.size();
    for (std::size_t i = 0; i < ends.size(); ++i) {
        const int q = ends[i];
        s[q] = sd[i], H[q] = viscous ? Hd[i] : 0.0;
        if (!E.empty()) E[q] = Ed[i];
        if (!r) continue;
        r[q] = rd[i], Hr[q] = viscous ? Hrd[i] : 0.0;
        if (!Er.empty()) Er[q] = Erd[i];
    }
}

}  // namespace punchkit::detail
