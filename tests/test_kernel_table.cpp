// The fast path (FFT tables) held against the reference path (GSL quadrature) over the
// parameter box, at the kernel issue's tolerances.
#include <gtest/gtest.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_expint.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "parameter_box.hpp"
#include "punchkit/errors.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/reference_kernel.hpp"
#include "spectral/kernel/viscous_table.hpp"

using namespace punchkit;

namespace {
struct Worst {
    double ratio = 0;
    std::string where;
    void update(double err, double tol, const std::string& at) {
        if (err / tol > ratio) ratio = err / tol, where = at;
    }
};
}  // namespace

TEST(KernelTable, FastPathMatchesReferenceOverTheParameterBox) {
    Worst f1, f2, f3, f4, k2, F, dF, G;
    for (const LayerParameters& p : test_support::parameter_box(40)) {
        const KernelTable fast(p);
        const ReferenceKernel ref(p);
        for (double w : test_support::sample_w()) {
            const KernelValues a = fast.all(w), r = ref.values(w);
            const std::string at = p.describe() + " w=" + std::to_string(w);
            f1.update(std::fabs(a.F1 - r.F1), 1e-13, at);
            f4.update(std::fabs(a.F4 - r.F4), 1e-14 * std::fabs(r.F4) + 1e-16, at);
            F.update(std::fabs(a.F - r.F), 1e-12 * (1 + p.kl), at);
            if (p.viscous()) {
                f2.update(std::fabs(a.F2 - r.F2), 1e-13, at);
                f3.update(std::fabs(a.F3 - r.F3), 1e-13, at);
                k2.update(std::fabs(a.K2 - r.K2), 1e-13, at);
            }
            if (std::fabs(w) >= 1e-3) {  // "away from w = 0"
                dF.update(std::fabs(a.dFdw - r.dFdw), 1e-11 * (1 + p.kl / p.mu), at);
                G.update(std::fabs(a.G - r.G), 1e-11 * (1 + p.kl / p.mu), at);
            }
        }
    }
    const std::pair<const char*, Worst*> all[] = {{"F1", &f1}, {"F2", &f2}, {"F3", &f3}, {"F4", &f4},
                                                  {"K2", &k2}, {"F", &F},   {"dFdw", &dF}, {"G", &G}};
    for (auto [name, w] : all) {
        std::printf("  %-5s worst error / tolerance = %.3g  (%s)\n", name, w->ratio, w->where.c_str());
        EXPECT_LE(w->ratio, 1.0) << name << " at " << w->where;
    }
}

TEST(KernelTable, NoViscousTableWhenKlIsZero) {
    clear_kernel_cache();
    const long before = kernel_statistics().viscous_builds;
    const KernelTable elastic_only({1.7, 0.3, 5.0, 0.0});
    EXPECT_FALSE(elastic_only.has_viscous_table());
    EXPECT_EQ(kernel_statistics().viscous_builds, before);
    EXPECT_TRUE(std::isnan(elastic_only.all(0.4).K2));
    EXPECT_THROW(elastic_only.K2(0.4), InvalidParameter);
    // F reduces to F1 (eq 2.4 with kl = 0)
    EXPECT_EQ(elastic_only.F(0.4), elastic_only.F1(0.4 / 0.3));
}

TEST(KernelTable, TablesAreSharedThroughTheCache) {
    clear_kernel_cache();
    const KernelStatistics s0 = kernel_statistics();
    const KernelTable a({1.8, 0.25, 600, 1000});
    const KernelTable b({1.8, 0.25, 600, 10});     // kl only scales: same tables
    const KernelTable c({1.8, 0.5, 1200, 1000});   // same mu/eps and kappa: same viscous table in t
    const KernelStatistics s1 = kernel_statistics();
    EXPECT_EQ(s1.elastic_builds - s0.elastic_builds, 1);
    EXPECT_EQ(s1.viscous_builds - s0.viscous_builds, 2);  // c needs a different t range (w_max/eps)
    EXPECT_EQ(a.K2(0.3), b.K2(0.3));
}

TEST(KernelTable, ParityOfF1F2F3) {
    const KernelTable k({2.2, 0.7, 3.0, 5.0});
    for (double t : {0.1, 1.0, 2.5}) {
        EXPECT_EQ(k.F1(t), k.F1(-t));
        EXPECT_EQ(k.F2(t), k.F2(-t));
        EXPECT_EQ(k.F3(t), -k.F3(-t));
    }
}

TEST(KernelTable, GIsContinuousAtZero) {
    // G = -dF/dw + (kl/mu) ln|w/mu| is continuous (section 4), so G(0) is the limit of G(w).
    const KernelTable k({1.8, 0.25, 600, 1000});
    EXPECT_NEAR(k.G(1e-9), k.G(0.0), 1e-6);
    EXPECT_NEAR(k.G(-1e-9), k.G(0.0), 1e-6);
    EXPECT_TRUE(std::isnan(k.dFdw(0.0)));
}

TEST(KernelTable, RejectsInvalidInput) {
    EXPECT_THROW(KernelTable({0.9, 1, 1, 1}), InvalidParameter);
    EXPECT_THROW(KernelTable({1.8, -1, 1, 1}), InvalidParameter);
    EXPECT_THROW(KernelTable({1.8, 1, 0, 1}), InvalidParameter);
    EXPECT_THROW(KernelTable({1.8, 1, 1, -1}), InvalidParameter);
    EXPECT_THROW(KernelTable({1.8, std::nan(""), 1, 1}), InvalidParameter);
    const KernelTable k({1.8, 1, 1, 1});
    EXPECT_THROW(k.F(2.5), InvalidParameter);
    EXPECT_THROW(k.F(std::nan("")), InvalidParameter);
    try {
        KernelTable({3.5, 1, 1, 1});
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "kappa");
        EXPECT_NE(std::string(e.what()).find("[1, 3]"), std::string::npos);
    }
}

// The assembly's batched lookups (blocks of four stencils side by side) give the one-point functions' values bit
// for bit, on and off the elastic table (eps = 0.01: t = |w|/eps passes 90 inside a block), with and without the
// exponential tables (mu < 2/3: none) and for kl = 0.
TEST(KernelTable, BatchedRemainderLookupsEqualTheOnePointOnes) {
    const LayerParameters cases[] = {{1.8, 0.25, 600, 1000}, {1.8, 0.01, 10, 1000}, {2.2, 8, 1, 300}, {1.8, 0.25, 0.5, 1000},
                                     {1.8, 0.25, 600, 0}};
    std::vector<double> w;
    for (int i = 0; i <= 1001; ++i) w.push_back(2.0 * i / 1001);  // not a multiple of the block
    for (const LayerParameters& p : cases) {
        const KernelTable k(p);
        std::vector<KernelTable::Pair> d(w.size()), r(w.size());
        const int keep = 700;
        k.derivative_regular_pairs(w.data(), static_cast<int>(w.size()), d.data(), r.data(), keep);
        for (std::size_t i = 0; i < w.size(); ++i) {
            const KernelTable::Pair d1 = k.derivative_regular_pair(w[i]), r1 = k.regular_pair(w[i]);
            ASSERT_EQ(std::memcmp(&d[i], &d1, sizeof d1), 0) << p.describe() << " w=" << w[i];
            if (static_cast<int>(i) < keep) {
                ASSERT_EQ(std::memcmp(&r[i], &r1, sizeof r1), 0) << p.describe() << " w=" << w[i];
            }
        }
    }
}

// F_values, G_values with `reflected`: the values at -w from the same lookups, bit for bit those of a call at -w
// (which take the other sign's dot product and F4 panel), and the own values as without it; against the single-point
// F(w), G(w) (their own stencil and F4 path) to 1e-13. One term windowed (mu < 1) and split (mu >= 1, split_mu = 1),
// the elastic layer (kl = 0) and a spectrum (their fallback: a second call at -w).
TEST(KernelTable, ReflectedValuesAreTheValuesAtMinusW) {
    const std::vector<LayerParameters> cases{{1.8, 0.25, 0.1, 1e3}, {2.2, 0.05, 3.0, 10.0}, {1.0, 1.0, 1.0, 0.0},
                                             LayerParameters::with_spectrum(1.8, 0.5, {{30, 0.04}, {2, 800.0}})};
    std::vector<double> w;
    for (int i = -96; i <= 96; ++i) w.push_back(i / 48.0);
    for (double x : {0.0, 1e-9, -1e-9, 1e-3}) w.push_back(x);
    const int count = static_cast<int>(w.size());
    std::vector<double> minus_w(w);
    for (double& x : minus_w) x = -x;
    double worst = 0.0;  // against the single-point values, relative to their terms' size
    for (const LayerParameters& p : cases) {
        const KernelTable k(p);
        for (double split : {HUGE_VAL, 1.0})
            for (bool derivative : {false, true}) {
                auto values = [&](const double* at, double* out, double* reflected) {
                    derivative ? k.G_values(at, count, out, split, reflected) : k.F_values(at, count, out, split, reflected);
                };
                std::vector<double> own(count), reflected(count), alone(count), at_minus(count);
                values(w.data(), own.data(), reflected.data());
                values(w.data(), alone.data(), nullptr);
                values(minus_w.data(), at_minus.data(), nullptr);
                for (int i = 0; i < count; ++i) {
                    EXPECT_EQ(own[i], alone[i]) << "w " << w[i];
                    EXPECT_EQ(reflected[i], at_minus[i]) << "w " << w[i];
                    if (split != HUGE_VAL || w[i] == 0.0) continue;
                    // the single-point path sums the kl-sized terms in another order: rounding ~ ulp x kl (F), kl/mu (G)
                    const double single = derivative ? k.G(-w[i]) : k.F(-w[i]);
                    const double scale = 1.0 + std::fabs(single) + (derivative ? p.total_kl_over_mu() : p.total_kl());
                    worst = std::max(worst, std::fabs(reflected[i] - single) / scale);
                }
            }
    }
    std::printf("reflected values against F(-w), G(-w): worst difference %.1e of 1 + |value| + kl (F) or kl/mu (G)\n", worst);
    EXPECT_LT(worst, 4e-15);  // measured 7.9e-16 (a few ulps)
}

// F_pairs, G_pairs (F4 - gamma in chunks of 64 by the side-by-side recurrences, then the lookups) against the signed
// values at +w and -w (their own F4 call and lookups): bit for bit, over 1002 points (not a multiple of the chunk);
// and the one-point F_pair, G_pair (one lane of the same recurrence) the same.
TEST(KernelTable, BatchedPairsEqualTheSignedValues) {
    const LayerParameters cases[] = {{1.8, 0.05, 0.1, 100}, {2.2, 0.25, 0.03, 1e3}, {1.8, 2.0, 5.0, 10.0}};
    std::vector<double> w;
    for (int i = 0; i <= 1001; ++i) w.push_back(2.0 * i / 1001);
    const int count = static_cast<int>(w.size());
    std::vector<double> minus_w(w);
    for (double& x : minus_w) x = -x;
    for (const LayerParameters& p : cases) {
        const KernelTable k(p);
        for (bool derivative : {false, true}) {
            std::vector<KernelTable::Pair> pairs(count);
            std::vector<double> plus(count), minus(count);
            derivative ? k.G_pairs(w.data(), count, pairs.data()) : k.F_pairs(w.data(), count, pairs.data());
            derivative ? k.G_values(w.data(), count, plus.data()) : k.F_values(w.data(), count, plus.data());
            derivative ? k.G_values(minus_w.data(), count, minus.data()) : k.F_values(minus_w.data(), count, minus.data());
            for (int i = 0; i < count; ++i) {
                const KernelTable::Pair one = derivative ? k.G_pair(w[i]) : k.F_pair(w[i]);
                ASSERT_EQ(pairs[i].plus, plus[i]) << p.describe() << " w=" << w[i];
                ASSERT_EQ(pairs[i].minus, minus[i]) << p.describe() << " w=" << -w[i];
                ASSERT_EQ(std::memcmp(&one, &pairs[i], sizeof one), 0) << p.describe() << " w=" << w[i];
            }
        }
    }
}

namespace {
// D(t) = (1/c) int_t^inf e^{-(tau - t)/c} F1'(tau) dtau by GSL's 61-point QAG on panels of length 1 up to T = |t| + 60,
// beyond which F1' = 1/tau to 1e-19 (tail e^{-(T - t)/c} e^{T/c} E1(T/c)/c): an independent quadrature of the wake
// average that KernelTable::dFdw_pairs takes from its own table (F1' from a kl = 0 table, eps = 1).
double wake_average_of_dF1(const KernelTable& elastic, double t, double c) {
    struct Args {
        const KernelTable* k;
        double t, c;
    } args{&elastic, t, c};
    gsl_function f{[](double tau, void* v) {
                       const Args* a = static_cast<const Args*>(v);
                       return std::exp(-(tau - a->t) / a->c) * a->k->all(tau).dFdw / a->c;
                   },
                   &args};
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    const double T = std::fabs(t) + 60.0;
    double sum = 0.0;
    for (double a = t; a < T; a += 1.0) {
        double r = 0.0, err = 0.0;
        const int status = gsl_integration_qag(&f, a, std::min(a + 1.0, T), 1e-18, 1e-15, 200, GSL_INTEG_GAUSS61, w, &r, &err);
        // EROUND: the 61-point rule's error estimate is at rounding (pessimistic: the agreement below is 2e-15)
        EXPECT_TRUE(status == GSL_SUCCESS || status == GSL_EROUND) << status << " " << err;
        sum += r;
    }
    gsl_set_error_handler(old);
    gsl_integration_workspace_free(w);
    return sum + std::exp(-(T - t) / c) * gsl_sf_expint_E1_scaled(T / c) / c;
}
}  // namespace

// dF/dw by its terms, F1'/eps + (kl/eps) D(t) + (kl/mu) e^s Ei(-s), against the same sum with F1' by the reference
// path (GSL), D by quadrature of its definition and W by GSL's scaled exponential integrals, relative to the terms'
// magnitudes: each term to its own accuracy, over c = mu/eps on both of D's table rules (Laguerre up to 0.05, the
// double-double recursion above; in plain double it had been 3e-15 off at c = 90, 6e-14 relative, nearly constant in
// t). Through -G + (kl/mu) ln|w/mu| (KernelValues::dFdw) the same values carry (kl/mu) ln|w/mu| times the rounding:
// measured, printed beside.
TEST(KernelTable, DerivativeByItsTermsMatchesQuadratureOfItsDefinition) {
    double worst = 0.0, worst_old = 0.0;
    for (double kappa : {1.0, 1.8, 3.0})
        for (auto [eps, mu] : {std::pair{1.0, 0.02}, std::pair{0.25, 0.01}, std::pair{0.1, 0.03}, std::pair{0.01, 0.01},
                               std::pair{0.01, 0.03}, std::pair{0.01, 0.9}}) {
            const double kl = 1000.0, c = mu / eps;
            const KernelTable k({kappa, eps, mu, kl}), elastic({kappa, 1.0, 1.0, 0.0}, KernelTableOptions{.w_max = 400.0});
            const std::vector<double> abs_w = {1e-4, 0.003, 0.02, 0.1, 0.4, 1.0, 1.9};
            std::vector<KernelTable::Pair> fast(abs_w.size());
            k.dFdw_pairs(abs_w.data(), static_cast<int>(abs_w.size()), fast.data());
            for (std::size_t i = 0; i < abs_w.size(); ++i)
                for (double w : {abs_w[i], -abs_w[i]}) {
                    const double t = w / eps, s = w / mu;
                    const double f1 = reference_dF1dt(t, kappa).value / eps, d = kl / eps * wake_average_of_dF1(elastic, t, c);
                    const double W = kl / mu * (s > 0 ? -gsl_sf_expint_E1_scaled(s) : gsl_sf_expint_Ei_scaled(-s));
                    const double scale = std::fabs(f1) + std::fabs(d) + std::fabs(W), ref = f1 + d + W;
                    const double value = w > 0 ? fast[i].plus : fast[i].minus;
                    worst = std::max(worst, std::fabs(value - ref) / scale);
                    const double through_g = -k.G(w) + kl / mu * std::log(std::fabs(w / mu));
                    worst_old = std::max(worst_old, std::fabs(through_g - ref) / scale);
                    EXPECT_EQ(k.dFdw(w), value);  // KernelValues::dFdw takes the same route
                    EXPECT_LT(std::fabs(value - ref), 1e-14 * scale) << "kappa " << kappa << " eps " << eps << " mu " << mu << " w " << w;
                    double signed_value = 0.0, reflected = 0.0;
                    k.dFdw_values(&w, 1, &signed_value, &reflected);
                    EXPECT_EQ(signed_value, value);
                    EXPECT_EQ(reflected, w > 0 ? fast[i].minus : fast[i].plus);
                }
        }
    std::printf("dF/dw by its terms against quadrature: worst %.2e of the terms' magnitude (through G: %.2e)\n", worst,
                worst_old);
}

// dF/dw (KernelValues::dFdw and dFdw_values) against mpmath at 40 digits by a route independent of the tables, the
// Fourier side: H(t) = F1'(t) = int_0^inf (1 - L(u)) sin(ut) du, D(t) = int_0^inf e^{-y} H(t + c y) dy =
// int_0^inf (1 - L(u)) [sin(ut) + c u cos(ut)]/(1 + c^2 u^2) du, dF/dw = [H(t) + kl D(t)]/eps + (kl/mu) e^s Ei(-s)
// (quadrature split at the periods of sin(ut); the values rounded to 16 digits). The cases: the thin incompressible
// layer in slow motion (kl/eps = 1e5), a thick one in fast motion (D's lazily built table), c = 0.02 (D by
// Gauss-Laguerre). Where |w| >> eps, mu the terms (kl/eps) D and (kl/mu) W are ~kl/|w| against dF/dw ~ 1/w, so the
// tolerance is relative to |dF/dw| + kl/|w|: measured 1.4e-15 at worst (kappa 1, w = 1.9); through -G + (kl/mu)
// ln|w/mu| (the route before) 1.7e-14 there, 5.2e-14 at w = -1.9, and 1.2e-10 absolute at w = -0.31.
TEST(KernelTable, DerivativeMatchesMpmathAtThinSlowAndFastLayers) {
    struct Case {  // kappa, eps, mu, kl and (w, mpmath's dF/dw)
        double kappa, eps, mu, kl;
        std::vector<std::pair<double, double>> w_ref;
    };
    const std::vector<Case> cases = {
        {1.0, 0.03, 0.05, 3000.0,
         {{-1.9, -0.5263157894761519}, {-1.2, -0.8333362826374109}, {-0.7, -1.489675189058965}, {-0.31, -99.08835731473435},
          {-0.05, 11287.63267084927}, {0.05, 5259.041474852018}, {0.31, 9.848974049205577}, {0.7, 1.429016385572857},
          {1.2, 0.8333333353223639}, {1.9, 0.5263157894736843}}},
        {1.8, 0.25, 600.0, 1000.0,
         {{-1.5, -0.6661140105411506}, {-0.2, -3.188748184128682}, {0.01, -4.259783081200280}, {0.7, 1.459633964581266},
          {1.9, 0.5265242099255935}}},
        {3.0, 1.0, 0.02, 1000.0,
         {{-1.9, -3.201085877453898}, {-0.3, 3286.820862571331}, {0.004, -74639.91629262380}, {0.5, -1415.525147280463},
          {1.9, 5.021001338802881}}},
    };
    double worst = 0.0;
    for (const Case& c : cases) {
        const KernelTable k({c.kappa, c.eps, c.mu, c.kl});
        for (auto [w, ref] : c.w_ref) {
            double value = 0.0;
            k.dFdw_values(&w, 1, &value);
            const double scale = std::fabs(ref) + c.kl / std::fabs(w);
            worst = std::max(worst, std::fabs(value - ref) / scale);
            EXPECT_LT(std::fabs(value - ref), 3e-15 * scale) << "kappa " << c.kappa << " eps " << c.eps << " w " << w;
            EXPECT_EQ(k.dFdw(w), value);
        }
    }
    std::printf("dF/dw against mpmath: worst %.2e of |dF/dw| + kl/|w|\n", worst);
}

// A spectrum's dF/dw is F1'/eps plus each term's viscous part: against the one-term kernels' quadrature-checked values
// (test above) summed independently, and against KernelValues::dFdw (the same terms summed per point).
TEST(KernelTable, SpectrumDerivativeIsTheSumOfItsTerms) {
    LayerParameters p{1.8, 0.1, 0.05, 0.0};
    p.spectrum = {{300.0, 0.05}, {200.0, 0.3}, {50.0, 3.0}};
    const KernelTable k(p);
    ASSERT_EQ(k.term_count(), 3);
    const std::vector<double> abs_w = {1e-3, 0.04, 0.3, 1.2};
    std::vector<KernelTable::Pair> sum(abs_w.size()), term(abs_w.size()), elastic(abs_w.size());
    KernelTable({1.8, 0.1, 1.0, 0.0}).dFdw_pairs(abs_w.data(), 4, elastic.data());
    for (std::size_t i = 0; i < abs_w.size(); ++i) sum[i] = elastic[i];
    double scale = 0.0;
    for (const ViscousTerm& t : p.spectrum) {
        KernelTable({1.8, 0.1, t.mu, t.kl}).dFdw_pairs(abs_w.data(), 4, term.data());
        for (std::size_t i = 0; i < abs_w.size(); ++i) {
            sum[i].plus += term[i].plus - elastic[i].plus, sum[i].minus += term[i].minus - elastic[i].minus;
            scale = std::max({scale, std::fabs(term[i].plus), std::fabs(term[i].minus)});
        }
    }
    std::vector<KernelTable::Pair> fast(abs_w.size());
    k.dFdw_pairs(abs_w.data(), 4, fast.data());
    for (std::size_t i = 0; i < abs_w.size(); ++i) {
        EXPECT_NEAR(fast[i].plus, sum[i].plus, 1e-14 * scale) << "w = " << abs_w[i];
        EXPECT_NEAR(fast[i].minus, sum[i].minus, 1e-14 * scale) << "w = " << -abs_w[i];
        for (double w : {abs_w[i], -abs_w[i]}) {  // KernelValues::dFdw: the same sum, a point at a time
            const double v = w > 0 ? fast[i].plus : fast[i].minus;
            EXPECT_NEAR(v, k.dFdw(w), 1e-14 * scale) << "w = " << w;
        }
    }
}

// Where K2 decays (|t| >= wake_table_direct_t) F takes it from the viscous table's K2 nodes: as kl (B + F4 - gamma)
// it cancelled O(ln(|t|/c)) terms, and F's values scattered by 2 ... 6 units of 2^-53 kl from point to point (kappa
// 1.8, eps 0.25, mu 0.1, kl 1e4; now 0.04 at |w| = 0.5, below 0.01 beyond |w| = 1; 0.17 ... 0.33 of 2^-53 (kl + |F|)
// at kappa 1, eps 1, where |F| ~ 2e3). Measured here as the rms of fourth differences over 4000 points 1e-7 apart (the
// smooth part contributes ~1e-23), divided by sqrt(70): the noise of one value. K2 against the GSL quadrature of eq 2.3
// (QAWF, whose values agree with the tables to ~1e-16 though its estimate says 1.5e-14): within 6e-16 at |t| >= 1
// (up to 1.1e-15 before, at 11 points). F(w) of mu >= 2/3 (its exponential tables' route, bx = B + E4 - gamma -
// expm1 ln mu) cancelled likewise (4.2e-14 kl at kappa 1.8, eps 0.25, mu 0.7, w = 1.988 against F1 + kl K2 by QAWF):
// within 3e-15 kl now.
TEST(KernelTable, FarFieldViscousPartFromTheK2NodesIsFreeOfCancellationNoise) {
    for (const LayerParameters& p : {LayerParameters{1.8, 0.25, 0.1, 1e4}, LayerParameters{1.0, 1.0, 0.1, 1e4}}) {
        const KernelTable k(p);
        for (double w0 : {-1.9, -1.0, 0.5, 1.0, 1.9}) {
            if (std::fabs(w0) / p.eps < wake_table_direct_t) continue;
            const int n = 4000;
            std::vector<double> w(n), f(n);
            for (int i = 0; i < n; ++i) w[i] = w0 + (w0 > 0 ? 1e-7 : -1e-7) * i;  // away from w = 0
            k.F_values(w.data(), n, f.data());
            double sum = 0.0, largest = 0.0;
            for (int i = 0; i + 4 < n; ++i) {
                const double d4 = f[i] - 4 * f[i + 1] + 6 * f[i + 2] - 4 * f[i + 3] + f[i + 4];
                sum += d4 * d4, largest = std::max(largest, std::fabs(f[i]));
            }
            // in units of 2^-53 (kl + |F|): the rounding of kl and of F itself (|F| ~ 1e3 at kappa 1, eps 1)
            const double noise = std::sqrt(sum / (n - 4) / 70.0) / ((p.kl + largest) * 0x1p-53);
            std::printf("  %s w = %.1f: F's noise %.3f x 2^-53 (kl + |F|)\n", p.describe().c_str(), w0, noise);
            EXPECT_LT(noise, 0.5) << p.describe() << " w0 = " << w0;  // 2 ... 5 before
        }
        for (double w : {-1.9, -1.3, -0.77, 0.41, 0.77, 1.3, 1.9}) {
            if (std::fabs(w) / p.eps < wake_table_direct_t) continue;
            const Estimate r = reference_K2_direct(w / p.eps, p.kappa, p.eps / p.mu);
            EXPECT_NEAR(k.K2(w), r.value, 6e-16) << p.describe() << " w = " << w;
            double f = 0.0;
            k.F_values(&w, 1, &f);
            EXPECT_NEAR(f, k.F1(w / p.eps) + p.kl * k.K2(w), 1e-15 * p.kl) << p.describe() << " w = " << w;
        }
    }
    const LayerParameters p{1.8, 0.25, 0.7, 1e4};  // mu >= 2/3: F(w) by the exponential tables below |t| = 1
    const KernelTable k(p);
    for (double w : {-1.988, -1.3, -0.77, -0.41, 0.41, 0.77, 1.3, 1.988}) {
        const Estimate r = reference_K2_direct(w / p.eps, p.kappa, p.eps / p.mu);
        EXPECT_NEAR(k.F(w), k.F1(w / p.eps) + p.kl * r.value, 3e-15 * p.kl) << p.describe() << " w = " << w;
        EXPECT_EQ(k.F(w), k.all(w).F) << p.describe() << " w = " << w;
    }
}
