#pragma once
// Deterministic samples of the kernel issue's parameter box:
// kappa in [1.05, 3], eps in [0.05, 50], mu in [0.01, 1e4], kl in [0, 1e4] (log-uniform),
// plus its corners and the paper's point.
#include <cmath>
#include <random>
#include <vector>

#include "punchkit/parameters.hpp"

namespace punchkit::test_support {

inline std::vector<LayerParameters> parameter_box(int random_samples, unsigned seed = 20261213) {
    std::vector<LayerParameters> out{{1.8, 0.25, 600, 1000}, {1.8, 8, 600, 1000}};
    for (double k : {1.05, 3.0})
        for (double e : {0.05, 50.0})
            for (double m : {0.01, 1e4}) out.push_back({k, e, m, 1e4});
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> U(0, 1);
    for (int i = 0; i < random_samples; ++i) {
        LayerParameters p{1.05 + 1.95 * U(g), 0.05 * std::pow(1000.0, U(g)), 0.01 * std::pow(1e6, U(g)),
                          std::pow(1e4, U(g))};
        if (i % 6 == 0) p.kl = 0.0;
        out.push_back(p);
    }
    return out;
}

inline const std::vector<double>& sample_w() {
    static const std::vector<double> w{-2.0, -1.37, -0.5, -0.061, -0.001, 0.0, 0.0023, 0.11, 0.62, 1.71, 2.0};
    return w;
}

}  // namespace punchkit::test_support
