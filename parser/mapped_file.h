#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace bumpview::parser {

/// A regular file mapped read-only into memory: the parser reads the page cache directly
/// instead of zero-filling and copying the file into a buffer. Internal to the parser module.
class MappedFile {
public:
    /// Maps `path`; nullptr when it is not a regular file (directories and FIFOs are refused)
    /// or cannot be opened or mapped. An empty file gives an empty text.
    static std::shared_ptr<MappedFile> open(const std::string& path);
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    std::string_view text() const { return {data_, size_}; }
    /// Drops this process's resident pages that lie wholly before `offset`, so a parsed file
    /// stops counting against memory; reading them again faults them back in from the file.
    void releaseBefore(std::size_t offset) const;

private:
    MappedFile(const char* data, std::size_t size) : data_{data}, size_{size} {}
    const char* data_;
    std::size_t size_;
};

}  // namespace bumpview::parser
