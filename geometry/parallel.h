#pragma once

// Internal: how geometry splits big loops over the machine's cores (core/parallel.h runs
// them), and big arrays that are written once.

#include <cstddef>
#include <vector>

#include "core/huge_pages.h"
#include "core/parallel.h"

namespace bumpview::geometry::detail {

/// Below this many items per thread a loop runs on the calling thread alone.
inline constexpr std::size_t kMinItemsPerThread = std::size_t{1} << 16;

/// How many parts `parallelRanges` cuts `count` items into: up to the thread limit,
/// so that each part has at least kMinItemsPerThread.
std::size_t partCount(std::size_t count);

/// The most threads a loop uses: `limit`, or the hardware's threads (at most 8) when
/// 0 (the default). Tests set it to compare thread counts; results never depend on it.
void setThreadLimit(std::size_t limit);

using core::parallelRanges;
using core::partBegin;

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
