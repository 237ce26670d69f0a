#include "spectral/bases/windowed_log.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "spectral/detail/fft_sizes.hpp"
#include "spectral/detail/fast_dct.hpp"

namespace punchkit {

double log_window(double s) {
    if (std::fabs(s) > 3.0) return 0.0;  // exp(-256) below
    const double r = s / 1.5, r2 = r * r, r4 = r2 * r2;
    return std::exp(-r4 * r4);
}

double windowed_expm1(double s) { return std::fabs(s) > 3.0 ? 0.0 : log_window(s) * std::expm1(s); }
double windowed_exp(double s) { return std::fabs(s) > 3.0 ? 0.0 : log_window(s) * std::exp(s); }
double windowed_expm1_derivative(double s) {
    if (std::fabs(s) > 3.0) return 0.0;
    const double r = s / 1.5, r2 = r * r, r4 = r2 * r2;  // chi' = -(8/1.5) r^7 chi
    return log_window(s) * (std::exp(s) - (8.0 / 1.5) * r4 * r2 * r * std::expm1(s));
}

WindowedPair windowed_expm1_pair(double s) {
    if (std::fabs(s) > 3.0) return {0.0, 0.0};
    const double chi = log_window(s), e = std::expm1(s);
    return {chi * e, -chi * e / (1.0 + e)};
}
WindowedPair windowed_expm1_derivative_pair(double s, int power) {
    if (power != 8 && power != 12) throw std::invalid_argument("windowed_expm1_derivative_pair: power must be 8 or 12");
    if (std::fabs(s) > 3.0) return {0.0, 0.0};
    const double r = s / 1.5, r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double chi = power == 8 ? log_window(s) : std::exp(-r8 * r4);
    const double slope = (power / 1.5) * (power == 8 ? r4 * r2 * r : r8 * r2 * r);  // chi'(+-s) = -+slope chi
    const double e = std::expm1(s), minus = -e / (1.0 + e);  // expm1(-s)
    return {chi * ((1.0 + e) - slope * e), chi * (1.0 / (1.0 + e) + slope * minus)};
}

int windowed_fine_size(int n, double mu) {
    return detail::power_of_two_at_least(std::max(2.0 * n, std::ceil(windowed_fine_points_per_mu / mu)));
}

WindowedLogRow::WindowedLogRow(int m) : m_(m), x_(m), psi_(m), inverse_(m), in_(m), out_(m) {
    for (int k = 1; k < m; ++k) inverse_[k] = 1.0 / k;
    for (int q = 0; q < m; ++q) {
        psi_[q] = M_PI * (q + 0.5) / m;
        x_[q] = std::cos(psi_[q]);
    }
    plan_ = std::make_unique<detail::Dct>(m, FFTW_REDFT01, in_.data(), out_.data());
}

WindowedLogRow::~WindowedLogRow() = default;

const std::vector<double>& WindowedLogRow::log_row(double theta) {
    // cos(k theta) for k = k0 + j by the addition theorem from anchors cos, sin(k0 theta) (k0 a multiple of 32) and
    // cos, sin(j theta), j < 32: a few ulps like cos(k theta) itself (whose argument already carries k ulps), at
    // 1/16 of the sines and cosines (the plain recurrence would lose ~k ulps).
    constexpr int span = 32;
    std::array<double, span> cj, sj;
    for (int j = 0; j < span; ++j) cj[j] = std::cos(j * theta), sj[j] = std::sin(j * theta);
    for (int k0 = 0; k0 < m_; k0 += span) {
        const double c0 = std::cos(k0 * theta), s0 = std::sin(k0 * theta);
        for (int j = 0, k = k0; j < span && k < m_; ++j, ++k) in_[k] = (c0 * cj[j] - s0 * sj[j]) * inverse_[k];
    }
    in_[0] = std::log(2.0);
    plan_->execute();  // out_q = ln 2 + 2 sum_k cos(k theta) cos(k psi_q)/k
    return out_;
}

const std::vector<double>& WindowedLogRow::row(double theta, const std::function<double(double)>& h, double support) {
    log_row(theta);
    const double x = std::cos(theta), reach = support * (1.0 + 1e-12);  // margin: h's own cut-off rounds
    // x_q decreases with q: h only on [x - reach, x + reach], zero elsewhere (where the caller's h vanishes)
    const auto first = std::partition_point(x_.begin(), x_.end(), [&](double v) { return v - x > reach; });
    const auto last = std::partition_point(first, x_.end(), [&](double v) { return v - x >= -reach; });
    const auto a = first - x_.begin(), b = last - x_.begin();
    std::fill(out_.begin(), out_.begin() + a, 0.0);
    for (auto q = a; q < b; ++q) out_[q] *= h(x_[q] - x);
    std::fill(out_.begin() + b, out_.end(), 0.0);
    return out_;
}

}  // namespace punchkit
