#pragma once

#include <memory>
#include <string>

#include "core/fwd.h"
#include "platform/osmesa_context.h"
#include "renderer/gl_loader.h"
#include "renderer/shader_key.h"
#include "renderer/technique_options.h"

namespace CLI {
class App;
}

namespace bumpview {
/// Parses the --size option's "WIDTHxHEIGHT" (decimal digits only, each side 1..16384);
/// throws CLI::ValidationError otherwise.
void parseSizeOption(const std::string& text, int& width, int& height);

/// The technique named by a --method option (spec/techniques.md). Throws CLI::ValidationError
/// for an unknown name (with the closest name and the list; `auto` is listed where the
/// command takes it, but handled by the caller) or a technique not implemented.
renderer::BumpMethod parseMethodOption(const std::string& name, bool commandTakesAuto);

/// Adds --shadow (how steep-shadow shadows, spec/techniques.md) to `command`, stored in `value`.
void addShadowOption(CLI::App& command, std::string& value);
/// The ShadowMethod a --shadow value names; throws CLI::ValidationError for an unknown one.
renderer::ShadowMethod parseShadowOption(const std::string& value);

/// A current headless (OSMesa) context of `width` x `height` with OpenGL loaded (`info`
/// describes it). Prints "bumpview COMMAND: error: reason" and throws CLI::RuntimeError(1)
/// when there is none.
std::unique_ptr<platform::OsMesaContext> headlessContext(const char* command, int width, int height,
                                                         renderer::GlInfo& info);

/// A diagnostic as the command line prints it: `file:line:column: severity: message`, or
/// "bumpview COMMAND: severity: message" when it has no source location (an output file, an
/// image named on the command line: the path is in the message).
std::string commandDiagnostic(const char* command, const core::Diagnostic& diagnostic,
                              const core::SourceManager& sources);

/// Prints each diagnostic (commandDiagnostic) on stderr and clears the list.
void flushDiagnostics(const char* command, core::DiagnosticList& list, const core::SourceManager& sources);

/// Prints diagnostics that have no source location as commandDiagnostic does. Returns 1 if any is an error.
int printUnlocatedDiagnostics(const char* command, const core::DiagnosticList& list);

/// "bumpview COMMAND: message..." on stderr, only when stderr is a terminal.
void progress(const char* command, const std::string& message);
}  // namespace bumpview
