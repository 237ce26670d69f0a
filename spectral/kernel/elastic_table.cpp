#include "spectral/kernel/elastic_table.hpp"

#include <fftw3.h>

#include <atomic>
#include <cmath>

#include "spectral/detail/fftw_plan.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "punchkit/layer_symbol.hpp"

namespace punchkit {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double symbol_step = 1.0 / 32.0;   // u-grid step h: trapezoid error ~ exp(-2 pi u0 / h)
constexpr long symbol_samples = 8192;        // M: u in [0, 256]; t_k = k pi/(M h) = k pi/256
constexpr int halo = UniformGrid::points;    // extra nodes so that the stencil never leaves the grid

std::atomic<long> build_count{0};

// One real-to-real transform y = T x with FFTW.
std::vector<double> r2r(std::vector<double> x, fftw_r2r_kind kind) {
    std::vector<double> y(x.size());
    const FftwPlan plan(
        [&] { return fftw_plan_r2r_1d(static_cast<int>(x.size()), x.data(), y.data(), kind, FFTW_ESTIMATE); });
    plan.execute();
    return y;
}

}  // namespace

long ElasticTable::builds() noexcept { return build_count.load(); }

// ---------------------------------------------------------------- ElasticTable
ElasticTable::ElasticTable(double kappa) : kappa_(kappa) {
    ++build_count;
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

}  // namespace punchkit
