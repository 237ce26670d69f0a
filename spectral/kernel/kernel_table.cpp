#include "punchkit/kernel.hpp"

#include <fftw3.h>

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "spectral/detail/fftw_lock.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "punchkit/errors.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "punchkit/layer_symbol.hpp"

namespace punchkit {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double symbol_step = 1.0 / 32.0;   // u-grid step h: trapezoid error ~ exp(-2 pi u0 / h)
constexpr long symbol_samples = 8192;        // M: u in [0, 256]; t_k = k pi/(M h) = k pi/256
constexpr double laguerre_limit = 0.05;      // c below which the wake average uses Gauss–Laguerre
constexpr int halo = UniformGrid::points;    // extra nodes so that the stencil never leaves the grid

std::atomic<long> elastic_builds{0}, viscous_builds{0};
// One real-to-real transform y = T x with FFTW.
std::vector<double> r2r(std::vector<double> x, fftw_r2r_kind kind) {
    std::vector<double> y(x.size());
    fftw_plan plan = fftw_locked_plan(
        [&] { return fftw_plan_r2r_1d(static_cast<int>(x.size()), x.data(), y.data(), kind, FFTW_ESTIMATE); });
    fftw_execute(plan);
    fftw_locked_destroy(plan);
    return y;
}

// Distance beyond which K1(t) = -ln|t| + F1(t) is below 1e-19: K1 decays like exp(-u0 |t|).
double decay_length(double kappa) { return 44.0 / layer_symbol_strip(kappa) + 5.0; }

}  // namespace

// ---------------------------------------------------------------- ElasticTable
ElasticTable::ElasticTable(double kappa) : kappa_(kappa) {
    ++elastic_builds;
    const long M = symbol_samples;
    const double h = symbol_step;
    // R(t_k) = h [r_0/2 + sum_{j>=1} r_j cos(pi j k/M)] = (h/2) REDFT00(r)_k   (r_M ~ 1e-220)
    std::vector<double> r(M + 1), ur(M - 1);
    for (long j = 0; j <= M; ++j) r[j] = layer_symbol_remainder(j * h, kappa);
    for (long j = 1; j < M; ++j) ur[j - 1] = j * h * r[j];
    const std::vector<double> cosine = r2r(r, FFTW_REDFT00);
    const std::vector<double> sine = r2r(ur, FFTW_RODFT00);  // R'(t_k) = -(h/2) RODFT00(u r)_{k-1}

    grid_ = UniformGrid(pi / (M * h), -halo, M);
    f1_.resize(grid_.size());
    df1_.resize(grid_.size());
    for (long k = 0; k <= M; ++k) {
        const double t = grid_.node(k);
        const double dR = (k == 0 || k == M) ? 0.0 : -0.5 * h * sine[k - 1];
        f1_[k + halo] = log_t_coth(t) + 0.5 * h * cosine[k];
        df1_[k + halo] = log_t_coth_derivative(t) + dR;
    }
    for (long k = 1; k <= halo; ++k) {  // F1 even, F1' odd
        f1_[halo - k] = f1_[halo + k];
        df1_[halo - k] = -df1_[halo + k];
    }
}

double ElasticTable::F1(double t) const {
    if (std::fabs(t) > asymptotic_limit) return std::log(std::fabs(t));
    return F1(grid_.stencil(std::fabs(t)));
}

double ElasticTable::dF1dt(double t) const {
    if (std::fabs(t) > asymptotic_limit) return 1.0 / t;
    const double d = dF1dt(grid_.stencil(std::fabs(t)));
    return t < 0 ? -d : d;
}

// ---------------------------------------------------------------- ViscousTable
ViscousTable::ViscousTable(const ElasticTable& e, double c, double t_max) : c_(c) {
    ++viscous_builds;
    const double step = e.grid().step();
    const long K = static_cast<long>(std::ceil(t_max / step)) + halo;
    grid_ = UniformGrid(step, -K, K);
    b_.assign(grid_.size(), 0.0);
    if (c <= laguerre_limit)
        build_by_laguerre(e);
    else
        build_by_recursion(e);
    if (grid_.node(K) / c <= 3.0) {
        e4_.resize(grid_.size());
        em1_.resize(grid_.size());
        for (long k = 0; k <= K; ++k) {
            const auto [ep, em] = f4_regular_pair(grid_.node(k) / c);
            e4_[k + K] = ep, e4_[K - k] = em;
            em1_[k + K] = std::expm1(grid_.node(k) / c), em1_[K - k] = std::expm1(-grid_.node(k) / c);
        }
    }
}

// A(t) = F1 + F2 + F3 = int_0^inf e^{-y} F1(t + c y) dy, B = A - ln c + gamma; F1 is analytic in
// |Im t| < 2, so the 20-point rule errs by about (20!)^2 (c/2)^40 < 1e-27 for c <= 0.05.
void ViscousTable::build_by_laguerre(const ElasticTable& e) {
    const QuadratureRule& rule = gauss_laguerre(20);
    const double shift = std::log(c_) - euler_gamma;
    for (long k = grid_.first(); k <= grid_.last(); ++k) {
        const double t = grid_.node(k);
        double a = 0.0;
        for (std::size_t i = 0; i < rule.node.size(); ++i) a += rule.weight[i] * e.F1(t + c_ * rule.node[i]);
        b_[k - grid_.first()] = a - shift;
    }
}

// K2(t_k) = (1/c) int_{t_k}^{t_{k+1}} e^{-(tau - t_k)/c} K1(tau) dtau + e^{-step/c} K2(t_{k+1}),
// swept down from a node beyond which K1 < 1e-19 (K2 = 0 there). The step integral uses
// 8-point Gauss–Legendre on the smooth F1 and, on the two cells next to tau = 0, the exact
// integral of -ln|tau| (via Ein). Then B = K2 - (F4(t/c) - gamma).
void ViscousTable::build_by_recursion(const ElasticTable& e) {
    const double step = grid_.step(), c = c_;
    const QuadratureRule& gl = gauss_legendre(8);
    const double rho = std::exp(-step / c);
    const double a = step / c;
    const double log_step = std::log(step);
    // (1/c) int over [0, step] of e^{-tau/c} (-ln tau), and over [-step, 0] of e^{-(tau+step)/c} (-ln|tau|)
    const double log_cell_right = std::expm1(-a) * log_step + ein(a);
    const double log_cell_left = std::expm1(-a) * log_step - rho * ein(-a);

    std::vector<double> gx(gl.node.size()), gw(gl.node.size());
    for (std::size_t i = 0; i < gl.node.size(); ++i) {
        const double x = 0.5 * step * (1.0 + gl.node[i]);  // offset from the cell's left node
        gx[i] = x;
        gw[i] = 0.5 * step * gl.weight[i] * std::exp(-x / c) / c;
    }
    // The Gauss points sit at the same offsets in every cell and the viscous grid is the elastic one,
    // so sum_i gw_i F1(t_k + gx_i) is one fixed 10-weight stencil on the F1 nodes (mirrored for t < 0):
    // one dot product per cell instead of 8 interpolations.
    const UniformGrid& eg = e.grid();
    UniformGrid::Stencil right, left;  // cells [t_k, t_k+1] with k >= 0, and their mirror images
    for (std::size_t i = 0; i < gx.size(); ++i) {
        const UniformGrid::Stencil a = eg.stencil(eg.node(10) + gx[i]), b = eg.stencil(eg.node(11) - gx[i]);
        for (int p = 0; p < UniformGrid::points; ++p) right.weight[p] += gw[i] * a.weight[p], left.weight[p] += gw[i] * b.weight[p];
        right.first = a.first - 10, left.first = b.first - 10;  // relative to the cell index
    }
    auto cell_F1 = [&](long k, double t) {
        const long m = k >= 0 ? k : -k - 1;  // |tau| lies in cell m of the elastic grid
        UniformGrid::Stencil s = k >= 0 ? right : left;
        s.first += m;
        if (std::fabs(t) + step < ElasticTable::asymptotic_limit && s.first >= eg.first() &&
            s.first + UniformGrid::points - 1 <= eg.last())
            return e.F1(s);
        double sum = 0.0;
        for (std::size_t i = 0; i < gx.size(); ++i) sum += gw[i] * e.F1(t + gx[i]);
        return sum;
    };
    const long top = std::max(grid_.last(), static_cast<long>(std::ceil(decay_length(e.kappa()) / step)));
    double k2 = 0.0;
    for (long k = top - 1; k >= grid_.first(); --k) {
        const double t = grid_.node(k);
        const bool next_to_zero = (k == 0 || k == -1);
        double cell = cell_F1(k, t);
        if (!next_to_zero)
            for (std::size_t i = 0; i < gx.size(); ++i) cell -= gw[i] * std::log(std::fabs(t + gx[i]));
        if (k == 0) cell += log_cell_right;
        if (k == -1) cell += log_cell_left;
        k2 = cell + rho * k2;
        if (k <= grid_.last()) b_[k - grid_.first()] = k2 - f4_minus_gamma(t / c);
    }
    if (top == grid_.last()) b_.back() = -f4_minus_gamma(grid_.node(top) / c);
}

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

std::mutex& fftw_planner_mutex() {
    static std::mutex m;
    return m;
}

KernelStatistics kernel_statistics() { return {elastic_builds.load(), viscous_builds.load()}; }

void clear_kernel_cache() {
    Cache& c = cache();
    std::lock_guard<std::mutex> lock(c.m);
    c.elastic.clear();
    c.viscous.clear();
}

// ---------------------------------------------------------------- KernelTable
KernelTable::KernelTable(const LayerParameters& p, const KernelTableOptions& opt) : p_(p), w_max_(opt.w_max) {
    p_.validate();
    require_positive("w_max", opt.w_max);
    const double t_max = opt.w_max / p.eps;
    if (p.viscous() && t_max > 1e6)
        throw InvalidParameter("eps", p.eps, "large enough that w_max/eps <= 1e6 (table size)");
    elastic_ = elastic_for(p.kappa, opt.use_cache);
    log_eps_ = std::log(p.eps);
    log_mu_ = std::log(p.mu);
    log_c_ = std::log(p.mu / p.eps);
    if (!p.viscous()) return;
    viscous_ = viscous_for(*elastic_, p.mu / p.eps, t_max, opt.use_cache);
    if (viscous_->has_exponential_tables()) {  // same grid indexing for all three node arrays
        const std::vector<double>&b = viscous_->B_nodes(), &e4 = viscous_->e4_nodes(), &em1 = viscous_->expm1_nodes();
        bx_.resize(b.size());
        for (std::size_t i = 0; i < b.size(); ++i) bx_[i] = b[i] + e4[i] - em1[i] * log_mu_;
    }
}

void KernelTable::check_w(double w) const {
    if (!(std::fabs(w) <= w_max_))
        throw InvalidParameter("w", w, "in [-w_max, w_max] with w_max = " + std::to_string(w_max_));
}

double KernelTable::B(double t) const { return viscous_->B(viscous_->grid().stencil(t)); }

double KernelTable::S(const Pieces& q) const { return q.b + std::log(viscous_->c()) - euler_gamma - q.f1; }

double KernelTable::F2(double t) const {
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    return 0.5 * (B(t) + B(-t)) + std::log(viscous_->c()) - euler_gamma - elastic_->F1(t);
}

double KernelTable::F3(double t) const {
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    return 0.5 * (B(t) - B(-t));
}

double KernelTable::F4(double s) { return f4(s); }

KernelTable::Pieces KernelTable::pieces(double w, bool need_derivative) const {
    check_w(w);
    Pieces q{};
    q.t = w / p_.eps;
    const double at = std::fabs(q.t);
    if (at <= ElasticTable::asymptotic_limit) {
        const auto st = elastic_->grid().stencil(at);
        q.f1 = elastic_->F1(st);
        if (need_derivative) q.df1 = (q.t < 0 ? -1.0 : 1.0) * elastic_->dF1dt(st);
    } else {
        q.f1 = std::log(at);
        q.df1 = 1.0 / q.t;
    }
    if (viscous_) {
        q.b = B(q.t);
        q.f4 = f4(w / p_.mu);
    }
    return q;
}

double KernelTable::K2(double w) const {
    if (!viscous_) throw InvalidParameter("kl", p_.kl, "> 0 for the viscous functions F2, F3, K2");
    return pieces(w, false).k2();
}

double KernelTable::F(double w) const {
    const Pieces q = pieces(w, false);
    return viscous_ ? q.f1 + p_.kl * q.k2() : q.f1;
}

double KernelTable::dFdw(double w) const { return all(w).dFdw; }

double KernelTable::G(double w) const { return all(w).G; }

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

KernelTable::Pair KernelTable::G_pair(double abs_w) const {
    const Local l = local(abs_w);
    const double d = -l.df1 / p_.eps;  // -F1'(t)/eps at +|w|; odd in w
    if (!viscous_) return {d, -d};
    const double k = p_.kl / p_.mu, base = log_c_ - l.f1;
    return {d - k * (l.b_plus + base + f4_minus_gamma(l.s)), -d - k * (l.b_minus + base + f4_minus_gamma(-l.s))};
}

KernelTable::Pair KernelTable::derivative_regular_pair(double abs_w) const {
    const Local l = local(abs_w, bx_.empty());
    const double d = -l.df1 / p_.eps;
    if (!viscous_) return {d, -d};
    const double k = p_.kl / p_.mu, base = -l.f1 - log_eps_;
    const Pair x = viscous_remainder(l);
    return {d - k * (base + x.plus), -d - k * (base + x.minus)};
}

KernelValues KernelTable::all(double w) const {
    const Pieces q = pieces(w, true);
    const double nan = std::nan("");
    KernelValues v{w, q.f1, nan, nan, f4(w / p_.mu), nan, q.f1, q.df1 / p_.eps, -q.df1 / p_.eps};
    if (viscous_) {
        const double s = S(q);  // F2 + F3
        v.F2 = F2(q.t);
        v.F3 = F3(q.t);
        v.K2 = q.k2();
        v.F = q.f1 + p_.kl * v.K2;
        v.dFdw = w == 0.0 ? nan : q.df1 / p_.eps + (p_.kl / p_.mu) * (s + q.f4 + std::log(std::fabs(w / p_.mu)));
        v.G = -q.df1 / p_.eps - (p_.kl / p_.mu) * (s + q.f4);
    }
    return v;
}

KernelTable::Pair KernelTable::F_pair(double abs_w) const {
    const Local l = local(abs_w);
    if (!viscous_) return {l.f1, l.f1};
    return {l.f1 + p_.kl * (l.b_plus + f4_minus_gamma(l.s)), l.f1 + p_.kl * (l.b_minus + f4_minus_gamma(-l.s))};
}

KernelTable::Pair KernelTable::regular_pair(double abs_w) const {
    // R = ln eps + F1 + kl [B + (E4(s) - gamma) - (e^s - 1) ln mu]: every bracketed term is small
    // when mu is large, so nothing cancels.
    const Local l = local(abs_w, bx_.empty());
    const double base = log_eps_ + l.f1;
    if (!viscous_) return {base, base};
    const Pair x = viscous_remainder(l);
    return {base + p_.kl * x.plus, base + p_.kl * x.minus};
}

}  // namespace punchkit
