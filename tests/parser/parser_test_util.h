#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <zlib.h>

#include "core/diagnostics.h"
#include "nodes/scene.h"
#include "parser/load.h"

namespace bumpview::parser::test {

/// A load from memory with its sources and diagnostics kept together.
struct Loaded {
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    std::unique_ptr<nodes::Scene> scene;

    /// Every diagnostic, formatted, one per line.
    std::string text() const {
        std::string all;
        for (const core::Diagnostic& d : diagnostics.all()) {
            if (!all.empty()) all += '\n';
            all += core::formatDiagnostic(d, sources);
        }
        return all;
    }
};

/// `text` compressed as a gzip member (best compression).
inline std::string gzipped(std::string_view text) {
    z_stream stream{};
    deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
    std::string out(deflateBound(&stream, static_cast<uLong>(text.size())) + 32, '\0');
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    stream.avail_in = static_cast<uInt>(text.size());
    stream.next_out = reinterpret_cast<Bytef*>(out.data());
    stream.avail_out = static_cast<uInt>(out.size());
    deflate(&stream, Z_FINISH);
    out.resize(stream.total_out);
    deflateEnd(&stream);
    return out;
}

inline std::unique_ptr<Loaded> loadText(std::string_view text, const LoadOptions& options = {}) {
    auto loaded = std::make_unique<Loaded>();
    loaded->scene = loadString(text, "<in>", loaded->sources, loaded->diagnostics, options);
    return loaded;
}

inline std::unique_ptr<Loaded> loadPath(const std::string& path, const LoadOptions& options = {}) {
    auto loaded = std::make_unique<Loaded>();
    loaded->scene = loadFile(path, loaded->sources, loaded->diagnostics, options);
    return loaded;
}

}  // namespace bumpview::parser::test
