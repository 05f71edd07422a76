#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_support.h"
#include "core/diagnostics.h"
#include "imaging/image_io.h"
#include "imaging/text_panel.h"
#include "parser/load.h"
#include "platform/glfw_window.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/navigation.h"
#include "renderer/offscreen_target.h"
#include "renderer/overlay.h"
#include "renderer/renderer.h"
#include "renderer/technique.h"
#include "scene/world_view.h"

namespace bumpview {
namespace {

using Clock = std::chrono::steady_clock;

bool savePixels(const std::vector<std::uint8_t>& pixels, int width, int height, const std::string& path,
                core::DiagnosticList& diagnostics) {
    return imaging::savePng(imaging::imageFromRgba8(pixels, width, height, 3), path, diagnostics);
}

constexpr const char* kHelp =
    "keys: Esc/Q quit, N Examine/Walk, R reset view, V/Shift+V next/previous viewpoint, M/Shift+M next/previous "
    "method, I/J/K/L rotate the light, arrows or W/A/S/D move, O overlay on/off, P or F12 screenshot (of what the "
    "window shows); mouse: left drag orbit/turn, "
    "right drag pan, wheel zoom";

}  // namespace

void addViewCommand(CLI::App& app) {
    struct Options {
        std::string world;
        std::string size = "1024x768";
        std::string viewpoint;
        std::string method = "none";
        double maxError = 1.0;
        int frames = 0;
        std::string screenshot;
        bool flipGreen = false;
        std::string shadow = "horizon";
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("view", std::string("Show a world in a window (GLFW). ") + kHelp);
    command->add_option("WORLD", options->world, "world file")->required()->check(CLI::ExistingFile);
    command->add_option("--size", options->size, "window size WxH")->capture_default_str();
    command->add_option("--viewpoint", options->viewpoint, "start viewpoint: 0-based index, description or DEF name");
    command->add_option("--method", options->method, "bump-mapping technique, or auto (M cycles)")
        ->capture_default_str();
    command->add_option("--max-error", options->maxError,
                        "with --method auto: largest uv error (texels, 95th percentile) of the measured table")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_option("--frames", options->frames, "close after this many frames (0: run until closed)")
        ->check(CLI::Range(0, 100000000));
    command->add_flag("--flip-green", options->flipGreen,
                      "read normal maps as DirectX-style (green = down): negate n.y (spec/extension.md)");
    addShadowOption(*command, options->shadow);
    command->add_option("--screenshot", options->screenshot, "write the last frame to this PNG when closing");
    command->callback([options] {
        int width = 0, height = 0;
        parseSizeOption(options->size, width, height);
        const bool automatic = options->method == "auto";
        const renderer::BumpMethod requested =
            automatic ? renderer::BumpMethod::Normal : parseMethodOption(options->method, true);
        const renderer::ShadowMethod shadow = parseShadowOption(options->shadow);
        std::vector<renderer::BumpMethod> methods;
        for (renderer::BumpMethod m : renderer::allBumpMethods())
            if (renderer::isImplemented(m)) methods.push_back(m);

        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        progress("view", "loading " + options->world);
        std::unique_ptr<nodes::Scene> scene = parser::loadFile(options->world, sources, diagnostics);
        const scene::WorldView world = scene::buildWorldView(*scene, diagnostics);
        flushDiagnostics("view", diagnostics, sources);
        int viewpointIndex = world.viewpoints.empty() ? -1 : 0;
        if (!options->viewpoint.empty()) {
            viewpointIndex = renderer::findViewpoint(world, options->viewpoint);
            if (viewpointIndex < 0)
                throw CLI::ValidationError("--viewpoint", "no viewpoint '" + options->viewpoint + "' in the world");
        }

        std::string error;
        auto window = platform::GlfwWindow::create(width, height, "bumpview — " + options->world, error);
        if (!window) {
            std::cerr << "bumpview view: error: " << error << '\n';
            throw CLI::RuntimeError(1);
        }
        renderer::GlInfo info;
        if (!renderer::loadGl(&platform::GlfwWindow::procAddress, info, error)) {
            std::cerr << "bumpview view: error: " << error << '\n';
            throw CLI::RuntimeError(1);
        }
        bool failed = false;
        {
            renderer::RendererOptions rendererOptions;
            rendererOptions.method = requested;
            rendererOptions.flipGreen = options->flipGreen;
            rendererOptions.technique.shadowMethod = shadow;
            // Auto: the renderer picks per shape and frame from the view (spec/tradeoff.md "Auto"); M leaves it.
            if (automatic) rendererOptions.autoMaxError = options->maxError;
            renderer::Renderer renderer(diagnostics, rendererOptions);
            progress("view", "preparing " + std::to_string(world.shapes.size()) + " shapes");
            renderer.setWorld(world, sources);
            flushDiagnostics("view", diagnostics, sources);

            const glm::vec3 center = world.bounds.empty() ? glm::vec3(0.0f) : (world.bounds.min + world.bounds.max) * 0.5f;
            const float size = world.bounds.empty() ? 1.0f : glm::length(world.bounds.max - world.bounds.min);
            auto startCamera = [&](int index, int w, int h) {
                renderer::Camera camera = renderer::initialCamera(world, index, w, h);
                glm::vec3 orbit = center;
                if (index >= 0) orbit = world.viewpoints[static_cast<std::size_t>(index)].centerOfRotation;
                if (index >= 0 && orbit == glm::vec3(0.0f) && !world.bounds.empty()) orbit = center;
                return std::make_pair(camera, orbit);
            };
            int fbWidth = window->framebufferWidth(), fbHeight = window->framebufferHeight();
            auto [camera, orbit] = startCamera(viewpointIndex, fbWidth, fbHeight);
            const bool walk = !world.navigation.types.empty() && world.navigation.types.front() == "WALK";
            renderer::Navigator navigator(camera, orbit, size,
                                          walk ? renderer::Navigator::Mode::Walk : renderer::Navigator::Mode::Examine);
            glm::quat lightRotation(1.0f, 0.0f, 0.0f, 0.0f);
            int methodIndex = static_cast<int>(std::find(methods.begin(), methods.end(), requested) - methods.begin());
            bool leftDown = false, rightDown = false;
            double lastX = 0.0, lastY = 0.0;
            int screenshotCount = 0;
            int frame = 0;
            // The overlay's frame time is the mean over about half a second, so it can be read.
            renderer::Overlay overlay(diagnostics);
            bool showOverlay = true;
            bool overlayFontFailed = false;
            double frameMsSum = 0.0;
            int framesSummed = 0;
            auto overlayDue = Clock::now();
            auto screenshot = [&](const std::string& path) {
                renderer::bindDefaultFramebuffer();
                const std::vector<std::uint8_t> pixels = renderer::readFramebufferRgba8(fbWidth, fbHeight);
                if (savePixels(pixels, fbWidth, fbHeight, path, diagnostics)) std::cerr << "bumpview view: wrote " << path << '\n';
                flushDiagnostics("view", diagnostics, sources);
            };
            while (!window->shouldClose()) {
                for (const platform::WindowEvent& event : window->pollEvents()) {
                    using Kind = platform::WindowEvent::Kind;
                    namespace keys = platform::keys;
                    if (event.kind == Kind::Resize) {
                        fbWidth = std::max(1, static_cast<int>(event.x));
                        fbHeight = std::max(1, static_cast<int>(event.y));
                    } else if (event.kind == Kind::MouseButton) {
                        if (event.button == 0) leftDown = event.pressed;
                        if (event.button == 1) rightDown = event.pressed;
                        lastX = event.x;
                        lastY = event.y;
                    } else if (event.kind == Kind::CursorMove) {
                        const float dx = static_cast<float>(event.x - lastX), dy = static_cast<float>(event.y - lastY);
                        if (leftDown) navigator.drag(dx, dy);
                        else if (rightDown) navigator.pan(dx, dy);
                        lastX = event.x;
                        lastY = event.y;
                    } else if (event.kind == Kind::Scroll) {
                        navigator.zoom(static_cast<float>(event.y));
                    } else if (event.kind == Kind::Key && event.pressed) {
                        const bool shift = (event.modifiers & keys::kShiftModifier) != 0;
                        switch (event.key) {
                            case keys::kEscape:
                            case 'Q': window->requestClose(); break;
                            case 'N':
                                navigator.setMode(navigator.mode() == renderer::Navigator::Mode::Examine
                                                      ? renderer::Navigator::Mode::Walk
                                                      : renderer::Navigator::Mode::Examine);
                                break;
                            case 'R': navigator.reset(); break;
                            case 'V':
                                if (!world.viewpoints.empty()) {
                                    const int count = static_cast<int>(world.viewpoints.size());
                                    viewpointIndex = ((viewpointIndex + (shift ? -1 : 1)) % count + count) % count;
                                    auto [c, o] = startCamera(viewpointIndex, fbWidth, fbHeight);
                                    navigator.reset(c, o);
                                }
                                break;
                            case 'M': {
                                const int count = static_cast<int>(methods.size());
                                methodIndex = ((methodIndex + (shift ? -1 : 1)) % count + count) % count;
                                renderer.setMethod(methods[static_cast<std::size_t>(methodIndex)]);
                                flushDiagnostics("view", diagnostics, sources);
                                break;
                            }
                            case 'I': lightRotation = glm::angleAxis(-0.1f, glm::vec3(1, 0, 0)) * lightRotation; break;
                            case 'K': lightRotation = glm::angleAxis(0.1f, glm::vec3(1, 0, 0)) * lightRotation; break;
                            case 'J': lightRotation = glm::angleAxis(-0.1f, glm::vec3(0, 1, 0)) * lightRotation; break;
                            case 'L': lightRotation = glm::angleAxis(0.1f, glm::vec3(0, 1, 0)) * lightRotation; break;
                            case 'W':
                            case keys::kUp: navigator.move(1.0f, 0.0f); break;
                            case 'S':
                            case keys::kDown: navigator.move(-1.0f, 0.0f); break;
                            case 'A':
                            case keys::kLeft: navigator.move(0.0f, -1.0f); break;
                            case 'D':
                            case keys::kRight: navigator.move(0.0f, 1.0f); break;
                            case 'O': showOverlay = !showOverlay; break;
                            case 'P':
                            case keys::kF12:
                                screenshot("bumpview-screenshot-" + std::to_string(++screenshotCount) + ".png");
                                break;
                            default: break;
                        }
                    }
                }
                renderer.setLightRotation(lightRotation);
                navigator.camera().width = fbWidth;
                navigator.camera().height = fbHeight;
                renderer::bindDefaultFramebuffer();
                const auto start = Clock::now();
                renderer.drawFrame(navigator.camera());
                renderer::finishGl();
                frameMsSum += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
                ++framesSummed;
                ++frame;
                if (Clock::now() >= overlayDue) {
                    const double meanMs = frameMsSum / framesSummed;
                    char timing[64];
                    std::snprintf(timing, sizeof timing, "%.2f ms/frame (%.0f FPS)", meanMs,
                                  meanMs > 0.0 ? 1000.0 / meanMs : 0.0);
                    const std::string viewpointName =
                        viewpointIndex < 0 ? std::string("default view")
                                           : "viewpoint " + std::to_string(viewpointIndex + 1) + " of " +
                                                 std::to_string(world.viewpoints.size());
                    const std::string mode =
                        navigator.mode() == renderer::Navigator::Mode::Examine ? "Examine" : "Walk";
                    const std::string method = renderer.autoChoicesLastFrame().empty()
                                                   ? std::string(renderer::bumpMethodName(renderer.method()))
                                                   : "auto per shape";
                    // A font problem is reported once, not every half second.
                    const imaging::Image panel = imaging::textPanel(
                        {"method: " + method + "  (M: next)",
                         mode + ", " + viewpointName, timing},
                        {}, overlayFontFailed ? nullptr : &diagnostics);
                    overlayFontFailed = overlayFontFailed || panel.empty();
                    overlay.setImage(panel);
                    window->setTitle("bumpview — " + options->world + " — " +
                                     method + " — " + timing);
                    flushDiagnostics("view", diagnostics, sources);
                    frameMsSum = 0.0;
                    framesSummed = 0;
                    overlayDue = Clock::now() + std::chrono::milliseconds(500);
                }
                if (showOverlay) overlay.draw(fbWidth, fbHeight, 8);
                const bool last = options->frames > 0 && frame >= options->frames;
                if (last && !options->screenshot.empty()) screenshot(options->screenshot);
                window->swapBuffers();
                if (last) window->requestClose();
            }
            failed = diagnostics.hasErrors();
            flushDiagnostics("view", diagnostics, sources);
        }
        if (failed) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
