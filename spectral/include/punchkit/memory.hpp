#pragma once
/// \file memory.hpp
/// Page-fault avoidance for repeated large (N^2) matrices.
///
/// glibc serves blocks above 128 KiB (adaptively up to 32 MiB) by mmap and returns them to the
/// system on free, so every fresh N x N matrix touches new pages. On virtual machines a page fault
/// costs microseconds: filling a fresh 1024 x 1024 matrix took 20.4 ms there against 0.16 ms for
/// reused memory (bench_assembly BM_FreshMatrixFill, 2-core CI machine), more than the kernel sampling.
#include <cstddef>

namespace punchkit {

/// Serves allocations up to `bytes` from the heap and keeps freed memory mapped (glibc mallopt
/// M_MMAP_THRESHOLD, M_TRIM_THRESHOLD), so later matrices reuse pages. Process-wide; opt-in (the
/// punchkit program and the benchmarks call it). Returns false where unsupported (non-glibc).
bool reuse_large_allocations(std::size_t bytes = std::size_t(1) << 30);

}  // namespace punchkit
