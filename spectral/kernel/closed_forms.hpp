#pragma once
/// \file closed_forms.hpp
/// Closed-form pieces of the kernel that the fast path adds to its FFT tables.

namespace punchkit {

/// Euler's constant.
inline constexpr double euler_gamma = 0.57721566490153286061;

/// ln(|t| coth(pi |t| / 4)): the cosine transform of tanh(u)/u, int_0^inf tanh(u)/u cos(ut) du
/// = ln coth(pi|t|/4), plus ln|t|. Even and analytic (nearest singularities at t = +-2i);
/// value ln(4/pi) at t = 0.
double log_t_coth(double t);

/// d/dt of log_t_coth(t) = 1/t - (pi/2)/sinh(pi t/2), odd, evaluated without cancellation.
double log_t_coth_derivative(double t);

/// F4(s) = e^s Ei(-s) - ln|s| (paper, eq 2.5; Ei is the principal value), continuous with
/// F4(0) = Euler's gamma. Near 0: F4(s) = (e^s - 1) ln|s| + e^s (gamma + sum_{n>=1} (-s)^n/(n n!)).
double f4(double s);

/// F4(s) - gamma, accurate (no cancellation) for small |s|.
double f4_minus_gamma(double s);

/// E4(s) - gamma at s and -s from one series, where E4(s) = F4(s) - (e^s - 1) ln|s| = e^s (gamma - Ein(s))
/// is entire. Accurate for |s| <= 8; beyond, it is exponentially large and cancels against the log part.
struct EvenOddPair {
    double plus, minus;
};
EvenOddPair f4_regular_pair(double s);

/// F4(s) - gamma and F4(-s) - gamma for s >= 0 (one series for s <= 1, one Chebyshev panel beyond).
EvenOddPair f4_minus_gamma_pair(double s);
/// F4(s) - gamma at count signed points (the member of f4_minus_gamma_pair(|s|) for the sign of s): four points
/// at a time, the Chebyshev recurrences of those with 1 < |s| < 1024 side by side (one point's is a dependent chain).
/// reflected (may be null): the values at -s too, from the same panels and logarithms (both signs' chains side by side).
void f4_minus_gamma_values(const double* s, int count, double* out, double* reflected = nullptr);

/// W(s) = e^s Ei(-s) = F4(s) + ln|s| = F4'(s) at count signed points, computed directly (for |s| > 1 the
/// panels' scaled integrals without the logarithm, so |W| ~ 1/|s| keeps its relative accuracy where F4 + ln|s| would
/// cancel); -inf at s = 0. reflected (may be null): at -s too.
void wake_log_derivative_values(const double* s, int count, double* out, double* reflected = nullptr);

/// Ein(z) = int_0^z (1 - e^{-x})/x dx = sum_{n>=1} (-1)^{n+1} z^n/(n n!), entire.
double ein(double z);

/// e^x E1(x) for x > 0 (scaled exponential integral).
double expint_e1_scaled(double x);

}  // namespace punchkit
