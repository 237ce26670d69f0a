#pragma once
// Shared convergence assertions of the solver tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace punchkit::test_support {

/// Algebraic convergence: estimates at n0, 2 n0, 4 n0, ... gain a roughly constant factor 2^p per
/// doubling with the order p in [1.5, 5] (the paper variant's w ln|w| point).
inline void expect_algebraic_orders(const std::vector<double>& estimates, int n0) {
    for (std::size_t i = 0; i + 1 < estimates.size(); ++i) {
        const double p = std::log2(estimates[i] / estimates[i + 1]);
        std::printf("  paper n=%d -> %d: order %.2f\n", n0 << i, n0 << (i + 1), p);
        EXPECT_GT(p, 1.5);
        EXPECT_LT(p, 5.0);
    }
}

}  // namespace punchkit::test_support
