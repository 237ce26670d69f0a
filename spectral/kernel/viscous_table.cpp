#include "spectral/kernel/viscous_table.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>

#include "punchkit/layer_symbol.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "spectral/kernel/closed_forms.hpp"

namespace punchkit {
namespace {

constexpr double laguerre_limit = 0.05;      // c below which the wake average uses Gauss–Laguerre
constexpr int halo = UniformGrid::points;    // extra nodes so that the stencil never leaves the grid

std::atomic<long> build_count{0};

// ln|t_k + x_i| at the Gauss offsets x_i of the cells k = first..last-1 of the grid t_k = k step: the same for every
// (kappa, c), so one process-wide table, widened when a build needs more cells (every value computed as in the
// recursion: the same bits), saves the recursion 8 logarithms per cell. Stored one offset after the other (the
// recursion subtracts one offset's term from all cells at a time). Up to max_cells (8 MB); beyond, the recursion
// takes the logarithms itself.
class WakeLogs {
public:
    static constexpr long max_cells = 1L << 17;
    WakeLogs(double step, const std::vector<double>& gx, long first, long last)
        : step_(step), first_(first), last_(last), v_((last - first) * gx.size()) {
        for (std::size_t i = 0; i < gx.size(); ++i)
            for (long k = first; k < last; ++k)
                v_[i * (last - first) + (k - first)] = std::log(std::fabs(static_cast<double>(k) * step + gx[i]));
    }
    double step() const { return step_; }
    bool covers(long first, long last) const { return first >= first_ && last <= last_; }
    long first() const { return first_; }
    long last() const { return last_; }
    /// ln|t_k + x_i| for k = from.. (from >= first()).
    const double* offset(std::size_t i, long from) const { return v_.data() + i * (last_ - first_) + (from - first_); }

private:
    double step_;
    long first_, last_;
    std::vector<double> v_;
};

std::shared_ptr<const WakeLogs> wake_logs(double step, const std::vector<double>& gx, long first, long last) {
    static std::mutex m;
    static std::shared_ptr<const WakeLogs> shared;
    std::lock_guard<std::mutex> lock(m);
    const bool same_grid = shared && shared->step() == step;
    if (same_grid && shared->covers(first, last)) return shared;
    if (same_grid) first = std::min(first, shared->first()), last = std::max(last, shared->last());
    if (last - first > WakeLogs::max_cells) return nullptr;
    return shared = std::make_shared<const WakeLogs>(step, gx, first, last);
}

// The 8-point Gauss–Legendre rule of a cell [t_k, t_k + step] with the wake's weight (1/c) e^{-(tau - t_k)/c}: the
// offsets x from the cell's left node and the weights w.
struct CellRule {
    std::vector<double> x, w;
};
CellRule wake_cell_rule(double step, double c) {
    const QuadratureRule& gl = gauss_legendre(8);
    CellRule r{std::vector<double>(gl.node.size()), std::vector<double>(gl.node.size())};
    for (std::size_t i = 0; i < gl.node.size(); ++i) {
        r.x[i] = 0.5 * step * (1.0 + gl.node[i]);
        r.w[i] = 0.5 * step * gl.weight[i] * std::exp(-r.x[i] / c) / c;
    }
    return r;
}

// int_0^inf e^{-y} f(t_k + c y) dy at the nodes t_k of grid, less shift, into out (index k - grid.first()) by the
// 20-point Gauss–Laguerre rule (for an f analytic in |Im t| < 2: error ~(20!)^2 (c/2)^40 < 1e-27 for c <= 0.05).
template <class F>
void wake_average_by_laguerre(const UniformGrid& grid, double c, const F& f, double shift, std::vector<double>& out) {
    const QuadratureRule& rule = gauss_laguerre(20);
    for (long k = grid.first(); k <= grid.last(); ++k) {
        double a = 0.0;
        for (std::size_t i = 0; i < rule.node.size(); ++i) a += rule.weight[i] * f(grid.node(k) + c * rule.node[i]);
        out[k - grid.first()] = a - shift;
    }
}

// Distance beyond which K1(t) = -ln|t| + F1(t) is below 1e-19: K1 decays like exp(-u0 |t|).
double decay_length(double kappa) { return 44.0 / layer_symbol_strip(kappa) + 5.0; }

}  // namespace

long ViscousTable::builds() noexcept { return build_count.load(); }

// ---------------------------------------------------------------- ViscousTable
ViscousTable::ViscousTable(const ElasticTable& e, double c, double t_max) : c_(c) {
    ++build_count;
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
    wake_average_by_laguerre(grid_, c_, [&e](double t) { return e.F1(t); }, std::log(c_) - euler_gamma, b_);
}

// K2(t_k) = (1/c) int_{t_k}^{t_{k+1}} e^{-(tau - t_k)/c} K1(tau) dtau + e^{-step/c} K2(t_{k+1}),
// swept down from a node beyond which K1 < 1e-19 (K2 = 0 there). The step integral uses
// 8-point Gauss–Legendre on the smooth F1 and, on the two cells next to tau = 0, the exact
// integral of -ln|tau| (via Ein). Then B = K2 - (F4(t/c) - gamma); K2 itself is kept too (K2_nodes).
void ViscousTable::build_by_recursion(const ElasticTable& e) {
    const double step = grid_.step(), c = c_;
    const double rho = std::exp(-step / c);
    const double s_step = step / c;
    const double log_step = std::log(step);
    // (1/c) int over [0, step] of e^{-tau/c} (-ln tau), and over [-step, 0] of e^{-(tau+step)/c} (-ln|tau|)
    const double log_cell_right = std::expm1(-s_step) * log_step + ein(s_step);
    const double log_cell_left = std::expm1(-s_step) * log_step - rho * ein(-s_step);

    const CellRule rule = wake_cell_rule(step, c);
    const std::vector<double>&gx = rule.x, &gw = rule.w;
    // The Gauss points sit at the same offsets in every cell and the viscous grid is the elastic one,
    // so sum_i gw_i F1(t_k + gx_i) is one fixed 10-weight stencil on the F1 nodes (mirrored for t < 0):
    // one dot product per cell instead of 8 interpolations.
    const UniformGrid& eg = e.grid();
    UniformGrid::Stencil right{}, left{};  // cells [t_k, t_k+1] with k >= 0, and their mirror images
    for (std::size_t i = 0; i < gx.size(); ++i) {
        const UniformGrid::Stencil a = eg.stencil(eg.node(10) + gx[i]), b = eg.stencil(eg.node(11) - gx[i]);
        for (int p = 0; p < UniformGrid::points; ++p) right.weight[p] += gw[i] * a.weight[p], left.weight[p] += gw[i] * b.weight[p];
        right.first = a.first - 10, left.first = b.first - 10;  // relative to the cell index
    }
    auto on_table = [&](long k, double t) {  // the cell's stencil is the shifted right/left one
        const long m = k >= 0 ? k : -k - 1;  // |tau| lies in cell m of the elastic grid
        const long s_first = (k >= 0 ? right.first : left.first) + m;
        return std::fabs(t) + step < ElasticTable::asymptotic_limit && s_first >= eg.first() &&
               s_first + UniformGrid::points - 1 <= eg.last();
    };
    auto cell_F1 = [&](long k, double t) {
        UniformGrid::Stencil s = k >= 0 ? right : left;
        s.first += k >= 0 ? k : -k - 1;
        if (on_table(k, t)) return e.F1(s);
        double sum = 0.0;
        for (std::size_t i = 0; i < gx.size(); ++i) sum += gw[i] * e.F1(t + gx[i]);
        return sum;
    };
    const long top = std::max(grid_.last(), static_cast<long>(std::ceil(decay_length(e.kappa()) / step)));
    const std::shared_ptr<const WakeLogs> logs = wake_logs(step, gx, grid_.first(), top);
    // The cells' integrals first, then the recursion. Every cell gets the scalar code's operations in its order (the
    // same bits) but the cells are independent, so each step runs over all cells at once (vectorizable): the F1
    // part, then the log terms one Gauss offset at a time.
    const long first = grid_.first(), count = top - first;
    std::vector<double> cells(count);
    long k0 = std::max(first, 0L), k1 = k0;  // cells k0..k1-1 >= 0 on the table: one correlation with the F1 nodes,
    while (k1 < top && on_table(k1, grid_.node(k1))) ++k1;  // UniformGrid::apply()'s two chains per cell
    if (k1 > k0) {
        std::vector<double> odd(k1 - k0, 0.0);
        double* even = cells.data() + (k0 - first);
        std::fill(even, even + (k1 - k0), 0.0);
        const double* f1 = e.F1_nodes().data() + (right.first + k0 - eg.first());
        for (int p = 0; p < UniformGrid::points; p += 2)
            for (long j = 0; j < k1 - k0; ++j)
                even[j] += right.weight[p] * f1[j + p], odd[j] += right.weight[p + 1] * f1[j + p + 1];
        for (long j = 0; j < k1 - k0; ++j) even[j] += odd[j];
    }
    for (long k = first; k < top; ++k)
        if (k < k0 || k >= k1) cells[k - first] = cell_F1(k, grid_.node(k));
    auto subtract_logs = [&](long from, long to) {  // cells from..to-1, none next to tau = 0
        if (from >= to) return;
        double* cell = cells.data() + (from - first);
        for (std::size_t i = 0; i < gx.size(); ++i) {
            const double* log_x = logs ? logs->offset(i, from) : nullptr;
            for (long j = 0; j < to - from; ++j)
                cell[j] -= gw[i] * (log_x ? log_x[j] : std::log(std::fabs(grid_.node(from + j) + gx[i])));
        }
    };
    subtract_logs(first, std::min(-1L, top));
    subtract_logs(1, top);
    if (first <= 0 && 0 < top) cells[-first] += log_cell_right;
    if (first <= -1 && -1 < top) cells[-1 - first] += log_cell_left;
    double k2 = 0.0;
    long k = top - 1;
    for (; k > grid_.last(); --k) k2 = cells[k - grid_.first()] + rho * k2;  // the wake beyond the table
    k2_.assign(grid_.size(), 0.0);
    for (; k >= grid_.first(); --k) {
        k2 = cells[k - grid_.first()] + rho * k2;
        b_[k - grid_.first()] = k2 - f4_minus_gamma(grid_.node(k) / c);
        k2_[k - grid_.first()] = k2;
    }
    if (top == grid_.last()) b_.back() = -f4_minus_gamma(grid_.node(top) / c);  // K2 = 0 there (k2_ as assigned)
}

const std::vector<double>& ViscousTable::D_nodes(const ElasticTable& e) const {
    std::call_once(d_built_, [&] { build_wake_derivative(e); });
    return d_;
}

// D(t_k) = (1/c) int_{t_k}^{t_{k+1}} e^{-(tau - t_k)/c} F1'(tau) dtau + e^{-step/c} D(t_{k+1}) (the cells by the 8-point
// rule: F1' is analytic), swept down from a node beyond which F1' = 1/tau to 1e-19, where D = e^{T/c} E1(T/c)/c; for
// c <= 0.05 the 20-point Gauss–Laguerre rule, as B. Against GSL's QAG of the definition (c = 0.1 ... 90, |t| <= 150):
// 2e-16 absolute; (A - F1)/c from B, the route of -G + (kl/mu) ln|w/mu|, cancels: 6e-14 at c = 0.1, 1e-13 at 0.03.
void ViscousTable::build_wake_derivative(const ElasticTable& e) const {
    d_.assign(grid_.size(), 0.0);
    const double c = c_;
    if (c <= laguerre_limit) return wake_average_by_laguerre(grid_, c, [&e](double t) { return e.dF1dt(t); }, 0.0, d_);
    const double step = grid_.step();
    // D is an average over ~c/step cells of F1' ~ 1/t, which does not decay: the recursion runs in double-double (d +
    // low, e^{-step/c} as rho + rho_low), else the roundings of its additions accumulate (c = 90: 3e-15, nearly constant
    // in t, which the parabolic punch's gamma absorbs: 6e-11 at eps = 0.01, mu = 0.9)
    // rho_low = e^{-x} - rho = rho (e^{-x - ln rho} - 1) ~ rho (-x - ln rho): ln rho is accurate to ~1e-16 |ln rho|, so
    // rho + rho_low is e^{-x} to ~1e-16 x (no long double, which is double on some platforms)
    const double x = step / c, rho = std::exp(-x), rho_low = rho * (-x - std::log(rho));
    const CellRule rule = wake_cell_rule(step, c);
    const long top = std::max(grid_.last(), static_cast<long>(std::ceil(decay_length(e.kappa()) / step)));
    double d = expint_e1_scaled(grid_.node(top) / c) / c, low = 0.0;
    if (top == grid_.last()) d_.back() = d;
    for (long k = top - 1; k >= grid_.first(); --k) {
        const double t = grid_.node(k);
        double cell = 0.0;
        for (std::size_t i = 0; i < rule.x.size(); ++i) cell += rule.w[i] * e.dF1dt(t + rule.x[i]);
        const double p = rho * d, p_error = std::fma(rho, d, -p);  // rho d = p + p_error exactly
        const double sum = cell + p, back = sum - cell;           // cell + p = sum + sum_error exactly
        const double sum_error = (cell - (sum - back)) + (p - back);
        low = rho * low + rho_low * d + p_error + sum_error;
        d = sum;
        if (k <= grid_.last()) d_[k - grid_.first()] = d + low;
    }
}

}  // namespace punchkit
