#pragma once
/// \file windowed_log.hpp
/// Product integration of a windowed logarithm, for the kernel's singular part when mu < 1.
///
/// For mu >= 1 the singular part kl (e^{w/mu} - 1) ln|w| is split off globally (it is separable),
/// but that multiplies by e^{2/mu}. Below, punchkit splits off only the windowed part
/// h(w) ln|w| with h(w) = chi(w/mu) (e^{w/mu} - 1) (or chi e^{w/mu}), chi(s) = exp(-(s/sigma)^8):
/// h is entire and bounded by e^{2.4}, and the remainder (1 - chi) ... ln|w| is C^8 at w = 0, so the
/// plain Gauss–Chebyshev rule on it errs like (h_node/mu)^10. The windowed log part is integrated
/// exactly for the degree-(M-1) Chebyshev interpolant of (density x h) on M >= N fine nodes:
///   -int_0^pi f(psi) h(cos psi - x) ln|cos psi - x| dpsi ~ (pi/M) sum_q Lg^M(x, x_q) h(x_q - x) f(psi_q),
/// Lg^M(x, x_q) = ln 2 + 2 sum_{m<M} cos(m psi_q) cos(m arccos x)/m (relation 3.5), one REDFT01 per x (detail::Dct).

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace punchkit {

namespace detail {
class Dct;  // spectral/detail/fast_dct.hpp
}

/// The window chi(s) = exp(-(s/1.5)^8) (chi(0) = 1, chi < 1e-17 for |s| > 2.4; exactly 0 for |s| > 3).
inline constexpr double log_window_support = 3.0;  ///< chi(s) = 0 for |s| > this (the windowed functions too)
double log_window(double s);
/// chi(s) expm1(s) and chi(s) exp(s), 0 where chi vanishes (no 0 * inf for large s).
double windowed_expm1(double s);
double windowed_exp(double s);
/// d/ds [chi(s) expm1(s)] (the windowed log coefficient of dF/dw, times mu).
double windowed_expm1_derivative(double s);
/// A windowed coefficient at s and at -s (plus, minus) from one window and one expm1 (chi is even, expm1(-s) =
/// -expm1(s)/(1 + expm1(s)) with |s| <= 3): the two mirrored rows of a symmetric grid at once. Within a few ulps of
/// the one-sided functions.
struct WindowedPair {
    double plus, minus;
};
WindowedPair windowed_expm1_pair(double s);
/// power 8: the derivative of windowed_expm1 at +-s; power 12: of chi_12(s) expm1(s) with the flatter window
/// chi_12(s) = exp(-(s/1.5)^12), whose split leaves a C^11 remainder (1 - chi_12) e^s - chi_12' expm1(s) times ln|w|
/// (C^7 with chi): smooth enough to be sampled on the kernel's own coarse grid (the derivative rows' split).
WindowedPair windowed_expm1_derivative_pair(double s, int power = 8);

class WindowedLogRow {
public:
    explicit WindowedLogRow(int m);  ///< plans the length-m transform once
    ~WindowedLogRow();
    WindowedLogRow(const WindowedLogRow&) = delete;
    WindowedLogRow& operator=(const WindowedLogRow&) = delete;

    int size() const noexcept { return m_; }
    const std::vector<double>& nodes() const noexcept { return x_; }    ///< x_q = cos psi_q (zeros of T_M)
    const std::vector<double>& angles() const noexcept { return psi_; }
    /// c_q = Lg^M(cos theta, x_q) h(x_q - cos theta), q = 0..M-1, for an h that vanishes where |w| > support: it is
    /// called only inside (a window of width ~mu covers a fraction of the nodes).
    const std::vector<double>& row(double theta, const std::function<double(double)>& h, double support = HUGE_VAL);
    /// Lg^M(cos theta, x_q), q = 0..M-1 (the caller multiplies by its samples of h).
    const std::vector<double>& log_row(double theta);

private:
    int m_;
    std::vector<double> x_, psi_, inverse_, in_, out_;  // inverse_[k] = 1/k
    std::unique_ptr<detail::Dct> plan_;
};

/// Suggested fine size for a coarse size n and wake length mu: resolves h (scale mu) and the
/// product with a degree-n density: max(2n, windowed_fine_points_per_mu/mu), rounded up to a power of 2.
inline constexpr double windowed_fine_points_per_mu = 48.0;
int windowed_fine_size(int n, double mu);

}  // namespace punchkit
