#include "gl_test_context.h"

#include <gtest/gtest.h>

#include "parser/load.h"
#include "platform/osmesa_context.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"

namespace bumpview::testing {

bool ensureGlContext() {
    // One context for the whole test process, deliberately never destroyed: destroying it from
    // an exit handler runs after Mesa 22.3's own teardown and crashes in OSMesaDestroyContext
    // (seen in RendererStatistics.LaterFramesUploadNoBuffers).
    static platform::OsMesaContext* context = nullptr;
    static bool ready = false;
    static std::string error;
    if (context == nullptr && error.empty()) {
        context = platform::OsMesaContext::create(16, 16, error).release();
        renderer::GlInfo info;
        if (context && context->makeCurrent() && renderer::loadGl(&platform::OsMesaContext::procAddress, info, error))
            ready = true;
        else if (error.empty())
            error = "cannot make the OSMesa context current";
    }
    EXPECT_TRUE(ready) << error;
    return ready;
}

std::string LoadedWorld::messages() const {
    std::string out;
    for (const core::Diagnostic& d : diagnostics.all()) out += core::formatDiagnostic(d, sources) + "\n";
    return out;
}

std::unique_ptr<LoadedWorld> loadWorldFile(const std::string& path) {
    auto loaded = std::make_unique<LoadedWorld>();
    loaded->scene = parser::loadFile(path, loaded->sources, loaded->diagnostics);
    loaded->world = scene::buildWorldView(*loaded->scene, loaded->diagnostics);
    return loaded;
}

std::unique_ptr<LoadedWorld> loadWorldString(const std::string& text) {
    auto loaded = std::make_unique<LoadedWorld>();
    loaded->scene = parser::loadString(text, "<in>", loaded->sources, loaded->diagnostics);
    loaded->world = scene::buildWorldView(*loaded->scene, loaded->diagnostics);
    return loaded;
}

RenderResult renderWorld(LoadedWorld& world, int width, int height, renderer::BumpMethod method, int frames,
                         renderer::TargetFormat format) {
    renderer::RendererOptions options;
    options.method = method;
    return renderWorld(world, width, height, options, frames, format);
}

RenderResult renderWorld(LoadedWorld& world, int width, int height, const renderer::RendererOptions& options,
                         int frames, renderer::TargetFormat format) {
    RenderResult result;
    renderer::Renderer renderer(world.diagnostics, options);
    renderer.setWorld(world.world, world.sources);
    renderer::OffscreenTarget target(width, height, format);
    const int viewpoint = world.world.viewpoints.empty() ? -1 : 0;
    const renderer::Camera camera = renderer::initialCamera(world.world, viewpoint, width, height);
    for (int frame = 0; frame < frames; ++frame) {
        target.bind();
        renderer.drawFrame(camera);
    }
    if (format == renderer::TargetFormat::Rgba8) result.rgba8 = target.readRgba8();
    else result.rgbaFloat = target.readRgbaFloat();
    result.statistics = renderer.statistics();
    result.glErrors = renderer::takeGlErrors();
    return result;
}

}  // namespace bumpview::testing
