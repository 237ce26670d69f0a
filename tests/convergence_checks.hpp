#pragma once
// Shared convergence assertions of the solver tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "punchkit/parameters.hpp"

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

/// The largest change(q) over the layers q with eps moved by 1 ... 3 ulps up and down: a rounding measure (the true
/// change, ~3 u eps, is far below).
template <class Change>
double largest_change_over_last_bits_of_eps(const LayerParameters& p, Change change) {
    double largest = 0.0, up = p.eps, down = p.eps;
    for (int i = 0; i < 3; ++i) {
        up = std::nextafter(up, 1.0), down = std::nextafter(down, 0.0);
        for (const double e : {up, down}) {
            LayerParameters q = p;
            q.eps = e;
            largest = std::max(largest, change(q));
        }
    }
    return largest;
}

}  // namespace punchkit::test_support
