#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"

namespace bumpview::parser {

/// Limits that keep hostile input from exhausting the machine (spec/limits.md).
struct LoadOptions {
    bool loadInlines = true;
    std::uint32_t maxNestingDepth = 1000;            ///< Nested nodes/fields before a depth-limit error.
    std::uint32_t maxInlineDepth = 32;               ///< Nested Inline files.
    std::uint64_t maxProtoExpansionNodes = 4000000;  ///< Nodes created by PROTO expansion, per load.
    std::uint64_t maxDecompressedBytes = 2ull << 30; ///< gzip output limit (never above core::kMaxSourceBytes).
    std::uint32_t maxDecompressionRatio = 250;       ///< gzip output/input ratio limit (deflate reaches 1032:1 at most).
    /// Big numeric MF values (classic fields, X3D XML attributes) are parsed in pieces of at least
    /// this many bytes on several threads (spec/limits.md, "Big numeric values"): values under 2
    /// pieces stay serial.
    std::size_t parallelPieceBytes = std::size_t{512} << 10;
    /// A classic file whose statements take at least twice this many bytes is cut into up to
    /// parseThreadCount() parts of at least this size at likely top-level statement boundaries, and
    /// the parts after the first are read on their own threads (spec/limits.md, "Top-level
    /// statements in parallel"); a part that is not independent of what precedes it is read again
    /// serially, so the scene and the diagnostics are always the serial ones.
    std::size_t parallelPartBytes = std::size_t{4} << 20;
    /// Threads for those pieces and parts: 0 = the hardware's (at most 8), 1 = serial.
    std::uint32_t parseThreads = 0;
    /// parseThreads with 0 resolved to the hardware's count.
    std::size_t parseThreadCount() const;
};

/// Loads a world from a file: VRML 2.0, X3D classic or X3D XML, each possibly
/// gzip-compressed (detected by content). Inlines load relative to the file.
/// Never throws for bad input: problems go to `sink`, and the returned scene
/// holds whatever could be read (it is never null).
std::unique_ptr<nodes::Scene> loadFile(const std::string& path, core::SourceManager& sources,
                                       core::DiagnosticSink& sink, const LoadOptions& options = {});

/// Loads a world from memory; `displayPath` names it in diagnostics and is the
/// base for relative URLs.
std::unique_ptr<nodes::Scene> loadString(std::string_view bytes, const std::string& displayPath,
                                         core::SourceManager& sources, core::DiagnosticSink& sink,
                                         const LoadOptions& options = {});

}  // namespace bumpview::parser
