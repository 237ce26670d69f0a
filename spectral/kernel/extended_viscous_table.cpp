#include "spectral/kernel/extended_viscous_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "punchkit/errors.hpp"
#include "punchkit/layer_symbol.hpp"
#include "spectral/bases/gauss_rules.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/extended_elastic_table.hpp"

namespace punchkit {
namespace {

// The n-point Gauss–Legendre rule of a cell [t_k, t_k + h] with the wake's weight (1/c) e^{-(tau - t_k)/c}: offsets x
// from the cell's left node and weights w.
struct CellRule {
    std::vector<long double> x, w;
};
CellRule wake_cell_rule(int n, long double h, long double c) {
    const ExtendedQuadratureRule& gl = gauss_legendre_extended(n);
    CellRule r{std::vector<long double>(n), std::vector<long double>(n)};
    for (int i = 0; i < n; ++i) {
        r.x[i] = 0.5L * h * (1.0L + gl.node[i]);
        r.w[i] = 0.5L * h * gl.weight[i] * expl(-r.x[i] / c) / c;
    }
    return r;
}

// Ein(z) = sum_{n>=1} (-1)^{n+1} z^n/(n n!), for the small |z| = h/c of the cells next to t = 0.
long double ein(long double z) {
    long double term = 1.0L, sum = 0.0L;
    for (int n = 1; n < 60; ++n) {
        term *= z / n;
        const long double add = (n % 2 ? term : -term) / n;
        sum += add;
        if (fabsl(add) <= 1e-22L * fabsl(sum)) break;
    }
    return sum;
}

// Cells from the log's nearest one on that need more than 8 points: the 8-point rule on [k h, (k+1) h] with -ln|tau|
// errs like rho^-16, rho = z + sqrt(z^2 - 1), z = 2k + 1 (5.6e-13 for k = 1, 9e-21 for k = 4); 32 points there.
constexpr long near_cells = 6;
// Beyond, K1 = F1 - ln|t| ~ e^{-u0 |t|} is below 1e-23 (u0 = layer_symbol_strip).
long double decay_length(double kappa) { return 53.0L / layer_symbol_strip(kappa) + 5.0L; }

}  // namespace

// K2(t_k) = (1/c) int_{t_k}^{t_k + h} e^{-(tau - t_k)/c} K1(tau) dtau + e^{-h/c} K2(t_{k+1}), swept down from beyond the
// decay length (K2 = 0 there), as ViscousTable's recursion: the cells next to tau = 0 take F1 by 8 points and -ln|tau|
// exactly (Ein), the next near_cells K1 by 32 points, the others by 8. Then W = K2 - expm1(t/c) ln|t|.
ExtendedViscousTable::ExtendedViscousTable(const ExtendedElasticTable& e, double kappa, long double c, double t_max)
    : c_(c) {
    if (!(c >= 1.0L)) throw InvalidParameter("mu/eps", static_cast<double>(c), ">= 1 for the long double viscous table");
    // t_max/c <= 1e4 keeps expm1(t/c) (and the table's size) finite; the assemblies ask for t_max = w_max/eps, c = mu/eps
    if (!(t_max >= 0.0 && t_max / c <= 1e4L)) throw InvalidParameter("t_max", t_max, "in [0, 1e4 mu/eps]");
    const long double h = extended_grid_step, C = c;
    K_ = static_cast<long>(std::ceil(t_max / static_cast<double>(h))) + extended_stencil_points;
    const long double decay = decay_length(kappa);
    const long top = std::max(K_, static_cast<long>(ceill(decay / h)));
    const CellRule coarse = wake_cell_rule(8, h, C), near = wake_cell_rule(32, h, C);
    const long double s_step = h / C, rho = expl(-s_step), log_h = logl(h);
    // (1/c) int over [0, h] of e^{-tau/c} (-ln tau), and over [-h, 0] of e^{-(tau + h)/c} (-ln|tau|)
    const long double log_right = expm1l(-s_step) * log_h + ein(s_step);
    const long double log_left = expm1l(-s_step) * log_h - rho * ein(-s_step);
    auto integral = [](const CellRule& r, long double t, auto f) {
        long double sum = 0.0L;
        for (std::size_t i = 0; i < r.x.size(); ++i) sum += r.w[i] * f(t + r.x[i]);
        return sum;
    };
    auto cell = [&](long k) -> long double {
        const long double t = k * h;
        if (t > decay || t + h < -decay) return 0.0L;
        if (k == 0 || k == -1)
            return integral(coarse, t, [&e](long double x) { return e.F1(x); }) + (k == 0 ? log_right : log_left);
        const bool is_near = (k >= 1 && k <= near_cells) || (k <= -2 && k >= -1 - near_cells);
        return integral(is_near ? near : coarse, t, [&e](long double x) { return e.K1(x); });
    };
    w_.assign(2 * K_ + 1, 0.0L);
    auto store = [&](long k, long double k2) {
        const long double t = k * h;
        w_[k + K_] = k == 0 ? k2 : k2 - expm1l(t / C) * logl(fabsl(t));
    };
    if (top == K_) store(K_, 0.0L);
    long double k2 = 0.0L;
    for (long k = top - 1; k >= -K_; --k) {
        k2 = cell(k) + rho * k2;
        if (k <= K_) store(k, k2);
    }
}

long double ExtendedViscousTable::W(const ExtendedStencil& s) const {
    const long from = s.first + K_;
    if (from < 0 || from + extended_stencil_points > static_cast<long>(w_.size()))
        throw NumericalFailure("long double viscous table: t outside the table");
    long double sum = 0.0L;
    for (int j = 0; j < extended_stencil_points; ++j) sum += s.weight[j] * w_[from + j];
    return sum;
}

long double ExtendedViscousTable::W_node(long k) const {
    if (k < -K_ || k > K_) throw NumericalFailure("long double viscous table: node outside the table");
    return w_[k + K_];
}

namespace {
struct SharedTables {
    std::map<std::tuple<double, double, double, long>, std::shared_ptr<const ExtendedViscousTable>> tables;
    std::mutex m;
};
SharedTables& shared_tables() {
    static SharedTables s;
    return s;
}
}  // namespace

std::shared_ptr<const ExtendedViscousTable> ExtendedViscousTable::shared(double kappa, double eps, double mu, double t_max) {
    // keyed as KernelTable's viscous tables: t_max rounded up to whole grid steps
    const long nodes = static_cast<long>(std::ceil(t_max / static_cast<double>(extended_grid_step)));
    SharedTables& s = shared_tables();
    return detail::shared_cached(
        s.tables, s.m, std::make_tuple(kappa, eps, mu, nodes),
        [&] {
            const long double c = static_cast<long double>(mu) / eps;
            return std::make_shared<const ExtendedViscousTable>(*ExtendedElasticTable::shared(kappa), kappa, c,
                                                                nodes * static_cast<double>(extended_grid_step));
        },
        64);
}

void ExtendedViscousTable::clear_cache() {
    SharedTables& s = shared_tables();
    std::lock_guard<std::mutex> lock(s.m);
    s.tables.clear();
}

}  // namespace punchkit
