#pragma once
// The benchmarks' main, as the punchkit program runs: large matrices reuse pages (memory.hpp).
#include <benchmark/benchmark.h>

#include "punchkit/memory.hpp"

#define PUNCHKIT_BENCHMARK_MAIN()                                            \
    int main(int argc, char** argv) {                                        \
        punchkit::reuse_large_allocations();                                 \
        benchmark::Initialize(&argc, argv);                                  \
        if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;    \
        benchmark::RunSpecifiedBenchmarks();                                 \
        benchmark::Shutdown();                                               \
        return 0;                                                            \
    }
