#include "parser/mapped_file.h"

#include <cerrno>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/huge_pages.h"

namespace bumpview::parser {

namespace {

// Reads up to `size` bytes from `offset`; a file that shrank since fstat gives its shorter text.
// False on a read error.
bool readAll(int fd, char* data, std::size_t size, std::size_t offset, std::size_t& done) {
    done = 0;
    while (done < size) {
        const ssize_t n = ::pread(fd, data + done, size - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return false;
        if (n == 0) break;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

// readAll of the whole file, with `threads` ≥ 2 the second half of a big one on another thread:
// much of a read's time is the kernel clearing the fresh pages it copies into, which two cores
// share (bench/RESULTS.md, "Top-level parts on two threads").
bool readFile(int fd, char* data, std::size_t size, std::size_t threads, std::size_t& done) {
    constexpr std::size_t kHalfReadBytes = std::size_t{8} << 20;
    if (size < 2 * kHalfReadBytes || threads < 2) return readAll(fd, data, size, 0, done);
    const std::size_t half = size / 2 / core::kHugePageBytes * core::kHugePageBytes;
    std::size_t secondDone = 0;
    bool secondOk = false;
    std::thread second;
    try {
        second = std::thread{[&] { secondOk = readAll(fd, data + half, size - half, half, secondDone); }};
    } catch (const std::system_error&) {
        return readAll(fd, data, size, 0, done);  // no thread to be had: one read
    }
    const bool firstOk = readAll(fd, data, half, 0, done);
    second.join();
    if (!firstOk || !secondOk) return false;
    if (done == half) done += secondDone;  // else the file shrank below `half`: its shorter text
    return true;
}

}  // namespace

std::shared_ptr<MappedFile> MappedFile::open(const std::string& path, std::size_t threads, std::size_t maxReadBytes) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return nullptr;
    struct stat info{};
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
        ::close(fd);
        return nullptr;
    }
    const auto size = static_cast<std::size_t>(info.st_size);
    if (size == 0) {
        ::close(fd);
        return std::shared_ptr<MappedFile>{new MappedFile{nullptr, 0, Buffer{nullptr, core::HugePageBlockDeleter{0}}}};
    }
    if (size <= maxReadBytes) {
        // Huge pages: the read() of a 19 MB world otherwise faulted 4 700 fresh 4 KiB pages.
        const std::size_t bytes = core::hugePageRoundUp(size);
        Buffer owned{static_cast<char*>(core::allocateHugePageBlock(bytes)), core::HugePageBlockDeleter{bytes}};
        std::size_t done = 0;
        const bool ok = readFile(fd, owned.get(), size, threads, done);
        ::close(fd);
        if (!ok) return nullptr;
        const char* data = owned.get();
        return std::shared_ptr<MappedFile>{new MappedFile{data, done, std::move(owned)}};
    }
    void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data == MAP_FAILED) {
        ::close(fd);
        return nullptr;
    }
    ::madvise(data, size, MADV_SEQUENTIAL);
    return std::shared_ptr<MappedFile>{
        new MappedFile{static_cast<const char*>(data), size, Buffer{nullptr, core::HugePageBlockDeleter{0}}, fd}};
}

MappedFile::~MappedFile() {
    if (mapped()) ::munmap(const_cast<char*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
}

bool MappedFile::copy(std::size_t offset, std::size_t size, char* out) const {
    std::size_t done = 0;
    return fd_ >= 0 && offset <= size_ && size <= size_ - offset && readAll(fd_, out, size, offset, done) &&
           done == size;
}

void MappedFile::releaseBetween(std::size_t begin, std::size_t end) const {
    static const auto kPage = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    if (!mapped()) return;
    const std::size_t first = (begin + kPage - 1) / kPage * kPage;
    const std::size_t last = end >= size_ ? size_ : end / kPage * kPage;
    // A private, never-written file mapping: dropped pages are re-read from the file (madvise(2)).
    if (last > first) ::madvise(const_cast<char*>(data_) + first, last - first, MADV_DONTNEED);
}

}  // namespace bumpview::parser
