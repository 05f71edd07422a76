#pragma once

#include <cstddef>

namespace bumpview::core {

/// Asks the kernel to back the whole 2 MiB pages inside a big block that is about to be
/// filled (a parsed MF array, a block of nodes) with transparent huge pages: one page fault
/// per 2 MiB instead of one per 4 KiB, which took a third off the 1001x1001 mesh's load time
/// (bench/RESULTS.md). Only advice: ignored where huge pages are off or unsupported.
void adviseHugePages(const void* data, std::size_t bytes);

/// Grows the main malloc heap by `reserveBytes` at once and advises huge pages for it, so the
/// small allocations made afterwards by this thread (ours and the GL driver's: llvmpipe's
/// buffer objects, vertex arrays and per-frame bin memory) fault 2 MiB at a time and are
/// kept rather than trimmed and faulted in again. Call once, early in main(), before the
/// heap holds much. Process-wide (glibc's heap): for applications, never for libraries.
/// Only advice: without glibc or huge pages it leaves malloc as it is.
void reserveHugePageHeap(std::size_t reserveBytes);

}  // namespace bumpview::core
