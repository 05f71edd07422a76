#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "nodes/scene.h"
#include "renderer/offscreen_target.h"
#include "renderer/renderer.h"
#include "scene/world_view.h"

namespace bumpview::testing {

/// Makes the process-wide OSMesa context current and loads GL; false (with a gtest
/// failure) when that is impossible.
bool ensureGlContext();

/// A world read from a file or a string, with its diagnostics.
struct LoadedWorld {
    core::SourceManager sources;
    core::DiagnosticList diagnostics;
    std::unique_ptr<nodes::Scene> scene;
    scene::WorldView world;
    std::string messages() const;  ///< Every diagnostic, formatted, one a line.
};
std::unique_ptr<LoadedWorld> loadWorldFile(const std::string& path);
std::unique_ptr<LoadedWorld> loadWorldString(const std::string& text);

/// Renders the world's first frame from its initial camera into a fresh target.
struct RenderResult {
    std::vector<std::uint8_t> rgba8;  ///< Row 0 at the top (Rgba8 targets).
    std::vector<float> rgbaFloat;     ///< Row 0 at the top (Rgba32F targets).
    renderer::Statistics statistics;
    std::string glErrors;
};
RenderResult renderWorld(LoadedWorld& world, int width, int height,
                         renderer::BumpMethod method = renderer::BumpMethod::None, int frames = 1,
                         renderer::TargetFormat format = renderer::TargetFormat::Rgba8);
/// The same with every renderer option given.
RenderResult renderWorld(LoadedWorld& world, int width, int height, const renderer::RendererOptions& options,
                         int frames = 1, renderer::TargetFormat format = renderer::TargetFormat::Rgba8);

}  // namespace bumpview::testing
