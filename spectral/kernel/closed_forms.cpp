#include "spectral/kernel/closed_forms.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_expint.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>

#include "punchkit/errors.hpp"
#include "spectral/detail/gsl_calls.hpp"

namespace punchkit {
namespace {

constexpr double pi = 3.14159265358979323846;

// Taylor coefficients a_n of 1 - y/sinh(y) = sum_{n>=1} a_n y^{2n} (a_n = -(2 - 4^n) B_{2n}/(2n)!).
constexpr double one_minus_y_over_sinh[] = {
    0.16666666666666666667,    -0.019444444444444444444,  0.0020502645502645502646,
    -0.00020998677248677248677, 0.000021336045641601197157, -2.1633474427786597099e-6,
    2.1923271344567640864e-7,  -2.2213930853920414559e-8, 2.2507674795567867297e-9,
    -2.2805107707218211705e-10, 2.3106421580996967376e-11, -2.3411704028931946797e-12};

// 1/n for the power series below: a multiplication per term instead of a division.
constexpr int series_terms = 80;
constexpr auto reciprocal = [] {
    std::array<double, series_terms> r{};
    for (int n = 1; n < series_terms; ++n) r[n] = 1.0 / n;
    return r;
}();

#include "spectral/kernel/scaled_expint_coefficients.inc"

// e^x E1(x) and e^-x Ei(x) for x >= 1: one Clenshaw recurrence for both on the panel [2^k, 2^(k+1)] holding x
// (the generated mpmath coefficients, rounding level), beyond 2^10 eight terms of the asymptotic series
// (1/x) sum (-+1)^j j!/x^j (truncation < 4e-22). 5-10x faster than GSL's calls, which dominated the windowed
// schemes' kernel samples (measured: 100-200 ns each).
struct ScaledExpints {
    double e1, ei;
};
ScaledExpints scaled_expints(double x) {
    if (x >= 1024.0) {
        const double r = 1.0 / x;
        double term = r, e1 = 0.0, ei = 0.0;
        for (int j = 0; j <= 8; ++j) {
            e1 += j % 2 ? -term : term;
            ei += term;
            term *= (j + 1) * r;
        }
        return {e1, ei};
    }
    const int k = std::ilogb(x);
    const double t = std::ldexp(x, 1 - k) - 3.0, t2 = 2.0 * t;  // exact: x in [2^k, 2^(k+1))
    const double *a = e1_scaled_chebyshev[k], *b = ei_scaled_chebyshev[k];
    double a1 = 0.0, a2 = 0.0, b1 = 0.0, b2 = 0.0;
    for (int j = scaled_expint_degree; j >= 1; --j) {
        const double na = t2 * a1 - a2 + a[j], nb = t2 * b1 - b2 + b[j];
        a2 = a1, a1 = na, b2 = b1, b1 = nb;
    }
    return {t * a1 - a2 + a[0], t * b1 - b2 + b[0]};
}

// GSL's handler is bypassed for these calls (detail::QuietGsl): the status is checked here.
double checked(int status, const gsl_sf_result& r, const char* what) {
    if (status != GSL_SUCCESS && status != GSL_EUNDRFLW)
        throw NumericalFailure(std::string("GSL failed in ") + what + ": " + gsl_strerror(status));
    return r.val;
}

}  // namespace

double log_t_coth(double t) {
    const double x = 0.25 * pi * std::fabs(t);
    const double log_4_over_pi = 0.24156447527049044469;
    if (x < 1e-4) return log_4_over_pi + x * x / 3.0;
    return log_4_over_pi + std::log(x / std::tanh(x));
}

double log_t_coth_derivative(double t) {
    // d/dt = (pi/4) (1/x - 2/sinh 2x), x = pi|t|/4; with y = 2x: (pi/4)(2/y)(1 - y/sinh y).
    const double sign = t < 0 ? -1.0 : 1.0;
    const double y = 0.5 * pi * std::fabs(t);
    if (y == 0.0) return 0.0;
    double g;
    if (y < 0.5) {
        const double y2 = y * y;
        double p = 0.0;
        for (int n = 11; n >= 0; --n) p = p * y2 + one_minus_y_over_sinh[n];
        g = p * y2;
    } else {
        g = 1.0 - y / std::sinh(y);
    }
    return sign * 0.5 * pi * g / y;
}

double ein(double z) {
    if (std::fabs(z) > 2.0) {
        // Ein(z) = E1(z) + gamma + ln z for z > 0; for z < 0: Ein(z) = -Ei(-z) + gamma + ln|z|.
        const detail::QuietGsl quiet;
        gsl_sf_result r;
        if (z > 0) return checked(gsl_sf_expint_E1_e(z, &r), r, "E1") + euler_gamma + std::log(z);
        return -checked(gsl_sf_expint_Ei_e(-z, &r), r, "Ei") + euler_gamma + std::log(-z);
    }
    double term = 1.0, sum = 0.0;  // term = z^n / n!
    for (int n = 1; n < 40; ++n) {
        term *= z * reciprocal[n];
        const double add = (n % 2 ? 1.0 : -1.0) * term * reciprocal[n];
        sum += add;
        if (std::fabs(add) < 1e-18 * std::fabs(sum)) break;
    }
    return sum;
}

EvenOddPair f4_regular_pair(double s) {
    // Ein(s) = A - B, Ein(-s) = -A - B with A = sum_{n odd} s^n/(n n!), B = sum_{n even} s^n/(n n!).
    double term = 1.0, odd = 0.0, even = 0.0;
    for (int n = 1; n < series_terms; ++n) {
        term *= s * reciprocal[n];
        const double add = term * reciprocal[n];
        (n % 2 ? odd : even) += add;
        if (std::fabs(add) < 1e-18 * (std::fabs(odd) + std::fabs(even))) break;
    }
    // E4(s) - gamma = gamma (e^s - 1) - e^s Ein(s), without cancellation for small s.
    const double e = std::exp(s);
    return {euler_gamma * std::expm1(s) - e * (odd - even), euler_gamma * std::expm1(-s) + (odd + even) / e};
}

double f4_minus_gamma(double s) {
    if (s == 0.0) return 0.0;
    if (std::fabs(s) <= 1.0) return std::expm1(s) * (std::log(std::fabs(s)) + euler_gamma) - std::exp(s) * ein(s);
    return f4(s) - euler_gamma;
}

double f4(double s) {
    if (s == 0.0) return euler_gamma;
    const double as = std::fabs(s);
    if (as <= 1.0) {
        // e^s (gamma - Ein(s) + ...) : gamma + sum_{n>=1} (-s)^n/(n n!) = gamma - Ein(s)
        return std::expm1(s) * std::log(as) + std::exp(s) * (euler_gamma - ein(s));
    }
    // s > 0: e^s Ei(-s) = -e^s E1(s); s < 0: e^s Ei(|s|) = e^-|s| Ei(|s|)
    const ScaledExpints e = scaled_expints(as);
    return (s > 0 ? -e.e1 : e.ei) - std::log(as);
}

EvenOddPair f4_minus_gamma_pair(double s) {
    if (s <= 1.0) {
        if (s == 0.0) return {0.0, 0.0};
        const EvenOddPair r = f4_regular_pair(s);  // E4 - gamma; F4 - gamma adds expm1(+-s) ln s
        const double l = std::log(s);
        return {r.plus + std::expm1(s) * l, r.minus + std::expm1(-s) * l};
    }
    const ScaledExpints e = scaled_expints(s);
    const double l = std::log(s) + euler_gamma;
    return {-e.e1 - l, e.ei - l};
}

namespace {
// e^s Ei(-s) (= F4(s) + ln|s|) and e^-s Ei(s) for s = x >= 0 off the panels (x <= 1 or x >= 1024): below 1 from F4's
// series plus ln x + gamma (absolute accuracy ~1e-16 (1 + |ln x|); e^-x Ei(x) has a zero at x = 0.372), beyond 1024 the
// asymptotic series.
EvenOddPair wake_log_derivative_pair(double x) {
    if (x == 0.0) return {-HUGE_VAL, -HUGE_VAL};
    if (x >= 1024.0) {
        const ScaledExpints e = scaled_expints(x);
        return {-e.e1, e.ei};
    }
    const EvenOddPair v = f4_minus_gamma_pair(x);
    const double l = std::log(x) + euler_gamma;
    return {v.plus + l, v.minus + l};
}

// chains = 2: the reflected values too (their lanes use the other sign's panel). with_log: F4 - gamma (subtracts
// ln|s| + gamma from the panels' scaled integrals), else e^s Ei(-s).
template <int chains, bool with_log = true>
void f4_minus_gamma_lanes(const double* s, int count, double* out, double* reflected) {
    constexpr int B = 4;  // lanes (8 was faster alone, 1.5x, but slower in the assembly: 20 against 16 ms, measured)
    for (int i = 0; i < count; i += B) {
        const int b = std::min(B, count - i);
        // as scaled_expints: e^x E1(x) for s = x > 0 (F4 - gamma = -e^x E1(x) - ln x - gamma), e^-x Ei(x) for s = -x;
        // lanes outside the panels (|s| <= 1, |s| >= 1024, or past count) run a dummy chain and take the pair function
        const double* c[chains][B];
        double t[B], t2[B], a1[chains][B] = {}, a2[chains][B] = {};
        bool panel[B];
        for (int j = 0; j < B; ++j) {
            const double x = j < b ? std::fabs(s[i + j]) : 0.0;
            panel[j] = x > 1.0 && x < 1024.0;
            // x in [2^k, 2^(k+1)) and 2^(1-k) from the exponent bits (exact, as ilogb and ldexp, without their calls)
            const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
            const int k = panel[j] ? static_cast<int>((bits >> 52) & 0x7ff) - 1023 : 0;
            const double scale = std::bit_cast<double>(static_cast<std::uint64_t>(1024 - k) << 52);
            t[j] = panel[j] ? x * scale - 3.0 : 0.0, t2[j] = 2.0 * t[j];
            const bool ei = panel[j] && s[i + j] < 0;
            c[0][j] = ei ? ei_scaled_chebyshev[k] : e1_scaled_chebyshev[k];
            if (chains == 2) c[chains - 1][j] = panel[j] && !ei ? ei_scaled_chebyshev[k] : e1_scaled_chebyshev[k];
        }
        for (int d = scaled_expint_degree; d >= 1; --d)
            for (int h = 0; h < chains; ++h)
                for (int j = 0; j < B; ++j) {
                    const double n = t2[j] * a1[h][j] - a2[h][j] + c[h][j][d];
                    a2[h][j] = a1[h][j], a1[h][j] = n;
                }
        for (int j = 0; j < b; ++j) {
            const double x = std::fabs(s[i + j]);
            if (!panel[j]) {
                const EvenOddPair v = with_log ? f4_minus_gamma_pair(x) : wake_log_derivative_pair(x);
                out[i + j] = s[i + j] >= 0 ? v.plus : v.minus;
                if (chains == 2) reflected[i + j] = -s[i + j] >= 0 ? v.plus : v.minus;
                continue;
            }
            const double l = with_log ? std::log(x) + euler_gamma : 0.0;
            const double v = t[j] * a1[0][j] - a2[0][j] + c[0][j][0];
            out[i + j] = s[i + j] > 0 ? -v - l : v - l;
            if (chains == 1) continue;
            const double r = t[j] * a1[chains - 1][j] - a2[chains - 1][j] + c[chains - 1][j][0];
            reflected[i + j] = -s[i + j] > 0 ? -r - l : r - l;
        }
    }
}
}  // namespace

namespace {
template <bool with_log>
void lanes_with_reflection(const double* s, int count, double* out, double* reflected) {
    if (reflected) return f4_minus_gamma_lanes<2, with_log>(s, count, out, reflected);
    f4_minus_gamma_lanes<1, with_log>(s, count, out, nullptr);
}
}  // namespace

void f4_minus_gamma_values(const double* s, int count, double* out, double* reflected) {
    lanes_with_reflection<true>(s, count, out, reflected);
}

void wake_log_derivative_values(const double* s, int count, double* out, double* reflected) {
    lanes_with_reflection<false>(s, count, out, reflected);
}

double expint_e1_scaled(double x) {
    const detail::QuietGsl quiet;
    gsl_sf_result r;
    return checked(gsl_sf_expint_E1_scaled_e(x, &r), r, "E1_scaled");
}

}  // namespace punchkit
