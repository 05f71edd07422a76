#pragma once

#include <cstddef>

namespace bumpview::core {

/// Asks the kernel to back the whole 2 MiB pages inside a big block that is about to be
/// filled (a parsed MF array, a block of nodes) with transparent huge pages: one page fault
/// per 2 MiB instead of one per 4 KiB, which took a third off the 1001x1001 mesh's load time
/// (bench/RESULTS.md). Only advice: ignored where huge pages are off or unsupported.
void adviseHugePages(const void* data, std::size_t bytes);

/// Faults in the pages of a fresh block that is about to be filled, [data, data + bytes), on
/// up to `threads` threads (madvise MADV_POPULATE_WRITE, one huge page per thread at least).
/// On this project's VMs the first write to a fresh page is the dearest part of filling a big
/// array (the kernel clears it, and the hypervisor backs it), and a zero-filling resize() does
/// it on one thread: two threads took 12 % off the mesh's load (bench/RESULTS.md, "Fresh pages
/// of big values"). Blocks under one huge page, and kernels without the call (before Linux
/// 5.14), are left to fault when written. The contents are unchanged (a fresh block reads as
/// zeros either way).
void populateForWriting(void* data, std::size_t bytes, std::size_t threads);

/// The size of a transparent huge page on x86-64 and AArch64 with 4 KiB base pages.
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// `bytes` rounded up to whole huge pages when it is at least half a huge page (at most a
/// quarter of the result is then slack), else unchanged.
constexpr std::size_t hugePageRoundUp(std::size_t bytes) {
    return bytes < kHugePageBytes / 2 ? bytes : (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

/// Memory for a block that is about to be filled: blocks of at least one huge page are aligned
/// to one and advised as above, so with a size from hugePageRoundUp() every page of the block
/// is a huge page (an unaligned block faults its partial 2 MiB ends in 4 KiB pages). Smaller
/// blocks are plain aligned operator new. Throws std::bad_alloc like operator new. Free with
/// freeHugePageBlock(), passing the same size and alignment.
void* allocateHugePageBlock(std::size_t bytes, std::size_t alignment = __STDCPP_DEFAULT_NEW_ALIGNMENT__);
void freeHugePageBlock(void* p, std::size_t bytes, std::size_t alignment = __STDCPP_DEFAULT_NEW_ALIGNMENT__) noexcept;

/// Frees a block from allocateHugePageBlock() of `bytes` (default alignment): the deleter of a
/// std::unique_ptr that owns one.
struct HugePageBlockDeleter {
    std::size_t bytes = 0;
    void operator()(void* p) const noexcept { freeHugePageBlock(p, bytes); }
};

/// Grows the main malloc heap by `reserveBytes` at once and advises huge pages for it, so the
/// small allocations made afterwards by this thread (ours and the GL driver's: llvmpipe's
/// buffer objects, vertex arrays and per-frame bin memory) fault 2 MiB at a time and are
/// kept rather than trimmed and faulted in again. Call once, early in main(), before the
/// heap holds much. Process-wide (glibc's heap): for applications, never for libraries.
/// Only advice: without glibc or huge pages it leaves malloc as it is.
void reserveHugePageHeap(std::size_t reserveBytes);

}  // namespace bumpview::core
