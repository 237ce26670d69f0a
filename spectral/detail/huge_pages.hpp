#pragma once
// Private: transparent huge pages for large set-up matrices that are written once and cached. On virtual machines a
// page fault costs microseconds (memory.hpp): the first touch of a fresh 25 MB interpolation matrix (m = 12288,
// n = 256) took ~9500 faults and more time than its divisions (61 ms, of which ~20 the arithmetic; measured). Where
// the kernel's THP mode is `madvise`, advising the range lets each fault map 2 MiB. Advice only: no effect elsewhere.
#include <cstddef>
#include <cstdint>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace punchkit::detail {

/// Advises huge pages for the whole 4 KiB pages inside [data, data + bytes) before they are first written. Returns
/// whether the advice was taken (false below 4 MiB: small, nothing to gain; or where madvise refuses it).
inline bool advise_huge_page_range(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t page = 4096, huge = std::uintptr_t(2) << 20;
    if (bytes < 2 * huge) return false;
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
    return end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0;
#else
    (void)data, (void)bytes;
    return false;
#endif
}

/// advise_huge_page_range for count doubles (advice only: a refusal changes nothing but the page size).
inline void advise_huge_pages(double* data, std::size_t count) { (void)advise_huge_page_range(data, count * sizeof(double)); }

}  // namespace punchkit::detail
