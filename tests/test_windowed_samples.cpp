// The windowed rows' samples from a table (TaylorTable, SmoothPartTable): against closed forms and against the kernel's
// own samples (smooth_part_samples, an evaluation of the kernel independent of the table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "punchkit/kernel.hpp"
#include "spectral/assembly/collocation_matrix.hpp"
#include "spectral/assembly/windowed_samples.hpp"
#include "spectral/bases/taylor_table.hpp"

using namespace punchkit;

namespace {

constexpr double u = 0x1p-53;

TaylorTable table_of(const std::function<double(double)>& f, double half_range, long J) {
    return TaylorTable(half_range / J, J, half_range, [&](const double* w, int count, double* plus, double* minus) {
        for (int q = 0; q < count; ++q) plus[q] = f(w[q]), minus[q] = f(-w[q]);
    });
}

// max |table - f| at +w and -w over `points` points spread over [-range, range]
double table_error(const TaylorTable& t, const std::function<double(double)>& f, double range, int points = 100001) {
    double e = 0.0;
    for (int i = 0; i < points; ++i) {
        const double w = -range + 2.0 * range * i / (points - 1);
        const TaylorTable::Point p = t.point(w);
        e = std::max({e, std::fabs(t.at(p) - f(w)), std::fabs(t.mirrored(p) - f(-w))});
    }
    return e;
}

}  // namespace

TEST(TaylorTable, ReadsAFunctionAtBothSignsToItsTruncationBound) {
    // Closed forms. Runge's 1/(1 + w^2) (its Taylor coefficients ~1/d^k, d = 1): the 11-point interpolant errs by
    // |omega(theta)| h^11 / d^12 <= 4790 (h/d)^11 at theta = 1/2 (omega = prod (theta - i), i = -5 ... 5) and the dropped
    // terms by (h/2d)^8, so at h = 0.1 the error is ~5e-8 and at h = 1/500 at rounding. exp is entire; a polynomial of
    // degree 7 is read exactly (up to its own rounding), also at the one-sided stencils of the ends.
    const auto runge = [](double w) { return 1.0 / (1.0 + w * w); };
    const double coarse = table_error(table_of(runge, 2.0, 20), runge, 2.0), bound = 4790 * std::pow(0.1, 11) + std::pow(0.05, 8);
    std::printf("  Runge at h = 0.1: %.2e (bound %.2e); at h = 0.002: %.2e\n", coarse, bound,
                table_error(table_of(runge, 2.0, 1000), runge, 2.0));
    EXPECT_LT(coarse, 2.0 * bound);
    EXPECT_GT(coarse, 0.1 * bound);  // the error is the interpolant's: the bound is not vacuous
    EXPECT_LT(table_error(table_of(runge, 2.0, 1000), runge, 2.0), 4 * u);
    const auto e = [](double w) { return std::exp(w); };
    EXPECT_LT(table_error(table_of(e, 2.0, 1000), e, 2.0), 8 * u * std::exp(2.0));
    const auto poly = [](double w) {
        double r = 0.0;
        for (int k = 7; k >= 0; --k) r = r * (w - 0.3) + (k % 2 ? -1.0 : 1.0) / (k + 1);
        return r;
    };
    const double scale = std::fabs(poly(-2.0)) + std::fabs(poly(2.0));
    EXPECT_LT(table_error(table_of(poly, 2.0, 13), poly, 2.0), 64 * u * scale);  // h = 2/13, 11 taps: ends one-sided
}

TEST(TaylorTable, CarriesTheNodesRoundingAtMostByItsLebesgueConstant) {
    // Node values c + eps_j with |eps_j| <= 1e-10 (random): every read is within 1.624 max |eps_j| of c (the Lebesgue
    // constant of the degree-10 interpolant truncated to degree 7 on |theta| <= 1/2, computed: 1.6236) away from the
    // one-sided ends. Fails for a wider response (e.g. a reading off the nearest node).
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> noise(-1e-10, 1e-10);
    const long J = 400;
    std::vector<double> plus(J + 1), minus(J + 1);
    for (long j = 0; j <= J; ++j) plus[j] = 1.0 + noise(rng), minus[j] = j == 0 ? plus[0] : 1.0 + noise(rng);
    const TaylorTable t(0.01, J, 4.0, [&](const double*, int, double* p, double* m) {
        std::copy(plus.begin(), plus.end(), p), std::copy(minus.begin(), minus.end(), m);
    });
    double worst = 0.0;
    for (int i = 0; i <= 200000; ++i) {
        const double w = -3.9 + 7.8 * i / 200000.0;
        const TaylorTable::Point p = t.point(w);
        worst = std::max({worst, std::fabs(t.at(p) - 1.0), std::fabs(t.mirrored(p) - 1.0)});
    }
    std::printf("  largest response to node noise of 1e-10: %.4e\n", worst);
    EXPECT_LT(worst, 1.624e-10);
    EXPECT_GT(worst, 1.0e-10);  // the nodes' own values are read
}

namespace {

using Sampler = std::function<void(double x, const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                                   std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er)>;

// The table's samples against the direct ones at 2000 points of the row at x, each with 4 more at spacing 1e-7: the
// rms difference of S (both signs) in units of the direct samples' rounding sigma (the rms of their fourth differences
// / sqrt(70)), and the largest differences of H and E. The points: 60% uniform on [-1, 1], 20% within 1e-3 of each
// edge (an edge row reads the table's last nodes there, whose one-sided stencils are taken directly).
struct TableDeviation {
    double rms_over_sigma, sigma, dH, dE, H_scale;
    bool has_E;
    double ends_rms_over_sigma;  // the same over the points at |w| > 1.999 l (0 without 20 of them)
};
TableDeviation table_deviation(const detail::SmoothPartTable& table, const Sampler& direct, double x) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> at(-1.0, 1.0), edge(0.999, 1.0 - 5e-7);
    std::vector<double> xs(10000), s(xs.size()), r(xs.size()), ts(xs.size()), tr(xs.size());
    for (std::size_t i = 0; i < xs.size(); i += 5) {
        const std::size_t k = i / 5 % 5;
        xs[i] = k < 3 ? at(rng) : (k == 3 ? edge(rng) : -edge(rng));
        for (int j = 1; j < 5; ++j) xs[i + j] = xs[i] + 1e-7 * j;
    }
    std::vector<double> H, E, Hr, Er, tH, tE, tHr, tEr;
    direct(x, xs, s.data(), r.data(), H, E, Hr, Er);
    table.samples(x, xs, ts.data(), tr.data(), tH, tE, tHr, tEr);
    double d2 = 0.0, n2 = 0.0, e2 = 0.0, m2 = 0.0;
    int ends = 0;
    TableDeviation d{0, 0, 0, 0, 0, !tE.empty(), 0};
    for (std::size_t q = 0; q < xs.size(); ++q) {
        d.dH = std::max({d.dH, std::fabs(tH[q] - H[q]), std::fabs(tHr[q] - Hr[q])});
        if (!tE.empty()) d.dE = std::max({d.dE, std::fabs(tE[q] - E[q]), std::fabs(tEr[q] - Er[q])});
        d.H_scale = std::max({d.H_scale, std::fabs(H[q]), std::fabs(Hr[q])});
        if (q % 5) continue;
        const double dq = (ts[q] - s[q]) * (ts[q] - s[q]) + (tr[q] - r[q]) * (tr[q] - r[q]);
        double nq = 0.0;
        for (const double* f : {s.data() + q, r.data() + q}) {
            const double d4 = f[0] - 4 * f[1] + 6 * f[2] - 4 * f[3] + f[4];
            nq += d4 * d4 / 70.0;
        }
        d2 += dq, n2 += nq;
        if (std::fabs(xs[q] - x) > 1.999) e2 += dq, m2 += nq, ++ends;
    }
    d.sigma = std::sqrt(n2 / 4000.0);
    d.rms_over_sigma = std::sqrt(d2 / 4000.0) / d.sigma;
    if (ends >= 20) d.ends_rms_over_sigma = std::sqrt(e2 / m2);
    return d;
}

struct TableCase {
    LayerParameters p;
    int n;
    double l = 1.0, x = 0.137;  // the zone's half-length, the row
};
// The hard slow-motion case (kl/mu = 1e5) and an edge row of it, a thin layer, the corners (eps, mu) = (0.01, 0.01),
// (100, 0.01), a fast one at kl = 1, mu = 0.9 (H's table as long as S's), a spectrum with a separable term (E), and a
// zone of half-length 0.5 (the unilateral punch's).
std::vector<TableCase> table_cases() {
    return {{{1.8, 0.25, 0.1, 1e4}, 256},       {{1.8, 0.25, 0.1, 1e4}, 256, 1.0, 0.99995},
            {{1.0, 0.02, 0.5, 1e4}, 256},       {{1.8, 0.01, 0.01, 1e3}, 256},
            {{1.8, 100.0, 0.01, 1e3}, 256},     {{3.0, 1.0, 0.5, 1.0}, 128},
            {{1.8, 0.25, 0.9, 1e3}, 128},       {LayerParameters::with_spectrum(1.8, 0.25, {{300.0, 0.1}, {50.0, 3.0}}), 192},
            {{1.8, 0.25, 0.1, 1e3}, 256, 0.5, -0.3}};
}

bool has_separable_term(const LayerParameters& p) {
    const std::vector<ViscousTerm> terms = p.terms();
    return std::any_of(terms.begin(), terms.end(), [](const ViscousTerm& t) { return t.mu >= separable_mu_min; });
}

}  // namespace

TEST(SmoothPartTable, MatchesTheKernelsOwnSamplesToTheirRounding) {
    // The windowed flat rows' smooth part S and its log coefficient H from the table against smooth_part_samples (the
    // kernel's lookups, closed forms, window and logarithm at each point): their difference is the two evaluations'
    // rounding, asserted within 3 sigma of the direct samples' own (table_deviation; the table adds at most 1.62x its
    // nodes' rounding: sqrt(1 + 1.62^2) = 1.9). Measured 0.40 ... 1.56 sigma, and 0.65 over the edge row's samples at
    // the far edge (3.13 when those too were read at the table's one-sided stencils). A table whose step misses a scale of
    // the kernel fails: at 4x the steps (eps/15, mu/75, 8/m) the differences were 8.8 ... 196 sigma in 5 of the first 6
    // cases (the first, whose step is 2/m = mu/600 there, 1.42).
    for (const TableCase& c : table_cases()) {
        const KernelTable kernel(c.p);
        const int m = mapped_fine_grid_size(c.n, c.p, c.l);
        const detail::SmoothPartTable table(kernel, c.l, m);
        const std::vector<ViscousTerm> terms = c.p.terms();
        const TableDeviation d = table_deviation(
            table,
            [&](double x, const std::vector<double>& xs, double* s, double* r, std::vector<double>& H, std::vector<double>& E,
                std::vector<double>& Hr, std::vector<double>& Er) {
                detail::smooth_part_samples(kernel, c.l, x, terms, xs, s, r, H, E, Hr, Er);
            },
            c.x);
        std::printf("  %s, l = %g, x = %g, m = %d, step %.2e: rms |S_table - S| %.2f sigma (at |w| > 1.999: %.2f; sigma "
                    "%.2f u max(kl, 1)); max |dH| %.1e, |dE| %.1e\n",
                    c.p.describe().c_str(), c.l, c.x, m, table.step(), d.rms_over_sigma, d.ends_rms_over_sigma,
                    d.sigma / (u * std::max(c.p.total_kl(), 1.0)), d.dH, d.dE);
        EXPECT_LT(d.rms_over_sigma, 3.0) << c.p.describe();
        EXPECT_LT(d.ends_rms_over_sigma, 3.0) << c.p.describe();  // the edge row's samples at the far edge
        EXPECT_LT(d.dH, 40 * u * std::max(d.H_scale, 1.0)) << c.p.describe();  // the window's rounding (its 8th power): 17 u
        EXPECT_EQ(d.has_E, has_separable_term(c.p)) << c.p.describe();
        EXPECT_LT(d.dE, 16 * u * std::max(c.p.total_kl(), 1.0)) << c.p.describe();
    }
}

TEST(SmoothPartTable, DerivativeRowsPartMatchesTheKernelsOwnSamplesToTheirRounding) {
    // The same for the parabolic punch's derivative rows (derivative_smooth_part_samples: dF/dw - H' ln|v| with every
    // term windowed, -G_s - ... otherwise), with the split rows' window (power 12) and the fine rows' (8), on the
    // derivative rows' fine grid (chi_12 with twice the nodes per mu). Measured 0.29 ... 1.74 sigma (1.02 at the far edge;
    // 5.1 with one-sided stencils there). It fails for a coarse
    // step: at 4x the flat rows' steps 3.7 ... 2e5 sigma in 11 of the 12, and chi_12 at 2x (mu/300) 63 ... 100 sigma in
    // 4 of the 6.
    for (const TableCase& c : table_cases()) {
        const KernelTable kernel(c.p);
        if (c.l != 1.0) continue;  // the derivative rows are on [-1, 1]
        const int m = mapped_fine_grid_size(c.n, c.p, 1.0, true);
        const std::vector<ViscousTerm> terms = c.p.terms();
        for (int power : {12, 8}) {
            const auto direct = [&](double x, const std::vector<double>& xs, double* s, double* r, std::vector<double>& H,
                                    std::vector<double>& E, std::vector<double>& Hr, std::vector<double>& Er) {
                detail::derivative_smooth_part_samples(kernel, x, terms, xs, s, r, H, E, Hr, Er, power);
            };
            const double per_mu = power == 12 ? detail::SmoothPartTable::derivative_nodes_per_mu
                                              : detail::SmoothPartTable::nodes_per_mu;
            const detail::SmoothPartTable table(
                c.p, 1.0, m,
                [&](const std::vector<double>& v, double* s, double* r, std::vector<double>& H, std::vector<double>& E,
                    std::vector<double>& Hr, std::vector<double>& Er) { direct(0.0, v, s, r, H, E, Hr, Er); },
                per_mu);
            const TableDeviation d = table_deviation(table, direct, c.x);
            std::printf("  %s, x = %g, power %d, m = %d: rms |S_table - S| %.2f sigma (at |w| > 1.999: %.2f; sigma %.2f u "
                        "max(kl/mu, 1)); max |dH| %.1e\n",
                        c.p.describe().c_str(), c.x, power, m, d.rms_over_sigma, d.ends_rms_over_sigma,
                        d.sigma / (u * std::max(c.p.total_kl_over_mu(), 1.0)), d.dH);
            EXPECT_LT(d.rms_over_sigma, 3.0) << c.p.describe() << " power " << power;
            EXPECT_LT(d.ends_rms_over_sigma, 3.0) << c.p.describe() << " power " << power;
            EXPECT_LT(d.dH, 40 * u * std::max(d.H_scale, 1.0)) << c.p.describe() << " power " << power;
            EXPECT_EQ(d.has_E, has_separable_term(c.p)) << c.p.describe();
        }
    }
}
