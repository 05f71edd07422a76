#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "core/huge_pages.h"

namespace bumpview::parser {

/// The bytes of a regular file, read-only. Files up to kMaxReadBytes are read into memory, so
/// the text is a snapshot that another program truncating or rewriting the file cannot change;
/// larger ones are mapped (the parser reads the page cache in place, and parsed pages stop being
/// resident). A mapped file truncated by another program while it is loaded raises SIGBUS on
/// the next read of the lost pages (spec/limits.md, "files read"). Internal to the parser module.
class MappedFile {
public:
    /// Files at most this large are read, not mapped.
    static constexpr std::size_t kMaxReadBytes = std::size_t{64} << 20;

    /// Opens `path`; nullptr when it is not a regular file (directories and FIFOs are refused)
    /// or cannot be opened, read or mapped. An empty file gives an empty text. With `threads` ≥ 2,
    /// a file of 16 MiB or more that is read has its second half read on another thread.
    static std::shared_ptr<MappedFile> open(const std::string& path, std::size_t threads = 1);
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

private:
    using Buffer = std::unique_ptr<char[], core::HugePageBlockDeleter>;
    MappedFile(const char* data, std::size_t size, Buffer owned)
        : data_{data}, size_{size}, owned_{std::move(owned)} {}
    const char* data_;
    std::size_t size_;
    Buffer owned_;  ///< The text, when read rather than mapped (in huge pages, core::allocateHugePageBlock).
};

}  // namespace bumpview::parser
