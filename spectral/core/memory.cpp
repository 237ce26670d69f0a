#include "punchkit/memory.hpp"

#include <climits>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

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

}  // namespace punchkit
