#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"
#include "parser/load.h"
#include "parser/mapped_file.h"

namespace bumpview::parser {

/// An Inline node whose file is read once the file holding it has been parsed.
struct PendingInline {
    nodes::Node* node = nullptr;
    nodes::Scene* owner = nullptr;          ///< Owns the child scene.
    std::vector<std::string> chain;         ///< Files of the Inline chain that led here (cycle check).
};

/// State shared by every file of one load (the top file, its Inlines and EXTERNPROTO files).
/// Internal to the parser module.
struct LoadContext {
    core::SourceManager& sources;
    core::DiagnosticSink& sink;
    const LoadOptions& options;
    std::vector<PendingInline> pendingInlines;
    std::unordered_map<std::string, nodes::Scene*> inlineCache;  ///< Canonical path -> loaded scene.
    /// Canonical path -> PROTOs declared at the top of that file (owned by the first EXTERNPROTO that read it).
    std::unordered_map<std::string, std::vector<const nodes::ProtoDeclaration*>> libraryCache;
    std::vector<std::string> libraryStack;  ///< EXTERNPROTO files being read (cycle check).
    std::uint64_t expandedNodes = 0;
    bool expansionLimitReported = false;
    /// Source id -> the mapping its text lies in (plain files read from disk; not gzip or strings).
    std::unordered_map<std::uint32_t, const MappedFile*> mappings;
};

/// Parses the text of source `fileId` into `scene` with the front end its content calls for
/// (classic or XML); the caller has already checked the header. In library mode the file's
/// roots are dropped and its top-level PROTOs go to `library` (for EXTERNPROTO).
/// `baseDepth` is the nesting depth of the request, counted against maxNestingDepth.
void parseSourceInto(LoadContext& context, std::uint32_t fileId, nodes::Scene& scene,
                     std::vector<std::unique_ptr<nodes::ProtoDeclaration>>* library, std::uint32_t baseDepth,
                     const std::vector<std::string>& inlineChain);

/// Reads the PROTOs of an EXTERNPROTO's file (resolved, cached, cycle-checked). Returns nullptr
/// (after a warning at `loc`) when the file cannot be used. `owner` receives the declarations the
/// first time the file is read.
const std::vector<const nodes::ProtoDeclaration*>* loadLibrary(
    LoadContext& context, const std::string& path, nodes::Scene& scene,
    std::vector<std::unique_ptr<nodes::ProtoDeclaration>>& owner, core::SourceLoc loc, std::uint32_t baseDepth,
    const std::vector<std::string>& inlineChain);

/// Resolves a URL found in `fromFile` to a local path, or "" for network and urn: URLs.
std::string resolveLocalUrl(const std::string& fromFile, const std::string& url);
/// True for URLs with a network scheme (http:, https:, ftp:).
bool isNetworkUrl(const std::string& url);

}  // namespace bumpview::parser
