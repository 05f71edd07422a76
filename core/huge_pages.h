#pragma once

#include <cstddef>

namespace bumpview::core {

/// Asks the kernel to back the whole 2 MiB pages inside a big block that is about to be
/// filled (a parsed MF array, a block of nodes) with transparent huge pages: one page fault
/// per 2 MiB instead of one per 4 KiB, which took a third off the 1001x1001 mesh's load time
/// (bench/RESULTS.md). Only advice: ignored where huge pages are off or unsupported.
void adviseHugePages(const void* data, std::size_t bytes);

}  // namespace bumpview::core
