#pragma once

// Splitting big work over the machine's cores, shared by the parser (big field values) and
// geometry (big meshes). Callers hand every part a disjoint range and keep each output's
// arithmetic in one thread, so results never depend on the number of threads.

#include <cstddef>
#include <functional>

namespace bumpview::core {

/// The hardware's threads, at least 1 and at most 8 (read once).
std::size_t hardwareThreads();

/// Calls body(part, begin, end) for `parts` contiguous ranges that cover [0, count)
/// in order, part 0 on the calling thread and the others on their own threads, and
/// returns when all are done. `parts` = 1 runs body(0, 0, count) here.
void parallelRanges(std::size_t count, std::size_t parts,
                    const std::function<void(std::size_t part, std::size_t begin, std::size_t end)>& body);

/// The range of part `part` of `parts` in [0, count), as parallelRanges cuts it.
inline std::size_t partBegin(std::size_t count, std::size_t parts, std::size_t part) { return count * part / parts; }

}  // namespace bumpview::core
