#pragma once

// Shared by the bake tests: load a world twice, bake one copy, write it as X3D
// classic and read it back, so baked and original can be compared shape by shape.

#include <memory>
#include <string>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"
#include "renderer/bake.h"
#include "scene/world_view.h"

namespace bumpview::testing {

struct BakedWorld {
    core::SourceManager sources;
    core::DiagnosticList originalDiagnostics;
    core::DiagnosticList bakeDiagnostics;      ///< Loading the copy that is baked, and baking it.
    core::DiagnosticList reloadDiagnostics;    ///< Reading the written text back.
    std::unique_ptr<nodes::Scene> original;
    std::unique_ptr<nodes::Scene> reloaded;
    renderer::BakeStatistics statistics;
    std::string text;                          ///< The baked world as written.
};

/// `text` (or, when empty, the file at `path`) loaded as the original, then baked with
/// `method`, written and reloaded; relative URLs of the reloaded world resolve against `path`.
std::unique_ptr<BakedWorld> bakeWorld(const std::string& path, const std::string& text, renderer::BumpMethod method);

}  // namespace bumpview::testing
