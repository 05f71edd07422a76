#include "core/parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace bumpview::core {

std::size_t hardwareThreads() {
    // glibc reads the count from sysfs on every call (three syscalls): ask once.
    static const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
    return threads;
}

void parallelRanges(std::size_t count, std::size_t parts,
                    const std::function<void(std::size_t part, std::size_t begin, std::size_t end)>& body) {
    if (parts <= 1) {
        body(0, 0, count);
        return;
    }
    std::vector<std::jthread> threads;
    threads.reserve(parts - 1);
    for (std::size_t part = 1; part < parts; ++part)
        threads.emplace_back(body, part, partBegin(count, parts, part), partBegin(count, parts, part + 1));
    body(0, 0, partBegin(count, parts, 1));
}

}  // namespace bumpview::core
