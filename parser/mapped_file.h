#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "core/huge_pages.h"

namespace bumpview::parser {

/// The bytes of a regular file, read-only. Files up to kMaxReadBytes are read into memory, so
/// the text is a snapshot that another program truncating or rewriting the file cannot change;
/// larger ones are mapped (the parser reads the page cache in place, except for big numeric
/// fields, which it copies out with copy(); parsed pages stop being resident). A mapped file
/// truncated by another program while it is loaded raises SIGBUS on the next read of the lost
/// pages (spec/limits.md, "files read"). Internal to the parser module.
class MappedFile {
public:
    /// Files at most this large are read, not mapped.
    static constexpr std::size_t kMaxReadBytes = std::size_t{64} << 20;

    /// Opens `path`; nullptr when it is not a regular file (directories and FIFOs are refused)
    /// or cannot be opened, read or mapped. An empty file gives an empty text. With `threads` ≥ 2,
    /// a file of 16 MiB or more that is read has its second half read on another thread. Files
    /// larger than `maxReadBytes` are mapped (the tests map small ones).
    static std::shared_ptr<MappedFile> open(const std::string& path, std::size_t threads = 1,
                                            std::size_t maxReadBytes = kMaxReadBytes);
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    std::string_view text() const { return {data_, size_}; }
    /// Whether the text is a mapping of the file (larger than kMaxReadBytes) rather than a copy.
    bool mapped() const { return owned_ == nullptr && data_ != nullptr; }
    /// Drops this process's resident pages of a mapping that lie wholly before `offset`, so a
    /// parsed file stops counting against memory; reading them again faults them back in from
    /// the file. Nothing happens for a file that was read.
    void releaseBefore(std::size_t offset) const { releaseBetween(0, offset); }
    /// Same for the pages that lie wholly inside [begin, end); safe to call from several threads.
    void releaseBetween(std::size_t begin, std::size_t end) const;
    /// Copies the `size` bytes of a mapping's text from `offset` into `out` with pread, without
    /// touching the mapping: on this VM the first read of each mapped 4 KiB page costs about 2 us,
    /// so reading a 97 MB mapping once takes 40 ms on two threads and copying it into reused
    /// buffers 13 ms (bench/RESULTS.md). Safe to call from several threads. False when the file
    /// is not mapped, no longer holds those bytes (another program shrank it) or a read fails.
    bool copy(std::size_t offset, std::size_t size, char* out) const;

private:
    using Buffer = std::unique_ptr<char[], core::HugePageBlockDeleter>;
    MappedFile(const char* data, std::size_t size, Buffer owned, int fd = -1)
        : data_{data}, size_{size}, owned_{std::move(owned)}, fd_{fd} {}
    const char* data_;
    std::size_t size_;
    Buffer owned_;  ///< The text, when read rather than mapped (in huge pages, core::allocateHugePageBlock).
    int fd_;        ///< The mapped file, open for copy(); -1 when read.
};

}  // namespace bumpview::parser
