#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/cli_support.h"
#include "core/diagnostics.h"
#include "imaging/image_io.h"
#include "parser/load.h"
#include "platform/osmesa_context.h"
#include "renderer/auto_method.h"
#include "renderer/camera.h"
#include "renderer/gl_loader.h"
#include "renderer/offscreen_render.h"
#include "renderer/technique.h"
#include "scene/world_view.h"

namespace bumpview {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    struct Options {
        std::string world;
        std::string output;
        std::string size = "800x600";
        std::string viewpoint;
        std::string method = "none";
        std::string embossVariant = "modulate3";
        std::string shadow = "horizon";
        int frames = 1;
        bool stats = false;
        bool flipGreen = false;
        double maxError = 1.0;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("render", "Render a world to a PNG, headless (OSMesa)");
    command->add_option("WORLD", options->world, "world file (.wrl, .x3dv, .x3d, gzipped or not)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output, "PNG to write")->required();
    command->add_option("--size", options->size, "image size WxH")->capture_default_str();
    command->add_option("--viewpoint", options->viewpoint, "viewpoint: 0-based index, description or DEF name");
    std::string methods;
    for (renderer::BumpMethod m : renderer::allBumpMethods()) {
        if (!methods.empty()) methods += ", ";
        methods += renderer::bumpMethodName(m);
    }
    command->add_option("--method", options->method, "bump-mapping technique: " + methods + ", or auto")
        ->capture_default_str();
    command->add_option("--max-error", options->maxError,
                        "with --method auto: largest uv error (texels, 95th percentile) of the measured table")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command->add_flag("--flip-green", options->flipGreen,
                      "read normal maps as DirectX-style (green = down): negate n.y (spec/extension.md)");
    command->add_option("--emboss-variant", options->embossVariant,
                        "emboss combiner set-up: modulate3, modulate2-blend or add (spec/techniques.md)")
        ->capture_default_str();
    addShadowOption(*command, options->shadow);
    command->add_option("--frames", options->frames, "frames to draw (the last one is written)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    command->add_flag("--stats", options->stats, "print timings and GPU statistics as JSON on stdout");
    command->callback([options] {
        int width = 0, height = 0;
        parseSizeOption(options->size, width, height);
        const bool automatic = options->method == "auto";
        const renderer::BumpMethod method =
            automatic ? renderer::BumpMethod::Normal : parseMethodOption(options->method, true);
        const std::optional<renderer::EmbossVariant> embossVariant =
            renderer::embossVariantFromName(options->embossVariant);
        if (!embossVariant)
            throw CLI::ValidationError("--emboss-variant", "unknown emboss variant '" + options->embossVariant + "'");
        const renderer::ShadowMethod shadow = parseShadowOption(options->shadow);

        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        progress("render", "loading " + options->world);
        const auto parseStart = Clock::now();
        std::unique_ptr<nodes::Scene> scene = parser::loadFile(options->world, sources, diagnostics);
        const double parseMs = millisecondsSince(parseStart);
        const auto sceneStart = Clock::now();
        const scene::WorldView world = scene::buildWorldView(*scene, diagnostics);
        const double sceneMs = millisecondsSince(sceneStart);
        bool failed = diagnostics.hasErrors();
        flushDiagnostics("render", diagnostics, sources);

        int viewpointIndex = world.viewpoints.empty() ? -1 : 0;
        if (!options->viewpoint.empty()) {
            viewpointIndex = renderer::findViewpoint(world, options->viewpoint);
            if (viewpointIndex < 0)
                throw CLI::ValidationError("--viewpoint", "no viewpoint '" + options->viewpoint + "' in the world (it has " +
                                                              std::to_string(world.viewpoints.size()) + ")");
        }

        renderer::GlInfo info;
        const std::unique_ptr<platform::OsMesaContext> context = headlessContext("render", width, height, info);

        renderer::RendererOptions rendererOptions;
        rendererOptions.method = method;
        rendererOptions.technique.embossVariant = *embossVariant;
        rendererOptions.technique.shadowMethod = shadow;
        rendererOptions.flipGreen = options->flipGreen;
        // Auto: the renderer picks per shape and frame (spec/tradeoff.md "Auto").
        if (automatic) rendererOptions.autoMaxError = options->maxError;
        const renderer::Camera camera = renderer::initialCamera(world, viewpointIndex, width, height);
        progress("render", "preparing " + std::to_string(world.shapes.size()) + " shapes");
        const renderer::OffscreenRender render =
            renderer::renderWorldOffscreen(world, sources, camera, rendererOptions, options->frames, diagnostics);
        const renderer::Statistics& statistics = render.statistics;
        nlohmann::json autoChoices = nlohmann::json::array();
        for (const renderer::AutoShapeChoice& shape : render.autoChoices) {
            const renderer::AutoChoice& choice = shape.choice;
            std::cerr << "bumpview render: note: auto: shape at " << shape.viewAngleDegrees << "° with heightMapScale "
                      << shape.shape->bump.heightScale << ": " << renderer::bumpMethodName(choice.method)
                      << (choice.steps ? "/" + std::to_string(choice.steps) : "") << ", uv error p95 "
                      << choice.expectedError << " texels, " << choice.taps << " taps"
                      << (choice.withinBound ? "" : " (nothing measured meets --max-error: most accurate)") << '\n';
            autoChoices.push_back({{"view_angle_deg", shape.viewAngleDegrees},
                                   {"height_scale", shape.shape->bump.heightScale},
                                   {"method", renderer::bumpMethodName(choice.method)},
                                   {"steps", choice.steps},
                                   {"expected_uv_err_p95", choice.expectedError},
                                   {"taps", choice.taps},
                                   {"within_bound", choice.withinBound}});
        }
        failed = failed || diagnostics.hasErrors();
        flushDiagnostics("render", diagnostics, sources);

        if (!imaging::savePng(imaging::imageFromRgba8(render.rgba, width, height, 4), options->output, diagnostics))
            failed = true;
        flushDiagnostics("render", diagnostics, sources);

        if (options->stats) {
            const nlohmann::json gpuBytes = {
                {"positions", statistics.gpuBytes.positions}, {"normals", statistics.gpuBytes.normals},
                {"texcoords", statistics.gpuBytes.texCoords}, {"colors", statistics.gpuBytes.colors},
                {"tangents", statistics.gpuBytes.tangents},   {"indices", statistics.gpuBytes.indices},
                {"total", statistics.gpuBytes.total()}};
            const nlohmann::json json = {
                {"world", options->world},
                {"method", options->method},
                {"method_used",
                 automatic ? std::string("per shape") : std::string(renderer::bumpMethodName(render.methodUsed))},
                {"auto_choices", autoChoices},
                {"size", {width, height}},
                {"gl_renderer", info.renderer},
                {"times_ms",
                 {{"parse", parseMs},
                  {"scene", sceneMs},
                  {"geometry", statistics.geometrySeconds * 1000.0},
                  {"upload", statistics.uploadSeconds * 1000.0},
                  {"prepare_total", render.prepareMilliseconds},
                  {"first_frame", render.frameMilliseconds.front()},
                  {"median_frame", render.medianFrameMilliseconds()},
                  {"median_frame_cpu", render.medianFrameCpuMilliseconds()}}},
                {"frames", options->frames},
                {"shapes", world.shapes.size()},
                {"programs_compiled", statistics.programsCompiled},
                {"meshes_built", statistics.meshesBuilt},
                {"meshes_uploaded", statistics.meshesUploaded},
                {"textures_uploaded", statistics.texturesUploaded},
                {"texture_bytes", statistics.textureBytes},
                {"buffer_uploads_total", statistics.bufferUploads},
                {"mesh_buffer_objects", statistics.bufferObjects},
                {"mesh_vertex_arrays", statistics.vertexArrays},
                {"buffer_uploads_per_frame_after_first",
                 options->frames > 1 ? nlohmann::json(render.maxBufferUploadsAfterFirstFrame) : nlohmann::json(nullptr)},
                {"draw_calls_per_frame", statistics.drawCallsLastFrame},
                {"triangles_per_frame", statistics.trianglesLastFrame},
                {"gpu_bytes", gpuBytes}};
            std::cout << json.dump(2) << '\n';
        }
        if (failed) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
