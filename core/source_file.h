#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace bumpview::core {

/// A position in a source file: a file id from SourceManager and a byte offset.
/// Line and column are derived only when a diagnostic is printed.
struct SourceLoc {
    std::uint32_t file = 0;    ///< 0 means "no file" (built-in or generated).
    std::uint32_t offset = 0;  ///< Byte offset into the file's text.
    bool valid() const { return file != 0; }
};

/// The longest text a SourceFile holds: every offset in it, and its end, fit SourceLoc::offset.
/// Loaders refuse longer files (spec/limits.md, "file size").
inline constexpr std::uint64_t kMaxSourceBytes = 0xffffffffu;

/// 1-based line and column; the column counts bytes, as compilers do.
struct LineColumn {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// The text of one loaded file (already decompressed) and its display path.
class SourceFile {
public:
    SourceFile(std::string path, std::string text);
    /// Text held elsewhere (e.g. a read-only file mapping); `storage` keeps it alive as long as this file.
    SourceFile(std::string path, std::string_view text, std::shared_ptr<const void> storage);
    SourceFile(const SourceFile&) = delete;
    SourceFile& operator=(const SourceFile&) = delete;
    const std::string& path() const { return path_; }
    std::string_view text() const { return view_; }
    /// Expects: offset <= text().size(). The line-start table is built on first use.
    LineColumn lineColumn(std::uint32_t offset) const;

private:
    std::string path_;
    std::string text_;
    std::string_view view_;
    std::shared_ptr<const void> storage_;
    mutable std::vector<std::uint32_t> lineStarts_;
};

/// Owns every SourceFile of a load; SourceLoc::file indexes into it.
class SourceManager {
public:
    SourceManager();
    /// Returns the new file's id (never 0). Expects: text no longer than kMaxSourceBytes.
    std::uint32_t add(std::string path, std::string text);
    /// Same, for text kept alive by `storage` (see SourceFile).
    std::uint32_t add(std::string path, std::string_view text, std::shared_ptr<const void> storage);
    /// Expects: id was returned by add().
    const SourceFile& file(std::uint32_t id) const;
    std::size_t size() const { return files_.size() - 1; }
    /// "path:line:column", or "<unknown>" for an invalid location.
    std::string describe(SourceLoc loc) const;

private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace bumpview::core
