#include "apps/cli_support.h"

#include <charconv>
#include <iostream>
#include <optional>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "core/diagnostics.h"
#include "renderer/technique.h"

namespace bumpview {
namespace {

// One side of a size: digits only, no sign or blanks, within 1..16384.
bool parseSide(const char* first, const char* last, int& value) {
    const auto [end, error] = std::from_chars(first, last, value);
    return first != last && error == std::errc{} && end == last && value > 0 && value <= 16384;
}

}  // namespace

void parseSizeOption(const std::string& text, int& width, int& height) {
    const auto x = text.find('x');
    const char* begin = text.data();
    if (x == std::string::npos || !parseSide(begin, begin + x, width) ||
        !parseSide(begin + x + 1, begin + text.size(), height))
        throw CLI::ValidationError("--size", "expected WxH with positive sizes up to 16384, got '" + text + "'");
}

void addShadowOption(CLI::App& command, std::string& value) {
    command.add_option("--shadow", value,
                       "how steep-shadow decides shadow: horizon (precomputed horizon map, 2 fetches per light) or "
                       "march (8-24 height fetches towards each light)")
        ->capture_default_str();
}

renderer::ShadowMethod parseShadowOption(const std::string& value) {
    if (const std::optional<renderer::ShadowMethod> method = renderer::shadowMethodFromName(value)) return *method;
    throw CLI::ValidationError("--shadow", "unknown shadow method '" + value + "' (horizon or march)");
}

renderer::BumpMethod parseMethodOption(const std::string& name, bool commandTakesAuto) {
    if (const std::optional<renderer::BumpMethod> method = renderer::bumpMethodFromName(name)) {
        if (!renderer::isImplemented(*method))
            throw CLI::ValidationError("--method", "method '" + name + "' is not implemented yet");
        return *method;
    }
    std::vector<std::string_view> names;
    for (const renderer::BumpMethod method : renderer::allBumpMethods())
        if (renderer::isImplemented(method)) names.push_back(renderer::bumpMethodName(method));
    if (commandTakesAuto) names.push_back("auto");
    std::string message = "unknown method '" + name + "'";
    if (const std::string closest = core::closestMatch(name, names); !closest.empty())
        message += "; did you mean '" + closest + "'?";
    message += " (methods:";
    for (const std::string_view known : names) message += " " + std::string{known};
    throw CLI::ValidationError("--method", message + ")");
}

std::unique_ptr<platform::OsMesaContext> headlessContext(const char* command, int width, int height,
                                                         renderer::GlInfo& info) {
    std::string error;
    std::unique_ptr<platform::OsMesaContext> context = platform::OsMesaContext::create(width, height, error);
    bool ready = context && context->makeCurrent();
    if (context && !ready) error = "cannot make the OSMesa context current";
    if (ready) ready = renderer::loadGl(&platform::OsMesaContext::procAddress, info, error);
    if (ready) return context;
    std::cerr << "bumpview " << command << ": error: " << (error.empty() ? "cannot create the OSMesa context" : error)
              << '\n';
    throw CLI::RuntimeError(1);
}

std::string commandDiagnostic(const char* command, const core::Diagnostic& diagnostic,
                              const core::SourceManager& sources) {
    if (diagnostic.loc.valid()) return core::formatDiagnostic(diagnostic, sources);
    return std::string{"bumpview "} + command + ": " + core::severityName(diagnostic.severity) + ": " +
           diagnostic.message;
}

void flushDiagnostics(const char* command, core::DiagnosticList& list, const core::SourceManager& sources) {
    for (const core::Diagnostic& d : list.all()) std::cerr << commandDiagnostic(command, d, sources) << '\n';
    list.clear();
}

int printUnlocatedDiagnostics(const char* command, const core::DiagnosticList& list) {
    const core::SourceManager none;
    for (core::Diagnostic d : list.all()) {
        d.loc = {};
        std::cerr << commandDiagnostic(command, d, none) << '\n';
    }
    return list.hasErrors() ? 1 : 0;
}

void progress(const char* command, const std::string& message) {
    if (isatty(STDERR_FILENO)) std::cerr << "bumpview " << command << ": " << message << "...\n";
}

}  // namespace bumpview
