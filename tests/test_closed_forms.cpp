// Closed forms used by the fast path, checked against quadrature and high-precision values.
#include <gtest/gtest.h>

#include <gsl/gsl_sf_expint.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>

#include "spectral/kernel/closed_forms.hpp"
#include "punchkit/reference_kernel.hpp"

using namespace punchkit;

TEST(ClosedForms, F4AtZeroIsEulersGamma) {
    EXPECT_DOUBLE_EQ(f4(0.0), 0.57721566490153286061);
    EXPECT_NEAR(f4(1e-12), euler_gamma, 1e-10);  // continuity (F4 - gamma ~ s ln|s|)
    EXPECT_NEAR(f4(-1e-12), euler_gamma, 1e-10);
}

TEST(ClosedForms, F4MatchesHighPrecisionValues) {
    // mpmath (30 digits): e^s Ei(-s) - ln|s|
    struct Case { double s, value; };
    for (Case c : {Case{-2.0 / 600, 0.59760078293261155842}, Case{-0.5, 0.96864547911121557155},
                   Case{-3.0, -0.60403588731946845637}, Case{-200.0, -5.2932921127211033762},
                   Case{1e-3, 0.56988120865664907491}, Case{2.0, -1.0544757974481678941}})
        EXPECT_NEAR(f4(c.s), c.value, 3e-16 * std::max(1.0, std::fabs(c.value))) << "s=" << c.s;
}

TEST(ClosedForms, F4SeriesAndAsymptoticBranchesAgree) {
    // The series/asymptotic switch is at |s| = 1; mpmath values either side (30 digits).
    EXPECT_NEAR(f4(0.999999), -0.59634676597562992473, 3e-16);
    EXPECT_NEAR(f4(1.000001), -0.59634795867035457132, 3e-16);
    EXPECT_NEAR(f4(-0.999999), 0.69717558040979789106, 3e-16);
    EXPECT_NEAR(f4(-1.000001), 0.69717418606003142136, 1e-15);
}

TEST(ClosedForms, TanhTransformIsLnCoth) {
    // int_0^inf tanh(u)/u cos(ut) du = ln coth(pi|t|/4): the quadrature (QAWO/QAWF) against the closed form.
    for (double t : {0.05, 0.4, 1.0, 3.0, 7.5}) {
        const Estimate q = reference_tanh_transform(t);
        EXPECT_NEAR(q.value, log_t_coth(t) - std::log(t), 1e-13) << "t=" << t;
        EXPECT_NEAR(q.value, std::log(1.0 / std::tanh(M_PI * t / 4)), 1e-13);
    }
}

TEST(ClosedForms, LogTCothDerivativeMatchesFiniteDifferences) {
    for (double t : {-3.0, -0.2, 0.01, 0.3, 0.318, 0.32, 2.0}) {
        const double h = 1e-5;
        const double fd = (log_t_coth(t + h) - log_t_coth(t - h)) / (2 * h);
        EXPECT_NEAR(log_t_coth_derivative(t), fd, 1e-9) << "t=" << t;
    }
    EXPECT_EQ(log_t_coth_derivative(0.0), 0.0);
}

TEST(ClosedForms, EinMatchesItsDefinition) {
    // Ein(z) = E1(z) + gamma + ln z, checked at the series/asymptotic switch and against a value
    // from mpmath (Ein(0.25) = 0.23520393822538043631).
    EXPECT_NEAR(ein(0.25), 0.23520393822538043631, 1e-16);
    EXPECT_NEAR(ein(2.0 - 1e-12), ein(2.0 + 1e-12), 1e-11);
    EXPECT_NEAR(ein(-2.0 + 1e-12), ein(-2.0 - 1e-12), 1e-11);
}

TEST(ClosedForms, F4PanelsMatchGslOverTheirWholeRange) {
    // The generated Chebyshev panels (mpmath coefficients) and the asymptotic series beyond 2^10 against GSL's
    // scaled exponential integrals (an independent implementation): F4(s) = -e^s E1(s) - ln s for s > 1,
    // e^-|s| Ei(|s|) - ln|s| for s < -1. Also the pair function against the single one on both sides of |s| = 1.
    double worst = 0.0;
    for (int i = 0; i <= 4000; ++i) {
        const double x = std::pow(10.0, 6.0 * i / 4000.0) * (1.0 + 1e-3 * (i % 7));  // 1 ... 1e6, off the panel ends
        const double e1 = gsl_sf_expint_E1_scaled(x), ei = gsl_sf_expint_Ei_scaled(x);
        const double plus = -e1 - std::log(x), minus = ei - std::log(x);
        worst = std::max(worst, std::fabs(f4(x) - plus) / std::max(1.0, std::fabs(plus)));
        worst = std::max(worst, std::fabs(f4(-x) - minus) / std::max(1.0, std::fabs(minus)));
        const EvenOddPair p = f4_minus_gamma_pair(x);
        EXPECT_NEAR(p.plus, f4(x) - euler_gamma, 1e-15 * std::max(1.0, std::fabs(p.plus))) << "s=" << x;
        EXPECT_NEAR(p.minus, f4(-x) - euler_gamma, 1e-15 * std::max(1.0, std::fabs(p.minus))) << "s=" << -x;
    }
    EXPECT_LT(worst, 1e-15);  // measured 6.7e-16 (absolute, where F4 cancels to ~0.02 at s = -2)
    for (double x : {1.0, 2.0, 512.0, 1024.0}) {  // panel ends: continuity to rounding
        EXPECT_NEAR(f4(std::nextafter(x, 0.0)), f4(std::nextafter(x, 2e3)), 1e-15 * std::max(1.0, std::fabs(f4(x)))) << x;
        EXPECT_NEAR(f4(-std::nextafter(x, 0.0)), f4(-std::nextafter(x, 2e3)), 1e-15 * std::max(1.0, std::fabs(f4(-x)))) << x;
    }
    for (double s : {0.0, 1e-9, 0.3, 0.999}) {
        const EvenOddPair p = f4_minus_gamma_pair(s);
        EXPECT_NEAR(p.plus, f4_minus_gamma(s), 1e-15) << s;
        EXPECT_NEAR(p.minus, f4_minus_gamma(-s), 1e-15) << s;
    }
    std::printf("F4 panels against GSL: worst relative difference %.2e over |s| in [1, 1e6]\n", worst);
}

// The batched signed values (four recurrences side by side; mixed signs, panels and the series/asymptotic fallbacks
// in one block) against GSL's scaled exponential integrals and, for |s| <= 1, the series of f4_minus_gamma; the
// reflected values (at -s, from the same call) against the same references at -s.
TEST(ClosedForms, BatchedF4ValuesMatchGsl) {
    std::vector<double> s;
    for (int i = 0; i <= 3001; ++i) s.push_back((i % 3 ? 1.0 : -1.0) * std::pow(10.0, -3.0 + 7.0 * i / 3001.0));
    s.insert(s.begin() + 5, 0.0);
    std::vector<double> v(s.size()), r(s.size()), alone(s.size());
    f4_minus_gamma_values(s.data(), static_cast<int>(s.size()), v.data(), r.data());
    f4_minus_gamma_values(s.data(), static_cast<int>(s.size()), alone.data());
    auto reference = [](double y) {
        const double x = std::fabs(y);
        if (x <= 1.0) return f4_minus_gamma(y);  // the single-point series (Ein)
        return (y > 0 ? -gsl_sf_expint_E1_scaled(x) : gsl_sf_expint_Ei_scaled(x)) - std::log(x) - euler_gamma;
    };
    double worst = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double ref = reference(s[i]), ref_reflected = reference(-s[i]);
        worst = std::max({worst, std::fabs(v[i] - ref) / std::max(1.0, std::fabs(ref)),
                          std::fabs(r[i] - ref_reflected) / std::max(1.0, std::fabs(ref_reflected))});
        EXPECT_EQ(v[i], alone[i]) << "s = " << s[i];  // the reflected chains leave the own values as they were
    }
    EXPECT_LT(worst, 2e-15);
    std::printf("batched F4 - gamma against GSL (both signs): worst relative difference %.2e over |s| in [1e-3, 1e4]\n", worst);
}

// W(s) = e^s Ei(-s) = F4(s) + ln|s| (the wake part of dF/dw, KernelTable::dFdw_pairs) against GSL's scaled exponential
// integrals: relative accuracy also where |W| ~ 1/|s| is far below ln|s| (F4 + ln|s| would lose ln|s| |s| there: 1e-12
// relative at |s| = 1e4).
TEST(ClosedForms, WakeLogDerivativeMatchesGslsScaledExpints) {
    std::vector<double> s;
    for (int i = 0; i <= 3001; ++i) s.push_back((i % 3 ? 1.0 : -1.0) * std::pow(10.0, -3.0 + 7.0 * i / 3001.0));
    std::vector<double> v(s.size()), r(s.size()), alone(s.size());
    wake_log_derivative_values(s.data(), static_cast<int>(s.size()), v.data(), r.data());
    wake_log_derivative_values(s.data(), static_cast<int>(s.size()), alone.data());
    auto reference = [](double y) { return y > 0 ? -gsl_sf_expint_E1_scaled(y) : gsl_sf_expint_Ei_scaled(-y); };
    double worst = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        // below |s| = 1 relative to max(|W|, 1): e^-x Ei(x) has a zero at x = 0.37 (the series' absolute accuracy)
        auto scale = [](double y, double w) { return std::fabs(y) <= 1.0 ? std::max(1.0, std::fabs(w)) : std::fabs(w); };
        const double ref = reference(s[i]), ref_reflected = reference(-s[i]);
        worst = std::max({worst, std::fabs(v[i] - ref) / scale(s[i], ref), std::fabs(r[i] - ref_reflected) / scale(s[i], ref_reflected)});
        EXPECT_EQ(v[i], alone[i]) << "s = " << s[i];
    }
    EXPECT_LT(worst, 2e-15);
    double zero = 1.0;
    wake_log_derivative_values(&zero, 0, &zero);  // count 0: nothing written
    EXPECT_EQ(zero, 1.0);
    const double s0 = 0.0;
    wake_log_derivative_values(&s0, 1, &zero);
    EXPECT_EQ(zero, -HUGE_VAL);  // the logarithmic singularity
    std::printf("W(s) = e^s Ei(-s) against GSL (both signs): worst relative difference %.2e over |s| in [1e-3, 1e4]\n", worst);
}
