#pragma once

// Internal: splitting big loops over the machine's cores, and big arrays that
// are written once. Results never depend on the number of threads: every
// helper hands out disjoint ranges, and callers keep each output element's
// arithmetic in one thread, in the serial order.

#include <cstddef>
#include <functional>
#include <vector>

#include "core/huge_pages.h"

namespace bumpview::geometry::detail {

/// Below this many items per thread a loop runs on the calling thread alone.
inline constexpr std::size_t kMinItemsPerThread = std::size_t{1} << 16;

/// How many parts `parallelRanges` cuts `count` items into: up to the thread limit,
/// so that each part has at least kMinItemsPerThread.
std::size_t partCount(std::size_t count);

/// The most threads a loop uses: `limit`, or the hardware's threads (at most 8) when
/// 0 (the default). Tests set it to compare thread counts; results never depend on it.
void setThreadLimit(std::size_t limit);

/// Calls body(part, begin, end) for `parts` contiguous ranges that cover [0, count)
/// in order, part 0 on the calling thread and the others on their own threads, and
/// returns when all are done. `parts` = 1 runs body(0, 0, count) here.
void parallelRanges(std::size_t count, std::size_t parts,
                    const std::function<void(std::size_t part, std::size_t begin, std::size_t end)>& body);

/// The range of part `part` of `parts` in [0, count), as parallelRanges cuts it.
inline std::size_t partBegin(std::size_t count, std::size_t parts, std::size_t part) { return count * part / parts; }

/// Sizes `values` to `count` elements for a loop that overwrites them all: a big
/// array is first asked for huge pages, so filling it faults once per 2 MiB instead
/// of once per 4 KiB (the page faults of fresh arrays were a third of the time,
/// bench/RESULTS.md "Geometry").
template <class T>
void resizeForWriting(std::vector<T>& values, std::size_t count) {
    values.clear();
    values.reserve(count);
    core::adviseHugePages(values.data(), count * sizeof(T));
    values.resize(count);
}

}  // namespace bumpview::geometry::detail
