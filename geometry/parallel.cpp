#include "geometry/parallel.h"

#include <algorithm>
#include <atomic>

namespace bumpview::geometry::detail {

namespace {
std::atomic<std::size_t> threadLimit{0};
}  // namespace

void setThreadLimit(std::size_t limit) { threadLimit = limit; }

std::size_t partCount(std::size_t count) {
    const std::size_t wanted = count / kMinItemsPerThread;
    // Small meshes (most of a large world) take one part without asking for the core count.
    if (wanted <= 1) return 1;
    const std::size_t limit = threadLimit;
    return std::clamp<std::size_t>(wanted, 1, limit > 0 ? limit : core::hardwareThreads());
}

}  // namespace bumpview::geometry::detail
