#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "core/diagnostics.h"
#include "parser/load.h"
#include "parser/writer.h"
#include "renderer/bake.h"
#include "renderer/shader_key.h"
#include "renderer/technique.h"

namespace bumpview {

void addConvertCommand(CLI::App& app) {
    struct Options {
        std::string input;
        std::string output;
        bool bake = false;
        bool keepUrls = false;
        std::string method = "none";
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "convert", "Write a world in another encoding, chosen by OUT's extension (.wrl, .x3dv, .x3d; .gz compresses)");
    command->add_option("IN", options->input, "VRML 2.0 / X3D classic / X3D XML file, possibly gzipped")->required();
    command->add_option("-o,--output", options->output, "output file: .wrl, .x3dv, .x3d, optionally .gz (or .x3dz, .x3dvz)")
        ->required();
    command->add_flag("--bake", options->bake,
                      "replace every drawn geometry by the IndexedTriangleSet (lines: IndexedLineSet, points: PointSet) "
                      "with the normals, texture coordinates, tangents and colours the renderer builds for it; "
                      "needs an X3D output (.x3dv, .x3d)");
    command->add_flag("--keep-urls", options->keepUrls,
                      "write relative URLs as IN has them; by default, when OUT is in another folder, they are "
                      "rewritten to name the same files from OUT's folder");
    std::string methods;
    for (renderer::BumpMethod m : renderer::allBumpMethods()) {
        if (!methods.empty()) methods += ", ";
        methods += renderer::bumpMethodName(m);
    }
    command->add_option("--method", options->method,
                        "with --bake: the technique whose requirements are baked (tangents only for shapes whose "
                        "normal map it uses): " + methods)
        ->capture_default_str();
    command->callback([options] {
        nodes::Encoding encoding = nodes::Encoding::X3dClassic;
        bool gzip = false;
        if (!parser::encodingForPath(options->output, encoding, gzip)) {
            std::cerr << "bumpview convert: cannot tell the encoding from '" << options->output
                      << "'; expected .wrl, .x3dv or .x3d, optionally followed by .gz\n";
            throw CLI::RuntimeError(2);
        }
        const renderer::BumpMethod method = parseMethodOption(options->method, false);
        if (options->bake && encoding == nodes::Encoding::Vrml2) {
            std::cerr << "bumpview convert: --bake writes X3D nodes (IndexedTriangleSet, Tangent); '" << options->output
                      << "' asks for VRML 2.0, use .x3dv or .x3d\n";
            throw CLI::RuntimeError(2);
        }
        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        parser::LoadOptions load;
        load.loadInlines = false;  // Inline nodes are written as they are, not their contents
        const auto scene = parser::loadFile(options->input, sources, diagnostics, load);
        if (options->bake && !diagnostics.hasErrors()) {
            renderer::BakeOptions bake;
            bake.method = method;
            renderer::bakeGeometryInto(*scene, bake, diagnostics);
        }
        for (const core::Diagnostic& d : diagnostics.all()) std::cerr << commandDiagnostic("convert", d, sources) << '\n';
        if (diagnostics.hasErrors()) {
            std::cerr << "bumpview convert: '" << options->input << "' has errors; nothing written\n";
            throw CLI::RuntimeError(1);
        }
        const parser::UrlRebase urls =
            options->keepUrls ? parser::UrlRebase{} : parser::UrlRebase{sources, scene->url(), options->output};
        std::string text = parser::writeScene(*scene, encoding, urls);
        if (gzip) text = parser::gzipCompress(text);
        errno = 0;
        std::ofstream out(options->output, std::ios::binary);
        if (out) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            out.close();
        }
        if (!out) {
            const int error = errno;
            std::cerr << "bumpview convert: error: cannot write '" << options->output << "'"
                      << (error != 0 ? std::string{": "} + std::strerror(error) : std::string{}) << '\n';
            throw CLI::RuntimeError(1);
        }
    });
}

}  // namespace bumpview
