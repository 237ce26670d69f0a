// The reference path (GSL quadrature) checked against facts that do not come from punchkit:
// high-precision mpmath values, the identity between the two forms of K2, parity, F4(0) = gamma,
// and the limits mu -> 0 and mu -> infinity.
#include <gtest/gtest.h>

#include <cmath>

#include "parameter_box.hpp"
#include "spectral/kernel/closed_forms.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/reference_kernel.hpp"

using namespace punchkit;

TEST(ReferenceKernel, MatchesMpmathAtThePapersPoint) {
    // mpmath.quad of the defining integrals (eqs 2.2, 2.5) at 25 digits, kappa = 1.8, b = eps/mu = 0.25/600.
    const double k = 1.8, b = 0.25 / 600;
    struct Case { double t, F1, F2, F3; };
    for (Case c : {Case{0.0, -0.52662978634330856728, 7.732905267511980885, 0.0},
                   Case{1.0, 0.0052380133667910795786, 7.2010381299130071906, 0.0031391891902227058155},
                   Case{4.0, 1.3852928196826080268, 5.8209923956041796148, 0.011099027808321389487},
                   Case{-6.0, 1.7915904039333754223, 5.41470602978396294, -0.01576908875722745873}}) {
        EXPECT_NEAR(reference_F1(c.t, k).value, c.F1, 2e-15) << "t=" << c.t;
        EXPECT_NEAR(reference_F2(c.t, k, b).value, c.F2, 4e-15) << "t=" << c.t;
        EXPECT_NEAR(reference_F3(c.t, k, b).value, c.F3, 2e-15) << "t=" << c.t;
    }
}

TEST(ReferenceKernel, DirectK2EqualsTheDecompositionOfEquation24) {
    // eq 2.3 (direct) against F1 + F2 + F3 + F4(w/mu) - ln(mu/eps) (eqs 2.4-2.5), over the box
    // where the direct form's quadrature is reliable (b = eps/mu <= 10, see reference_kernel.hpp).
    int checked = 0;
    for (const LayerParameters& p : test_support::parameter_box(30)) {
        if (!p.viscous() || p.eps / p.mu > 10) continue;
        ++checked;
        const ReferenceKernel ref(p);
        for (double w : {-1.37, -0.061, 0.0, 0.11, 1.71}) {
            const auto r = ref.evaluate(w);
            const Estimate direct = reference_K2_direct(w / p.eps, p.kappa, p.eps / p.mu);
            EXPECT_NEAR(direct.value, r.value.K2, 2e-13 + 10 * (direct.error + r.error.K2))
                << p.describe() << " w=" << w;
        }
    }
    EXPECT_GE(checked, 15);
}

TEST(ReferenceKernel, Parity) {
    const double k = 1.8, b = 0.01;
    for (double t : {0.3, 2.0, 9.0}) {
        EXPECT_NEAR(reference_F1(t, k).value, reference_F1(-t, k).value, 1e-15);
        EXPECT_NEAR(reference_F2(t, k, b).value, reference_F2(-t, k, b).value, 1e-15);
        EXPECT_NEAR(reference_F3(t, k, b).value, -reference_F3(-t, k, b).value, 1e-15);
        EXPECT_NEAR(reference_dF1dt(t, k).value, -reference_dF1dt(-t, k).value, 1e-15);
    }
}

TEST(ReferenceKernel, F4QuadratureMatchesEulerGammaAndTheEiClosedForm) {
    EXPECT_NEAR(reference_F4(0.0).value, euler_gamma, 2e-15);
    for (double s : {-300.0, -4.0, -0.3, -1e-3, 2e-4, 0.7, 30.0})
        EXPECT_NEAR(reference_F4(s).value, f4(s), 1e-14 * std::max(1.0, std::fabs(f4(s)))) << "s=" << s;
}

TEST(ReferenceKernel, SmallMuGivesTheRelaxedElasticKernel) {
    // mu -> 0: K2 -> K1 = -ln|w/eps| + F1 (the wake shrinks to a point), error ~ (mu/eps) K1'.
    const double eps = 0.5, k = 1.8;
    for (double w : {-1.0, 0.4, 1.5}) {
        const double K1 = -std::log(std::fabs(w / eps)) + reference_F1(w / eps, k).value;
        double prev = 1e300;
        for (double mu : {1e-2, 1e-3, 1e-4}) {
            const double K2 = ReferenceKernel({k, eps, mu, 1.0}).values(w).K2;
            const double err = std::fabs(K2 - K1);
            EXPECT_LT(err, 20 * mu) << "w=" << w << " mu=" << mu;
            EXPECT_LT(err, prev);
            prev = err;
        }
    }
}

TEST(ReferenceKernel, LargeMuGivesTheInstantaneousKernel) {
    // mu -> infinity: K2 -> 0 like ln(mu)/mu.
    const double eps = 0.5, k = 1.8;
    for (double w : {-1.0, 0.4}) {
        for (double mu : {1e3, 1e5}) {
            const double K2 = reference_K2_direct(w / eps, k, eps / mu).value;
            EXPECT_LT(std::fabs(K2), 5 * std::log(mu) / mu) << "w=" << w << " mu=" << mu;
        }
    }
}

TEST(ReferenceKernel, DerivativeFormulaMatchesFiniteDifferencesOfF) {
    // dF/dw = F1'/eps + (kl/mu)(F2 + F3 + F4 + ln|w/mu|) against a central difference of F itself.
    const LayerParameters p{1.8, 0.25, 0.6, 100};
    const ReferenceKernel ref(p);
    for (double w : {-1.2, -0.3, 0.5, 1.4}) {
        const double h = 1e-4;
        const double fd = (ref.values(w + h).F - ref.values(w - h).F) / (2 * h);
        EXPECT_NEAR(ref.values(w).dFdw, fd, 1e-6 * (1 + std::fabs(fd))) << "w=" << w;
    }
}

TEST(ReferenceKernel, F4NearZeroMatchesTheSeries) {
    // F4(s) = (e^s - 1) ln s + e^s (gamma + sum_k (-s)^k/(k k!)) for s > 0 (Ei's series), in long double.
    // The direct QAGIU integrand's near-log singularity at y = -s cost 2.8e-8 at s = 5e-9 (issue 13).
    for (double s : {5e-9, 1e-6, 1e-3, 0.3, 0.99}) {
        long double sum = 0, term = 1;
        for (int k = 1; k < 40; ++k) term *= -static_cast<long double>(s) / k, sum += term / k;
        const long double es = std::exp(static_cast<long double>(s));
        const double series = static_cast<double>((es - 1) * std::log(static_cast<long double>(s)) +
                                                  es * (0.577215664901532860606512090082L + sum));
        EXPECT_NEAR(reference_F4(s).value, series, 2e-15) << "s=" << s;
    }
}

TEST(ReferenceKernel, AgreesWithTheFastPathAtTheIssuesFarPoint) {
    // kappa = 1, eps = 1e4, mu = 1e8, kl = 1e8, w = 0.5 (issue 13: fast -5.23, reference -2.45). mpmath (30 digits)
    // of the direct form (2.3): K2 = -4.25188478819e-8, so F = F1 + kl K2 = -5.228321422807. The reference's error
    // was F4; what remains is the decomposition's rounding (~1e-16 absolute in K2) times kl.
    const LayerParameters p{1.0, 1e4, 1e8, 1e8};
    const double mpmath_F = -5.228321422807488;
    EXPECT_NEAR(ReferenceKernel(p).evaluate(0.5).value.F, mpmath_F, 1e-6);
    EXPECT_NEAR(KernelTable(p).F(0.5), mpmath_F, 1e-8);  // the fast path was right
}
