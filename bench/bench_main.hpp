#pragma once
// What the benchmark programs share: their main, as the punchkit program runs (large matrices reuse pages,
// memory.hpp), the paper's case and its kernel, and the minimum as a repetition statistic.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "punchkit/kernel.hpp"
#include "punchkit/memory.hpp"

namespace punchkit::bench {

/// The paper's section 5 case (kappa = 1.8, eps = 0.25, mu = 600, kl = 1000).
inline const LayerParameters paper{1.8, 0.25, 600, 1000};
inline const KernelTable& kernel() {
    static const KernelTable k(paper);
    return k;
}
/// For ComputeStatistics("min", min_of): the machine is shared, minima of repetitions are what we report.
inline double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace punchkit::bench

#define PUNCHKIT_BENCHMARK_MAIN()                                            \
    int main(int argc, char** argv) {                                        \
        punchkit::reuse_large_allocations();                                 \
        punchkit::advise_huge_page_heap();                                   \
        benchmark::Initialize(&argc, argv);                                  \
        if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;    \
        benchmark::RunSpecifiedBenchmarks();                                 \
        benchmark::Shutdown();                                               \
        return 0;                                                            \
    }
