#include "core/huge_pages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <new>

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include "core/parallel.h"

namespace bumpview::core {

void adviseHugePages(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHugePage = kHugePageBytes;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
    const std::uintptr_t last = (begin + bytes) / kHugePage * kHugePage;
    // madvise(2) needs page-aligned ranges; a partial huge page at either end stays as it is.
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

void populateForWriting(void* data, std::size_t bytes, std::size_t threads) {
#if defined(MADV_POPULATE_WRITE)
    if (bytes < kHugePageBytes) return;
    static const auto kPage = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::size_t parts = std::clamp<std::size_t>(bytes / kHugePageBytes, 1, std::max<std::size_t>(threads, 1));
    parallelRanges(bytes, parts, [&](std::size_t, std::size_t from, std::size_t to) {
        const std::uintptr_t first = (begin + from + kPage - 1) / kPage * kPage;
        const std::uintptr_t last = (begin + to) / kPage * kPage;
        if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
    });
#else
    (void)data;
    (void)bytes;
    (void)threads;
#endif
}

namespace {
std::align_val_t blockAlignment(std::size_t bytes, std::size_t alignment) {
    return std::align_val_t{bytes < kHugePageBytes ? alignment : std::max(alignment, kHugePageBytes)};
}
}  // namespace

void* allocateHugePageBlock(std::size_t bytes, std::size_t alignment) {
    void* p = ::operator new(bytes, blockAlignment(bytes, alignment));
    if (bytes >= kHugePageBytes) adviseHugePages(p, bytes);
    return p;
}

// Unsized: clang does not declare sized deallocation unless -fsized-deallocation is given.
void freeHugePageBlock(void* p, std::size_t bytes, std::size_t alignment) noexcept {
    ::operator delete(p, blockAlignment(bytes, alignment));
}

void reserveHugePageHeap(std::size_t reserveBytes) {
#if defined(__GLIBC__)
    // glibc extends its heap with brk() by the request plus M_TOP_PAD. A fresh brk area is a
    // new mapping without the huge-page advice, so the whole reserve is taken in one growth
    // and advised once; a trim threshold above it keeps free() from giving it back.
    const int reserve = static_cast<int>(std::min<std::size_t>(reserveBytes, 1u << 30));
    if (::mallopt(M_TOP_PAD, reserve) == 0 || ::mallopt(M_TRIM_THRESHOLD, reserve * 2 - 1) == 0) return;
    void* const before = ::sbrk(0);
    // Blocks below the mmap threshold, taken until one no longer fits the heap's free top
    // and forces the growth (a few at most: the young heap's top is small).
    constexpr std::size_t kProbe = 96u << 10;
    void* probes[64] = {};
    void* after = before;
    for (std::size_t i = 0; i < std::size(probes) && after == before; ++i) {
        probes[i] = std::malloc(kProbe);
        after = ::sbrk(0);
    }
    for (void* probe : probes) std::free(probe);
    if (before == reinterpret_cast<void*>(-1) || after == reinterpret_cast<void*>(-1)) return;
    const auto begin = reinterpret_cast<const char*>(before);
    const auto end = reinterpret_cast<const char*>(after);
    if (end > begin) adviseHugePages(begin, static_cast<std::size_t>(end - begin));
    // Later growths (a world larger than the reserve) go back to glibc's default padding.
    ::mallopt(M_TOP_PAD, 128 << 10);
#else
    (void)reserveBytes;
#endif
}

}  // namespace bumpview::core
