#include "punchkit/memory.hpp"

#include <climits>
#include <cstdint>
#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

#include "spectral/detail/huge_pages.hpp"

namespace punchkit {

bool reuse_large_allocations(std::size_t bytes) {
#if defined(__GLIBC__)
    const int b = bytes > static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<int>(bytes);
    return mallopt(M_MMAP_THRESHOLD, b) == 1 && mallopt(M_TRIM_THRESHOLD, b) == 1;
#else
    (void)bytes;
    return false;
#endif
}

bool advise_huge_page_heap(std::size_t bytes) {
#if defined(__GLIBC__) && defined(__linux__) && defined(MADV_HUGEPAGE)
    // The block comes from the heap's top (reuse_large_allocations keeps it there when freed): advising it before it is
    // touched marks that address range, so the matrices later carved from it fault in 2 MiB at a time.
    void* block = std::malloc(bytes);
    if (!block) return false;
    // Below the break: the heap's block, which free keeps mapped (an mmap'd one would be unmapped, the advice lost).
    const bool in_heap = reinterpret_cast<std::uintptr_t>(block) + bytes <= reinterpret_cast<std::uintptr_t>(sbrk(0));
    const bool advised = in_heap && detail::advise_huge_page_range(block, bytes);
    std::free(block);
    return advised;
#else
    (void)bytes;
    return false;
#endif
}

}  // namespace punchkit
