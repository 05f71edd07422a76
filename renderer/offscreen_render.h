#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/fwd.h"
#include "renderer/auto_method.h"
#include "renderer/camera.h"
#include "renderer/renderer.h"
#include "renderer/statistics.h"
#include "scene/world_view.h"

namespace bumpview::renderer {

/// What renderWorldOffscreen() did: the last frame's pixels, the renderer's statistics and timings.
struct OffscreenRender {
    /// RGBA, 8 bits per channel, camera.width x camera.height, row 0 at the TOP (ready for a PNG).
    std::vector<std::uint8_t> rgba;
    Statistics statistics;
    BumpMethod methodUsed = BumpMethod::None;
    /// With RendererOptions::autoMaxError: each bump-mapped shape's choice in the last frame.
    std::vector<AutoShapeChoice> autoChoices;
    double prepareMilliseconds = 0.0;       ///< Renderer::setWorld: meshes, uploads, programs.
    std::vector<double> frameMilliseconds;  ///< Per frame: drawFrame + glFinish, in drawing order.
    /// Per frame, same span: CPU time of the whole process (every thread, llvmpipe's included), ms.
    std::vector<double> frameCpuMilliseconds;
    /// Largest Statistics::bufferUploadsLastFrame over the frames after the first (0 with one frame).
    std::size_t maxBufferUploadsAfterFirstFrame = 0;
    /// The median of frameMilliseconds. Expects: at least one frame was drawn.
    double medianFrameMilliseconds() const;
    /// The median of frameCpuMilliseconds. Expects: at least one frame was drawn.
    double medianFrameCpuMilliseconds() const;
};

/// Prepares `world` with a new Renderer, draws `frames` frames with `camera` into an offscreen
/// RGBA8 target of the camera's size and reads the last one back. Preparation problems (missing
/// textures, shader errors) and OpenGL errors go to `sink`. The one render sequence shared by
/// `bumpview render` and the conformance runner.
/// Expects: a current context after loadGl() succeeded, frames >= 1, a camera size > 0.
OffscreenRender renderWorldOffscreen(const scene::WorldView& world, const core::SourceManager& sources,
                                     const Camera& camera, const RendererOptions& options, int frames,
                                     core::DiagnosticSink& sink);

}  // namespace bumpview::renderer
