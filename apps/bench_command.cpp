#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "bench/tradeoff/tradeoff.h"

namespace bumpview {

void addBenchCommand(CLI::App& app) {
    CLI::App* command = app.add_subcommand("bench", "Measure the techniques (spec/tradeoff.md)");
    command->require_subcommand(1);
    auto options = std::make_shared<bench::TradeoffOptions>();
    auto output = std::make_shared<std::string>("tradeoff-results");
    CLI::App* tradeoff = command->add_subcommand(
        "tradeoff", "Accuracy against ground truth and cost of every bump technique; writes tradeoff.csv/.md/.png");
    tradeoff->add_flag("--quick", options->quick, "a smaller sweep that finishes in under 3 minutes on 2 cores");
    tradeoff->add_option("--size", options->size,
                         "frame width and height in pixels (default 192, 96 with --quick); smaller frames minify the maps")
        ->check(CLI::Range(16, 1024));
    tradeoff->add_option("--out", *output, "directory for tradeoff.csv, tradeoff.md and tradeoff.png")
        ->capture_default_str();
    tradeoff->callback([options, output] {
        options->outputDir = *output;
        if (!bench::runTradeoff(*options, std::cerr)) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
