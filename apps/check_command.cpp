#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_support.h"
#include "apps/commands.h"
#include "conform/discovery.h"
#include "core/diagnostics.h"
#include "parser/load.h"
#include "platform/osmesa_context.h"
#include "renderer/renderer.h"
#include "scene/world_view.h"

namespace bumpview {

void addCheckCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> files;
        std::string method = "normal";
        bool parseOnly = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "check", "Load worlds and print every diagnostic that rendering them would give (exit 1 on errors)");
    command->add_option("FILE", options->files,
                        "VRML 2.0 / X3D classic / X3D XML files, possibly gzipped; a folder: every world under it")
        ->required();
    command->add_option("--method", options->method,
                        "technique whose needs are checked (tangents, normal and height maps)")
        ->capture_default_str();
    command->add_flag("--parse-only", options->parseOnly, "only read the files: no scene, geometry or textures");
    command->callback([options] {
        const renderer::BumpMethod method = parseMethodOption(options->method, false);
        // One headless context for every file, made when the first file is prepared.
        std::unique_ptr<platform::OsMesaContext> context;
        renderer::GlInfo info;
        bool errors = false;
        std::vector<std::string> files;
        for (const std::string& path : options->files) {
            std::error_code error;
            if (!std::filesystem::is_directory(path, error)) {
                files.push_back(path);  // a missing file is reported by the reader, with its name
                continue;
            }
            core::DiagnosticList found;
            const std::vector<conform::WorldFile> worlds = conform::findWorlds({path}, found);
            if (worlds.empty()) found.error({}, "no world files (.wrl, .x3dv, .x3d, gzipped too) under '" + path + "'");
            errors = printUnlocatedDiagnostics("check", found) != 0 || errors;
            for (const conform::WorldFile& world : worlds) files.push_back(world.path.string());
        }
        for (const std::string& file : files) {
            core::SourceManager sources;
            core::DiagnosticList diagnostics;
            const std::unique_ptr<nodes::Scene> scene = parser::loadFile(file, sources, diagnostics);
            if (!options->parseOnly && diagnostics.errorCount() == 0) {
                // What `bumpview render` would report: the scene stage, every geometry, every
                // texture and program the world needs (spec/conformance.md is the picture's check).
                const scene::WorldView world = scene::buildWorldView(*scene, diagnostics);
                if (!context) context = headlessContext("check", 1, 1, info);
                renderer::RendererOptions rendererOptions;
                rendererOptions.method = method;
                renderer::Renderer renderer(diagnostics, rendererOptions);
                renderer.setWorld(world, sources);
            }
            errors = errors || diagnostics.hasErrors();
            flushDiagnostics("check", diagnostics, sources);
        }
        if (errors) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
