#include "apps/commands.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/cli_support.h"
#include "core/diagnostics.h"
#include "imaging/image_io.h"
#include "imaging/normal_map.h"

namespace bumpview {
void addNormalmapCommand(CLI::App& app) {
    struct Options {
        std::string input;
        std::string output;
        imaging::NormalMapOptions normalMap;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "normalmap", "Make a tangent-space normal map (OpenGL convention, +Y up) from a height map");
    command->add_option("HEIGHT", options->input, "height map (its luma is the height, white = high)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output, "normal map PNG to write")->required();
    command->add_option("--scale", options->normalMap.scale,
                        "bump strength: height, in texels, of a full 0-to-1 step")
        ->capture_default_str();
    const std::map<std::string, imaging::GradientFilter> filters{{"sobel", imaging::GradientFilter::Sobel},
                                                                 {"scharr", imaging::GradientFilter::Scharr}};
    command->add_option("--filter", options->normalMap.filter, "derivative kernel: sobel or scharr")
        ->transform(CLI::CheckedTransformer(filters, CLI::ignore_case))
        ->default_str("sobel");
    command->add_flag("--invert-y", options->normalMap.invertY, "DirectX convention: green grows down the image");
    command->add_flag("--pack-height", options->normalMap.packHeight, "write the height into alpha (white = high)");
    command->callback([options] {
        core::DiagnosticList list;
        const std::optional<imaging::Image> height = imaging::loadImage(options->input, list, {});
        if (height) imaging::savePng(imaging::normalMapFromHeight(*height, options->normalMap), options->output, list);
        if (const int status = printUnlocatedDiagnostics("normalmap", list); status != 0) throw CLI::RuntimeError(status);
    });
}

}  // namespace bumpview
