// The symbol L(u) of eq (1.3) and its cancellation-free pieces.
#include <gtest/gtest.h>

#include <cmath>

#include "punchkit/layer_symbol.hpp"

using namespace punchkit;

namespace {
// Textbook form of eq (1.3), fine where no cancellation occurs (moderate u).
double naive_L(double u, double k) {
    return (2 * k * std::sinh(2 * u) - 4 * u) / (2 * k * std::cosh(2 * u) + k * k + 1 + 4 * u * u);
}
}  // namespace

TEST(LayerSymbol, MatchesEquation13AtModerateU) {
    for (double k : {1.0, 1.8, 3.0})
        for (double u : {0.05, 0.3, 0.9, 1.0, 1.1, 2.5, 6.0})
            EXPECT_NEAR(layer_symbol(u, k), naive_L(u, k), 4e-16) << "kappa=" << k << " u=" << u;
}

TEST(LayerSymbol, IsOddAndHasTheSmallULimit) {
    for (double k : {1.0, 1.8, 3.0}) {
        EXPECT_EQ(layer_symbol(-0.7, k), -layer_symbol(0.7, k));
        // L(u) ~ 4 (kappa-1) u / (kappa+1)^2 (limit case of eq 1.3)
        EXPECT_NEAR(layer_symbol_over_u(0.0, k), 4 * (k - 1) / ((k + 1) * (k + 1)), 1e-16);
        EXPECT_NEAR(layer_symbol_over_u(1e-6, k), layer_symbol_over_u(0.0, k), 1e-11);
    }
}

TEST(LayerSymbol, OneMinusLDecaysLikeFourUSquaredOverKappaTimesExp) {
    // 1 - L ~ (4u^2/kappa) e^{-2u} (1 + O(1/u)): the cancellation-free form must keep full
    // relative precision where 1 - naive_L would be all rounding.
    for (double k : {1.0, 1.8, 3.0}) {
        const double u = 200.0;
        // exact asymptote: (kappa^2 + (1 + 2u)^2)/(kappa e^{2u}) up to a relative O(u^2 e^{-2u})
        const double ratio = one_minus_layer_symbol(u, k) / ((k * k + (1 + 2 * u) * (1 + 2 * u)) / k * std::exp(-2 * u));
        EXPECT_NEAR(ratio, 1.0, 1e-14);
        EXPECT_NEAR(one_minus_layer_symbol(0.8, k), 1.0 - naive_L(0.8, k), 1e-15);
    }
}

TEST(LayerSymbol, RemainderIsContinuousAcrossItsBranches) {
    // The branches switch at u = 1; values either side from mpmath (30 digits), kappa = 1.8.
    EXPECT_NEAR(layer_symbol_remainder(0.999999, 1.8), -0.34584269216015759564, 2e-16);
    EXPECT_NEAR(layer_symbol_remainder(1.000001, 1.8), -0.34584202283849195124, 2e-16);
    for (double k : {1.0, 1.8, 3.0})
        EXPECT_NEAR(layer_symbol_remainder(0.5, k), naive_L(0.5, k) / 0.5 - std::tanh(0.5) / 0.5, 1e-15);
}

TEST(LayerSymbol, StripWidthMatchesIndependentRootFinding) {
    // Zeros of 2 kappa cosh 2u + kappa^2 + 1 + 4u^2 nearest the real axis, found independently
    // with mpmath.findroot (30 digits): kappa = 1 -> 0.73908513 i, 1.8 -> 0.91278494 i, 3 -> 1.1896165 i.
    EXPECT_NEAR(layer_symbol_strip(1.0), 0.73908513, 1e-8);
    EXPECT_NEAR(layer_symbol_strip(1.8), 0.91278494, 1e-8);
    EXPECT_NEAR(layer_symbol_strip(3.0), 1.1896165, 1e-7);
}
