#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstring>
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

const char* parallelFind(std::string_view text, char c, std::size_t parts) {
    const std::size_t chunks = (text.size() + kFindChunkBytes - 1) / kFindChunkBytes;
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    // Every chunk before the first hit is searched: a thread skips only chunks after a known hit,
    // and the known hit only moves forward in the text.
    std::atomic<std::size_t> firstHit{kNone};
    std::vector<const char*> hits(parts, nullptr);
    parallelRanges(parts, parts, [&](std::size_t part, std::size_t, std::size_t) {
        for (std::size_t chunk = part; chunk < chunks && chunk < firstHit.load(std::memory_order_relaxed);
             chunk += parts) {
            const std::size_t begin = chunk * kFindChunkBytes;
            const std::size_t length = std::min(kFindChunkBytes, text.size() - begin);
            if (const void* hit = std::memchr(text.data() + begin, c, length); hit != nullptr) {
                hits[part] = static_cast<const char*>(hit);
                std::size_t known = firstHit.load(std::memory_order_relaxed);
                while (chunk < known && !firstHit.compare_exchange_weak(known, chunk, std::memory_order_relaxed)) {
                }
                return;
            }
        }
    });
    const std::size_t chunk = firstHit.load();
    return chunk == kNone ? nullptr : hits[chunk % parts];
}

}  // namespace bumpview::core
