// Retardation spectra (issue 17): one term equals today's path; linearity (equal-lambda terms add up, a two-term
// kernel is the superposition of one-term kernels); the GSL reference generalized; interconversion of the
// relaxation and creep forms; a 10-term material against a high-N reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/material.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/physical_case.hpp"
#include "punchkit/reference_kernel.hpp"
#include "punchkit/unilateral_flat_punch.hpp"

using namespace punchkit;

namespace {

LayerParameters one_term_spectrum(double kappa, double eps, double mu, double kl) {
    LayerParameters p{kappa, eps, 123.0, 456.0};  // the fields must be ignored
    p.spectrum = {{kl, mu}};
    return p;
}

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

void expect_kernels_equal(const KernelTable& a, const KernelTable& b, double tol) {
    for (double w : {-2.0, -1.3, -0.5, -1e-3, 0.0, 2e-3, 0.4, 1.1, 2.0}) {
        const KernelValues x = a.all(w), y = b.all(w);
        for (double KernelValues::*f : {&KernelValues::F1, &KernelValues::F, &KernelValues::G, &KernelValues::K2}) {
            if (std::isnan(y.*f)) continue;
            EXPECT_NEAR(x.*f, y.*f, tol * std::max(1.0, std::fabs(y.*f))) << "w = " << w;
        }
        if (w != 0) {
            EXPECT_NEAR(x.dFdw, y.dFdw, tol * std::max(1.0, std::fabs(y.dFdw))) << "w = " << w;
        }
        for (auto pf : {&KernelTable::F_pair, &KernelTable::G_pair, &KernelTable::regular_pair, &KernelTable::derivative_regular_pair}) {
            if (w <= 0) continue;
            const ValuePair u = (a.*pf)(w), v = (b.*pf)(w);
            EXPECT_NEAR(u.plus, v.plus, tol * std::max(1.0, std::fabs(v.plus))) << "w = " << w;
            EXPECT_NEAR(u.minus, v.minus, tol * std::max(1.0, std::fabs(v.minus))) << "w = " << w;
        }
    }
}

}  // namespace

// ---------------------------------------------------------------- parameters
TEST(Spectrum, ValidationNamesTheTerm) {
    LayerParameters p = LayerParameters::with_spectrum(1.8, 0.25, {{300, 20}, {700, 2000}, {5, -1}});
    try {
        p.validate();
        FAIL() << "no exception";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "spectrum[2].mu");
    }
    p.spectrum[2] = {-1, 3};
    try {
        p.validate();
        FAIL() << "no exception";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "spectrum[2].kl");
    }
    p.spectrum.assign(max_spectrum_terms + 1, {1, 1});
    EXPECT_THROW(p.validate(), InvalidParameter);
    p.spectrum.assign(max_spectrum_terms, {1, 1});
    EXPECT_NO_THROW(p.validate());
    const LayerParameters q = LayerParameters::with_spectrum(1.8, 0.25, {{300, 20}, {700, 2000}, {0, 5}});
    EXPECT_EQ(q.term_count(), 2);           // kl = 0 dropped
    EXPECT_EQ(q.dominant().mu, 20.0);       // largest kl/mu
    EXPECT_EQ(q.total_kl(), 1000.0);
    LayerParameters r{1.8, 0.01, 1.0, 10.0};
    r.spectrum = {{10, 1}, {5, 0.001}};
    EXPECT_THROW(KernelTable k(r); solve_flat_punch(k, {.n = 8}), InvalidParameter);  // mu_1 < 0.01
}

// ---------------------------------------------------------------- one term == today's path
TEST(Spectrum, OneTermKernelIsTodays) {
    for (auto [eps, mu, kl] : {std::tuple{0.25, 600.0, 1000.0}, {8.0, 0.3, 50.0}, {0.05, 2.0, 1e4}}) {
        const KernelTable a(one_term_spectrum(1.8, eps, mu, kl)), b(LayerParameters{1.8, eps, mu, kl});
        EXPECT_EQ(a.term_count(), 1);
        expect_kernels_equal(a, b, 1e-14);
        const ReferenceKernel ra(one_term_spectrum(1.8, eps, mu, kl)), rb(LayerParameters{1.8, eps, mu, kl});
        EXPECT_EQ(ra.values(0.7).F, rb.values(0.7).F);
    }
}

TEST(Spectrum, OneTermSolversAreTodays) {
    struct Case {
        double eps, mu, kl;
        Variant v;
        Nodes nodes;
    };
    // separable, windowed, sine-mapped (kl/mu = 1e3), paper
    for (const Case& c : {Case{0.25, 600, 1000, Variant::spectral, Nodes::automatic}, Case{1.0, 0.3, 10, Variant::spectral, Nodes::automatic},
                          Case{0.25, 1, 1000, Variant::spectral, Nodes::automatic}, Case{0.25, 600, 1000, Variant::paper, Nodes::automatic}}) {
        const KernelTable a(one_term_spectrum(1.8, c.eps, c.mu, c.kl)), b(LayerParameters{1.8, c.eps, c.mu, c.kl});
        const FlatPunchSolution fa = solve_flat_punch(a, {.n = 32, .variant = c.v, .nodes = c.nodes}),
                                fb = solve_flat_punch(b, {.n = 32, .variant = c.v, .nodes = c.nodes});
        EXPECT_NEAR(fa.P_per_g, fb.P_per_g, 1e-14 * fb.P_per_g);
        EXPECT_NEAR(fa.e_over_a, fb.e_over_a, 1e-14);
        EXPECT_EQ(fa.scheme, fb.scheme);
        const ParabolicPunchSolution pa = solve_parabolic_punch(a, {.n = 32, .variant = c.v, .nodes = c.nodes}),
                                     pb = solve_parabolic_punch(b, {.n = 32, .variant = c.v, .nodes = c.nodes});
        EXPECT_NEAR(pa.a, pb.a, 1e-14 * pb.a);
        EXPECT_NEAR(pa.gamma, pb.gamma, 1e-14 * std::fabs(pb.gamma));
        EXPECT_NEAR(pa.g, pb.g, 1e-14 * std::fabs(pb.g));
        EXPECT_EQ(pa.scheme, pb.scheme);
    }
    // the unilateral flat punch (eps = 8, mu = 600: separation behind)
    const KernelTable a(one_term_spectrum(1.8, 8, 600, 1000)), b(LayerParameters{1.8, 8, 600, 1000});
    const UnilateralFlatPunchSolution ua = solve_unilateral_flat_punch(a, {.n = 32}), ub = solve_unilateral_flat_punch(b, {.n = 32});
    EXPECT_NEAR(ua.c2, ub.c2, 1e-14);
    EXPECT_NEAR(ua.P_per_g, ub.P_per_g, 1e-14 * ub.P_per_g);
}

TEST(Spectrum, OneTermMaterialIsTodaysPhysicalCase) {
    PhysicalCase c;
    c.P = 1000, c.R = 0.1, c.h = 0.06, c.V = 4.5, c.lambda = 1, c.kl = 1000.0, c.G = 1e6, c.nu = 0.3, c.n = 32;
    const PhysicalSolution today = solve_physical_case(c);
    PhysicalCase m = c;
    m.material = Material{0.3, CreepSpectrum{1e6, {{1000.0, 1.0}}}};
    m.lambda = 0, m.kl.reset(), m.G = 0;  // replaced by the material
    const PhysicalSolution s = solve_physical_case(m);
    EXPECT_NEAR(s.a, today.a, 1e-14 * today.a);
    EXPECT_NEAR(s.T, today.T, 1e-14 * std::fabs(today.T));
}

// ---------------------------------------------------------------- linearity
TEST(Spectrum, EqualLambdaTermsAddUp) {
    for (auto [eps, mu] : {std::pair{0.25, 600.0}, {1.0, 0.4}, {0.25, 3.0}}) {
        const KernelTable split(LayerParameters::with_spectrum(1.8, eps, {{300, mu}, {700, mu}})),
            merged(LayerParameters{1.8, eps, mu, 1000});
        EXPECT_EQ(split.term_count(), 2);
        // the one-term F has its own fast formula (one stencil on B + E4 - expm1 ln mu): the two paths round
        // differently, and kl = 1000 multiplies K2's ~1e-15 rounding (seen: 4.4e-13 in F at w = 2)
        expect_kernels_equal(split, merged, 1e-12);
        const FlatPunchSolution a = solve_flat_punch(split, {.n = 48}), b = solve_flat_punch(merged, {.n = 48});
        EXPECT_NEAR(a.P_per_g, b.P_per_g, 1e-13 * b.P_per_g);
        EXPECT_NEAR(a.e_over_a, b.e_over_a, 1e-13);
        for (Variant v : {Variant::spectral, Variant::paper}) {
            const ParabolicPunchSolution pa = solve_parabolic_punch(split, {.n = 48, .variant = v}),
                                         pb = solve_parabolic_punch(merged, {.n = 48, .variant = v});
            EXPECT_NEAR(pa.a, pb.a, 1e-13 * pb.a);
            EXPECT_NEAR(pa.gamma, pb.gamma, 1e-13);
            EXPECT_NEAR(pa.g, pb.g, 1e-13);
        }
    }
}

TEST(Spectrum, TwoTermKernelIsTheSuperpositionOfOneTermKernels) {
    const double eps = 0.25;
    const KernelTable two(LayerParameters::with_spectrum(1.8, eps, {{300, 20}, {700, 2000}}));
    const KernelTable k1(LayerParameters{1.8, eps, 20, 300}), k2(LayerParameters{1.8, eps, 2000, 700}),
        el(LayerParameters{1.8, eps, 1, 0});
    for (double w = -2.0; w <= 2.0; w += 0.0625) {
        const KernelValues v = two.all(w), a = k1.all(w), b = k2.all(w), e = el.all(w);
        EXPECT_NEAR(v.F, a.F + b.F - e.F, 1e-13 * std::max(1.0, std::fabs(v.F))) << w;
        EXPECT_NEAR(v.G, a.G + b.G - e.G, 1e-13 * std::max(1.0, std::fabs(v.G))) << w;
        EXPECT_NEAR(v.K2 * 1000, 300 * a.K2 + 700 * b.K2, 1e-12 * std::max(1.0, std::fabs(v.K2 * 1000))) << w;
    }
}

TEST(Spectrum, TwoTermKernelAgainstTheGslReference) {
    const LayerParameters p = LayerParameters::with_spectrum(1.8, 0.25, {{300, 20}, {700, 2000}});
    const KernelTable fast(p);
    const ReferenceKernel ref(p);
    for (double w : {-1.9, -1.0, -0.3, 0.01, 0.5, 1.0, 1.7}) {
        const KernelValues f = fast.all(w), r = ref.values(w), e = ref.errors(w);
        for (double KernelValues::*m : {&KernelValues::F, &KernelValues::G, &KernelValues::dFdw, &KernelValues::K2}) {
            const double scale = std::max(1.0, std::fabs(r.*m));
            EXPECT_NEAR(f.*m, r.*m, std::max(2e-12 * scale, 4 * e.*m)) << w;
        }
    }
}

// ---------------------------------------------------------------- interconversion
namespace {
RelaxationSpectrum maxwell(int terms) {
    RelaxationSpectrum r{1e6, {}};
    for (int i = 0; i < terms; ++i) r.terms.push_back({1e6 * (1.0 + 3.0 * std::sin(1.0 + i) * std::sin(1.0 + i)) * std::pow(2.0, -0.5 * i), std::pow(10.0, 1.0 - i)});
    return r;
}
}  // namespace

TEST(Interconversion, OneTermClosedForm) {
    const RelaxationSpectrum r{2e6, {{5e6, 0.3}}};
    const CreepSpectrum c = creep_from_relaxation(r);
    ASSERT_EQ(c.terms.size(), 1u);
    EXPECT_NEAR(c.G_f, 7e6, 1e-15 * 7e6);
    EXPECT_NEAR(c.terms[0].kl, 2.5, 1e-14);
    EXPECT_NEAR(c.terms[0].lambda, 0.3 * 7.0 / 2.0, 1e-15);
}

TEST(Interconversion, RoundTripAndLaplaceDomain) {
    for (int n : {1, 3, 10}) {
        const RelaxationSpectrum r = maxwell(n);
        const CreepSpectrum c = creep_from_relaxation(r);
        ASSERT_EQ(c.terms.size(), static_cast<std::size_t>(n));
        for (const CreepTerm& t : c.terms) EXPECT_GT(t.kl, 0.0);
        const RelaxationSpectrum back = relaxation_from_creep(c);
        ASSERT_EQ(back.terms.size(), static_cast<std::size_t>(n));
        EXPECT_NEAR(back.G_inf, r.G_inf, 1e-13 * r.G_inf) << n;
        for (int i = 0; i < n; ++i) {  // both sorted by decreasing tau
            EXPECT_NEAR(back.terms[i].tau, r.terms[i].tau, 1e-13 * r.terms[i].tau) << n << " " << i;
            EXPECT_NEAR(back.terms[i].G, r.terms[i].G, 1e-13 * r.terms[i].G) << n << " " << i;
        }
        double worst = 0;
        for (double ls = -6; ls <= 6; ls += 0.05) {
            const double s = std::pow(10.0, ls);
            worst = std::max(worst, std::fabs(relaxation_laplace(r, s) * creep_laplace(c, s) - 1.0));
        }
        EXPECT_LT(worst, 1e-14) << n;
    }
}

TEST(Interconversion, RubberExampleFile) {
    // examples/materials/rubber.json (read by the CLI test and the README): 8 Maxwell terms
    const RelaxationSpectrum r{1e6, {{2e7, 1e-3}, {3e7, 1e-2}, {3e7, 1e-1}, {1.8e7, 1.0}, {8e6, 10.0}, {3e6, 100.0}, {1.2e6, 1e3}, {5e5, 1e4}}};
    const CreepSpectrum c = creep_from_relaxation(r);
    EXPECT_NEAR(c.G_f, 1.117e8, 1e-6);
    double kl = 0;
    for (const CreepTerm& t : c.terms) kl += t.kl;
    EXPECT_NEAR(1 + kl, c.G_f / r.G_inf, 1e-12 * c.G_f / r.G_inf);  // the relaxed modulus
    for (std::size_t i = 0; i < c.terms.size(); ++i) EXPECT_GT(c.terms[i].lambda, r.terms[r.terms.size() - 1 - i].tau);  // interlacing
}

TEST(Interconversion, Validation) {
    try {
        creep_from_relaxation({1e6, {{1e6, 1}, {-2, 3}}});
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "relaxation[1].G");
    }
    EXPECT_THROW(creep_from_relaxation({0.0, {{1e6, 1}}}), InvalidParameter);
    try {
        relaxation_from_creep({1e6, {{1, 1}, {2, 0}}});
        FAIL();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.parameter(), "creep[1].lambda");
    }
}

// ---------------------------------------------------------------- a 10-term material to 12 digits at N <= 256
// 10 terms kl_i = 300 s 0.7^i, mu_i = 10^(i/2) (1 to 3e4), eps = 0.5: s = 0.1 (sum kl_i/mu_i = 39, Chebyshev nodes)
// and s = 1 (385, sine-mapped nodes, edge layers of widths 1/300 to 1e4 at once), at N = 128 against Chebyshev
// nodes at N = 1024 (an independent node set; the mapped scheme's and the reference's errors are unrelated).
// Measured at N = 128: flat 9e-16 / 4e-15 in P, e; parabolic 2e-15 / 1e-14 in a, gamma, e, g.
TEST(Spectrum, TenTermsTo12DigitsAtN128) {
    for (double s : {0.1, 1.0}) {
        std::vector<ViscousTerm> t;
        for (int i = 0; i < 10; ++i) t.push_back({s * 300.0 * std::pow(0.7, i), std::pow(10.0, 0.5 * i)});
        const KernelTable k(LayerParameters::with_spectrum(1.8, 0.5, t));
        ASSERT_EQ(k.term_count(), 10);
        const FlatPunchSolution fr = solve_flat_punch(k, {.n = 1024, .error_estimate = false, .nodes = Nodes::chebyshev});
        const FlatPunchSolution f = solve_flat_punch(k, {.n = 128});
        EXPECT_EQ(std::string(f.scheme), s == 1.0 ? "sine-mapped" : "separable");
        EXPECT_LT(rel(f.P_per_g, fr.P_per_g), 1e-12) << s;
        EXPECT_LT(std::fabs(f.e_over_a - fr.e_over_a), 1e-12) << s;
        EXPECT_LT(std::max(f.error_P, f.error_e), 1e-9) << s;  // the estimate (the change from n/2) is below too
        const ParabolicPunchSolution pr = solve_parabolic_punch(k, {.n = 1024, .error_estimate = false, .nodes = Nodes::chebyshev});
        const ParabolicPunchSolution p = solve_parabolic_punch(k, {.n = 128});
        EXPECT_EQ(std::string(p.scheme), s == 1.0 ? "sine-mapped" : "separable");
        EXPECT_LT(rel(p.a, pr.a), 1e-12) << s;
        EXPECT_LT(std::fabs(p.gamma - pr.gamma), 1e-12 * pr.a) << s;
        EXPECT_LT(std::fabs(p.e - pr.e), 1e-12 * pr.a) << s;
        EXPECT_LT(std::fabs(p.g - pr.g), 1e-12 * pr.a) << s;
        EXPECT_LT(p.error_estimate, 1e-12) << s;
    }
}

// Slow motion (every mu_i / 30: mu_i = 0.033 .. 1054, three terms below mu = 1 take the windowed split). The sine-mapped
// scheme evaluates the whole spectrum in one pass per fine-grid sample (F or G from one stencil, the terms' windowed
// log coefficients summed on one log row); the reference, Chebyshev nodes at N = 1024, superposes the one-term
// matrices (each term's own kernel lookups and fine grid) on an independent node set.
// Measured at N = 128: flat 2e-14 / 1e-14 in P, e; parabolic 1e-15 / 1e-14 / 1e-15 / 3e-16 in a, gamma, e, g.
TEST(Spectrum, SlowTenTermsWithWindowedTermsTo12DigitsAtN128) {
    std::vector<ViscousTerm> t;
    for (int i = 0; i < 10; ++i) t.push_back({30.0 * std::pow(0.7, i), std::pow(10.0, 0.5 * i) / 30.0});
    const KernelTable k(LayerParameters::with_spectrum(1.8, 0.5, t));
    const FlatPunchSolution fr = solve_flat_punch(k, {.n = 1024, .error_estimate = false, .nodes = Nodes::chebyshev});
    const FlatPunchSolution f = solve_flat_punch(k, {.n = 128});
    EXPECT_EQ(std::string(f.scheme), "sine-mapped");
    EXPECT_LT(rel(f.P_per_g, fr.P_per_g), 1e-12);
    EXPECT_LT(std::fabs(f.e_over_a - fr.e_over_a), 1e-12);
    const ParabolicPunchSolution pr = solve_parabolic_punch(k, {.n = 1024, .error_estimate = false, .nodes = Nodes::chebyshev});
    const ParabolicPunchSolution p = solve_parabolic_punch(k, {.n = 128});
    EXPECT_EQ(std::string(p.scheme), "sine-mapped");
    EXPECT_LT(rel(p.a, pr.a), 1e-12);
    EXPECT_LT(std::fabs(p.gamma - pr.gamma), 1e-12 * pr.a);
    EXPECT_LT(std::fabs(p.e - pr.e), 1e-12 * pr.a);
    EXPECT_LT(std::fabs(p.g - pr.g), 1e-12 * pr.a);
    EXPECT_GE(p.error_estimate, std::fabs(p.a - pr.a) / pr.a);  // honest
}

// The one-stencil values of a spectrum (F_values, G_values: terms with and without the remainders' table bx) against
// the superposition of the one-term kernels' pair lookups, at signed w including 0 and beyond the F1 table; with the
// terms mu_i >= 1 split, against the same minus their log parts kl_i expm1(w/mu_i) ln|w| (closed form).
TEST(Spectrum, OneStencilValuesAreTheSuperpositionOfOneTermPairs) {
    for (double eps : {0.5, 0.01}) {
        const std::vector<ViscousTerm> t{{30, 0.04}, {10, 0.5}, {5, 3.0}, {2, 800.0}};
        const KernelTable k(LayerParameters::with_spectrum(1.8, eps, t));
        const KernelTable el(LayerParameters{1.8, eps, 1, 0});
        std::vector<double> w;
        for (double x = -2.0; x <= 2.0; x += 0.0625) w.push_back(x);
        for (double x : {1e-9, -1e-9, 0.9 * eps, -std::min(2.0, 30 * eps)}) w.push_back(x);
        const int count = static_cast<int>(w.size());
        std::vector<double> F(w.size()), G(w.size()), Fs(w.size()), Gs(w.size());
        k.F_values(w.data(), count, F.data());
        k.G_values(w.data(), count, G.data());
        k.F_values(w.data(), count, Fs.data(), 1.0);  // the terms with mu_i >= 1 split
        k.G_values(w.data(), count, Gs.data(), 1.0);
        for (std::size_t i = 0; i < w.size(); ++i) {
            const double a = std::fabs(w[i]);
            auto pick = [&](ValuePair v) { return w[i] >= 0 ? v.plus : v.minus; };
            double f = pick(el.F_pair(a)), g = pick(el.G_pair(a)), fs = 0.0, gs = 0.0;
            for (const ViscousTerm& x : t) {
                const KernelTable one(LayerParameters{1.8, eps, x.mu, x.kl});
                f += pick(one.F_pair(a)) - pick(el.F_pair(a));
                g += pick(one.G_pair(a)) - pick(el.G_pair(a));
                if (x.mu >= 1.0 && w[i] != 0.0) {
                    fs -= x.kl * std::expm1(w[i] / x.mu) * std::log(a);
                    gs += x.kl / x.mu * std::expm1(w[i] / x.mu) * std::log(a);
                }
            }
            EXPECT_NEAR(F[i], f, 1e-13 * std::max(1.0, std::fabs(f))) << "eps " << eps << " w " << w[i];
            EXPECT_NEAR(G[i], g, 1e-13 * std::max(1.0, std::fabs(g))) << "eps " << eps << " w " << w[i];
            EXPECT_NEAR(Fs[i], f + fs, 1e-13 * std::max(1.0, std::fabs(f))) << "eps " << eps << " w " << w[i];
            EXPECT_NEAR(Gs[i], g + gs, 1e-13 * std::max(1.0, std::fabs(g))) << "eps " << eps << " w " << w[i];
        }
        // without the cache the terms keep their own elastic tables: the per-term pair path (not one stencil)
        const KernelTable own(LayerParameters::with_spectrum(1.8, eps, t), {.use_cache = false});
        std::vector<double> Fo(w.size()), Go(w.size());
        own.F_values(w.data(), count, Fo.data(), 1.0);
        own.G_values(w.data(), count, Go.data(), 1.0);
        for (std::size_t i = 0; i < w.size(); ++i) {
            EXPECT_NEAR(Fo[i], Fs[i], 1e-13 * std::max(1.0, std::fabs(F[i]))) << "eps " << eps << " w " << w[i];
            EXPECT_NEAR(Go[i], Gs[i], 1e-13 * std::max(1.0, std::fabs(G[i]))) << "eps " << eps << " w " << w[i];
        }
        // a one-term kernel splits the same way
        const KernelTable one(LayerParameters{1.8, eps, 3.0, 5.0});
        double a = 0.7, fs, gs;
        one.F_values(&a, 1, &fs, 1.0);
        one.G_values(&a, 1, &gs, 1.0);
        EXPECT_NEAR(fs, one.F(a) - 5.0 * std::expm1(a / 3.0) * std::log(a), 1e-13 * std::fabs(one.F(a)));
        EXPECT_NEAR(gs, one.G(a) + 5.0 / 3.0 * std::expm1(a / 3.0) * std::log(a), 1e-13 * std::fabs(one.G(a)));
    }
}
