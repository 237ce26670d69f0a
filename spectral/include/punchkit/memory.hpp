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

/// Marks `bytes` of address space at the heap's top for transparent huge pages before anything touches it (a block
/// malloc'd, advised MADV_HUGEPAGE and freed: it stays mapped after reuse_large_allocations, which must come first).
/// Where the kernel's THP mode is `madvise` the matrices later carved from it fault in 2 MiB at a time instead of
/// 4 KiB: a cold `punchkit parabolic ... --tol 1e-12` took 15000-16000 page faults without it, ~1200 with it (README,
/// Performance, round 14). Reserves address space (pages are backed when first written; under strict overcommit the
/// block counts as committed). Returns false if the block did not come from the heap (reuse_large_allocations not in
/// effect), is below 4 MiB, or the advice failed. Process-wide, opt-in like
/// reuse_large_allocations (the punchkit program and the benchmarks call both; warm solves are unchanged, within 1%).
bool advise_huge_page_heap(std::size_t bytes = std::size_t(512) << 20);

}  // namespace punchkit
