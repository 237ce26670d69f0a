#include "spectral/kernel/extended_elastic_table.hpp"

#include <fftw3.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>

#include "punchkit/errors.hpp"
#include "spectral/detail/fftw_plan.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/kernel/extended_grid.hpp"
#include "spectral/kernel/layer_symbol_impl.hpp"

namespace punchkit {
namespace {

constexpr long double pi = extended_pi;
constexpr long symbol_samples = 8192;                    // u in [0, 256] on u = j/32 (as ElasticTable)
constexpr long double symbol_step = 1.0L / 32.0L;
constexpr long double remainder_limit = 90.0L;           // rem(90) ~ e^{-0.74 * 90} ~ 1e-29: dropped beyond

// ln(|t| coth(pi|t|/4)) = ln(4/pi) + ln(x/tanh x), x = pi|t|/4, accurate for every t (x/tanh x -> 1 at 0).
long double log_t_coth(long double t) {
    const long double x = 0.25L * pi * fabsl(t);
    const long double log_4_over_pi = 0.241564475270490444691037554084886L;
    if (x < 1e-5L) return log_4_over_pi + x * x / 3.0L;
    if (x > 23.0L) return log_4_over_pi + logl(x);  // ln tanh x = -2e^{-2x}: below 1e-20
    return log_4_over_pi + logl(x / tanhl(x));
}

// d/dt ln(|t| coth(pi|t|/4)) = (pi/4) sgn(t) (sinh 2x - 2x)/(x sinh 2x): the difference by its series below 2x = 1.
long double log_t_coth_derivative(long double t) {
    const long double x = 0.25L * pi * fabsl(t), y = 2.0L * x;
    if (x == 0.0L) return 0.0L;
    long double difference;  // sinh y - y
    if (y <= 1.0L) {
        long double term = y, sum = 0.0L;
        for (int k = 1; k <= 12; ++k) {  // y^(2k+1)/(2k+1)!: below 1e-23 of the sum by k = 12
            term *= y * y / ((2.0L * k) * (2.0L * k + 1.0L));
            sum += term;
        }
        difference = sum;
    } else {
        difference = sinhl(y) - y;
    }
    const long double g = y > 11000.0L ? 1.0L / x : difference / (x * sinhl(y));  // sinh overflows long double near 11356
    return copysignl(0.25L * pi * g, t);
}

}  // namespace

bool long_double_is_extended() noexcept {
    return PUNCHKIT_HAVE_FFTW3L && long_double_is_wider;
}

ExtendedElasticTable::ExtendedElasticTable(double kappa) {
#if PUNCHKIT_HAVE_FFTW3L
    const long M = symbol_samples;
    std::vector<long double> r(M + 1), y(M + 1);
    for (long j = 0; j <= M; ++j) r[j] = detail::layer_symbol_remainder<long double>(j * symbol_step, kappa);
    FftwlPlan([&] { return fftwl_plan_r2r_1d(static_cast<int>(M + 1), r.data(), y.data(), FFTW_REDFT00, FFTW_ESTIMATE); })
        .execute();
    rem_.resize(M + 1);
    for (long k = 0; k <= M; ++k) rem_[k] = 0.5L * symbol_step * y[k];  // (h/2) REDFT00(r)_k
    // -int u r(u) sin(u t_k) du by the trapezoid rule (u r vanishes at u = 0, sin at u = 256): -(h/2) RODFT00(u r)_{k-1},
    // u t_k = pi j k/M.
    std::vector<long double> ur(M - 1), s(M - 1);
    for (long j = 1; j < M; ++j) ur[j - 1] = j * symbol_step * r[j];
    FftwlPlan([&] { return fftwl_plan_r2r_1d(static_cast<int>(M - 1), ur.data(), s.data(), FFTW_RODFT00, FFTW_ESTIMATE); })
        .execute();
    rem_derivative_.assign(M + 1, 0.0L);
    for (long k = 1; k < M; ++k) rem_derivative_[k] = -0.5L * symbol_step * s[k - 1];
#else
    (void)kappa;
    throw NumericalFailure("punchkit was built without FFTW's long double library (fftw3l): no extended table");
#endif
}

long double ExtendedElasticTable::remainder(long double t) const {
    if (!(fabsl(t) <= remainder_limit)) return 0.0L;
    const ExtendedStencil s = extended_stencil(fabsl(t));
    long double sum = 0.0L;  // the even extension below t = 0
    for (int j = 0; j < extended_stencil_points; ++j) sum += s.weight[j] * rem_[static_cast<std::size_t>(std::labs(s.first + j))];
    return sum;
}

long double ExtendedElasticTable::F1(long double t) const { return log_t_coth(t) + remainder(t); }

long double ExtendedElasticTable::F1_node(long k) const {
    const long double t = k * extended_grid_step;
    return log_t_coth(t) + (fabsl(t) <= remainder_limit ? rem_[static_cast<std::size_t>(std::labs(k))] : 0.0L);
}

long double ExtendedElasticTable::F1_derivative_node(long k) const {
    const long double t = k * extended_grid_step;
    const long double rem = fabsl(t) <= remainder_limit ? rem_derivative_[static_cast<std::size_t>(std::labs(k))] : 0.0L;
    return log_t_coth_derivative(t) + (k < 0 ? -rem : rem);
}

long double ExtendedElasticTable::K1(long double t) const {  // ln coth x = log1p(2/(e^{2x} - 1)), x = pi|t|/4
    const long double x = 0.25L * extended_pi * fabsl(t);
    return log1pl(2.0L / expm1l(2.0L * x)) + remainder(t);
}

namespace {
struct SharedTables {
    std::map<double, std::shared_ptr<const ExtendedElasticTable>> tables;
    std::mutex m;
};
SharedTables& shared_tables() {
    static SharedTables s;
    return s;
}
}  // namespace

std::shared_ptr<const ExtendedElasticTable> ExtendedElasticTable::shared(double kappa) {
    SharedTables& s = shared_tables();
    return detail::shared_cached(s.tables, s.m, kappa, [&] { return std::make_shared<const ExtendedElasticTable>(kappa); }, 64);
}

void ExtendedElasticTable::clear_cache() {
    SharedTables& s = shared_tables();
    std::lock_guard<std::mutex> lock(s.m);
    s.tables.clear();
}

}  // namespace punchkit
