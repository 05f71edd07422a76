#include "renderer/offscreen_render.h"

#include <algorithm>
#include <chrono>
#include <ctime>

#include "core/assert.h"
#include "core/diagnostics.h"
#include "internal/gl.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_target.h"

namespace bumpview::renderer {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// CPU time of the process so far (all threads: std::clock is CLOCK_PROCESS_CPUTIME_ID in glibc), ms.
double processCpuMilliseconds() { return static_cast<double>(std::clock()) * 1000.0 / CLOCKS_PER_SEC; }

double median(std::vector<double> values) {
    BUMPVIEW_ASSERT(!values.empty(), "renderer::OffscreenRender: median of no frames");
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

}  // namespace

double OffscreenRender::medianFrameMilliseconds() const { return median(frameMilliseconds); }

double OffscreenRender::medianFrameCpuMilliseconds() const { return median(frameCpuMilliseconds); }

OffscreenRender renderWorldOffscreen(const scene::WorldView& world, const core::SourceManager& sources,
                                     const Camera& camera, const RendererOptions& options, int frames,
                                     core::DiagnosticSink& sink) {
    BUMPVIEW_ASSERT(frames >= 1, "renderer::renderWorldOffscreen(): expected at least one frame");
    BUMPVIEW_ASSERT(camera.width > 0 && camera.height > 0, "renderer::renderWorldOffscreen(): empty camera size");
    OffscreenRender result;
    {
        // The renderer and the target hold GL objects: both go before the errors are collected.
        Renderer renderer(sink, options);
        const auto prepareStart = Clock::now();
        renderer.setWorld(world, sources);
        result.prepareMilliseconds = millisecondsSince(prepareStart);
        OffscreenTarget target(camera.width, camera.height);
        for (int frame = 0; frame < frames; ++frame) {
            target.bind();
            const double cpuStart = processCpuMilliseconds();
            const auto frameStart = Clock::now();
            renderer.drawFrame(camera);
            finishGl();
            result.frameMilliseconds.push_back(millisecondsSince(frameStart));
            result.frameCpuMilliseconds.push_back(processCpuMilliseconds() - cpuStart);
            if (frame > 0)
                result.maxBufferUploadsAfterFirstFrame =
                    std::max(result.maxBufferUploadsAfterFirstFrame, renderer.statistics().bufferUploadsLastFrame);
        }
        result.rgba = target.readRgba8();
        result.statistics = renderer.statistics();
        result.methodUsed = renderer.method();
        result.autoChoices = renderer.autoChoicesLastFrame();
    }
    const std::string glErrors = takeGlErrors();
    if (!glErrors.empty()) sink.error({}, "OpenGL reported errors while rendering: " + glErrors);
    return result;
}

}  // namespace bumpview::renderer
