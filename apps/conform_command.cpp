#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_support.h"
#include "conform/discovery.h"
#include "conform/expectations.h"
#include "conform/report.h"
#include "conform/runner.h"
#include "core/diagnostics.h"
#include "renderer/technique.h"

namespace bumpview {
namespace {

std::string duration(double seconds) {
    const long rounded = static_cast<long>(seconds + 0.5);
    if (rounded < 60) return std::to_string(rounded) + " s";
    return std::to_string(rounded / 60) + " min " + std::to_string(rounded % 60) + " s";
}

}  // namespace

void addConformCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> paths;
        std::string reference;
        std::string size;
        std::vector<std::string> methods;
        std::string report;
        std::string junit;
        int positionTolerance = conform::Thresholds{}.positionTolerance;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand(
        "conform", "Render every world under PATH headless and compare it with its reference (spec/conformance.md)");
    command->add_option("PATH", options->paths, "world files or folders searched for worlds")->required();
    command->add_option("--reference", options->reference,
                        "folder of golden images (RELATIVE_PATH.METHOD.png) and expected_differences.tsv")
        ->check(CLI::ExistingDirectory);
    command->add_option("--size", options->size, "render size WxH (default: the reference's size)");
    command->add_option("--method", options->methods, "bump-mapping techniques, each world is rendered with every one")
        ->expected(1, -1);
    command->add_option("--report", options->report, "folder to write index.html and its images into");
    command->add_option("--junit", options->junit, "JUnit XML file to write");
    command->add_option("--position-tolerance", options->positionTolerance,
                        "pixels a colour may be shifted before it counts as differing (0: pixel by pixel)")
        ->check(CLI::Range(0, 8))
        ->capture_default_str();
    command->callback([options] {
        conform::RunOptions run;
        run.thresholds.positionTolerance = options->positionTolerance;
        if (!options->size.empty()) parseSizeOption(options->size, run.width, run.height);
        for (const std::string& name : options->methods) {
            run.methods.push_back(parseMethodOption(name, false));
        }

        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        conform::Expectations expectations;
        if (!options->reference.empty()) {
            run.referenceDir = options->reference;
            const std::filesystem::path file = run.referenceDir / "expected_differences.tsv";
            if (std::filesystem::exists(file)) expectations = conform::Expectations::load(file, sources, diagnostics);
        }
        run.expectations = &expectations;
        if (!options->report.empty()) run.imageDir = std::filesystem::path(options->report) / conform::kReportImageFolder;

        std::vector<std::filesystem::path> paths(options->paths.begin(), options->paths.end());
        core::DiagnosticList found;  // unlocated: each message names its path
        const std::vector<conform::WorldFile> worlds = conform::findWorlds(paths, found);
        const bool badPaths = printUnlocatedDiagnostics("conform", found) != 0;
        if (badPaths || diagnostics.hasErrors()) {
            flushDiagnostics("conform", diagnostics, sources);
            throw CLI::RuntimeError(2);
        }
        if (worlds.empty()) {
            std::cerr << "bumpview conform: error: no worlds found\n";
            throw CLI::RuntimeError(2);
        }

        const conform::RunSummary summary = conform::runConformance(
            worlds, run, diagnostics,
            [](std::size_t index, std::size_t total, const conform::WorldResult& next, double secondsLeft) {
                std::cerr << "bumpview conform: world " << index + 1 << " of " << total << ": "
                          << next.world.relativePath << " (" << renderer::bumpMethodName(next.method) << ")";
                if (secondsLeft >= 0.0) std::cerr << ", about " << duration(secondsLeft) << " left";
                std::cerr << '\n';
            });

        for (const conform::WorldResult& r : summary.results) {
            if (r.status == conform::Status::Pass) continue;
            std::cout << conform::statusName(r.status) << ": " << r.world.relativePath << " ("
                      << renderer::bumpMethodName(r.method) << "): " << r.why;
            if (r.expectedDifference()) std::cout << " [expected: " << r.expectation->reason << "]";
            std::cout << '\n';
            for (const std::string& d : r.diagnostics) std::cout << "    " << d << '\n';
        }
        for (const conform::WorldResult& r : summary.results)
            if (r.unexpectedPass())
                std::cout << "unexpected pass: " << r.world.relativePath << " (" << renderer::bumpMethodName(r.method)
                          << ") is listed as differing: " << r.expectation->reason << '\n';
        std::cout << "passed " << summary.passed << ", failed " << summary.failed << ", errors " << summary.errors
                  << " (" << summary.expectedDifferences << " of the failures and errors expected), no reference "
                  << summary.noReference << "; " << summary.results.size() << " renders in " << duration(summary.seconds)
                  << '\n';

        if (!options->report.empty() && conform::writeHtmlReport(summary, options->report, diagnostics))
            std::cout << "report: " << (std::filesystem::path(options->report) / "index.html").string() << '\n';
        if (!options->junit.empty()) conform::writeJunitReport(summary, options->junit, diagnostics);
        const bool errors = diagnostics.hasErrors();
        flushDiagnostics("conform", diagnostics, sources);
        if (errors || !summary.allPassed()) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
