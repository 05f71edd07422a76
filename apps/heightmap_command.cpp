#include "apps/commands.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/cli_support.h"
#include "core/diagnostics.h"
#include "imaging/height_map.h"
#include "imaging/image_io.h"

namespace bumpview {
void addHeightmapCommand(CLI::App& app) {
    struct Options {
        std::string input;
        std::string output;
        imaging::HeightMapOptions heightMap;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "heightmap", "Make a grey height map from a colour image: blur, then brightness and contrast");
    command->add_option("COLOR", options->input, "colour image")->required()->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output, "height map PNG to write (one channel)")->required();
    command->add_option("--brightness", options->heightMap.brightness, "added after the contrast stretch")
        ->capture_default_str();
    command->add_option("--contrast", options->heightMap.contrast, "slope of the stretch around 0.5")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    command->add_option("--blur", options->heightMap.blurRadius,
                        "Gaussian sigma in pixels, applied first to remove small stains")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 256.0f));
    command->add_flag("--invert", options->heightMap.invert, "dark is high");
    command->callback([options] {
        core::DiagnosticList list;
        const std::optional<imaging::Image> color = imaging::loadImage(options->input, list, {});
        if (color) imaging::savePng(imaging::heightFromColor(*color, options->heightMap), options->output, list);
        if (const int status = printUnlocatedDiagnostics("heightmap", list); status != 0) throw CLI::RuntimeError(status);
    });
}

}  // namespace bumpview
