#include "core/source_file.h"

#include <algorithm>

#include "core/assert.h"

namespace bumpview::core {

SourceFile::SourceFile(std::string path, std::string text)
    : path_{std::move(path)}, text_{std::move(text)}, view_{text_} {
    BUMPVIEW_ASSERT(view_.size() <= kMaxSourceBytes, "core::SourceFile: text longer than kMaxSourceBytes");
}

SourceFile::SourceFile(std::string path, std::string_view text, std::shared_ptr<const void> storage)
    : path_{std::move(path)}, view_{text}, storage_{std::move(storage)} {
    BUMPVIEW_ASSERT(view_.size() <= kMaxSourceBytes, "core::SourceFile: text longer than kMaxSourceBytes");
}

LineColumn SourceFile::lineColumn(std::uint32_t offset) const {
    BUMPVIEW_ASSERT(offset <= view_.size(), "core::SourceFile::lineColumn(): offset past the end");
    if (lineStarts_.empty()) {
        lineStarts_.push_back(0);
        for (std::uint32_t i = 0; i < view_.size(); ++i)
            if (view_[i] == '\n') lineStarts_.push_back(i + 1);
    }
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const auto line = static_cast<std::uint32_t>(it - lineStarts_.begin());
    return {line, offset - lineStarts_[line - 1] + 1};
}

SourceManager::SourceManager() { files_.emplace_back(); }

std::uint32_t SourceManager::add(std::string path, std::string text) {
    files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
    return static_cast<std::uint32_t>(files_.size() - 1);
}

std::uint32_t SourceManager::add(std::string path, std::string_view text, std::shared_ptr<const void> storage) {
    files_.push_back(std::make_unique<SourceFile>(std::move(path), text, std::move(storage)));
    return static_cast<std::uint32_t>(files_.size() - 1);
}

const SourceFile& SourceManager::file(std::uint32_t id) const {
    BUMPVIEW_ASSERT(id != 0 && id < files_.size(), "core::SourceManager::file(): unknown file id");
    return *files_[id];
}

std::string SourceManager::describe(SourceLoc loc) const {
    if (!loc.valid() || loc.file >= files_.size()) return "<unknown>";
    const SourceFile& f = *files_[loc.file];
    const LineColumn lc = f.lineColumn(std::min<std::uint32_t>(loc.offset, static_cast<std::uint32_t>(f.text().size())));
    return f.path() + ":" + std::to_string(lc.line) + ":" + std::to_string(lc.column);
}

}  // namespace bumpview::core
