// libFuzzer target: the classic-encoding lexer and parser (VRML 2.0 and X3D classic)
// behind parser::loadString. Inlines are not loaded, so a run never reads other files.
// Each input is read twice, serially and cut into parts of 32 bytes on three threads
// (spec/limits.md "Top-level statements in parallel"); the two must give the same diagnostics
// and the same scene (as the classic writer writes it), else the target traps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/diagnostics.h"
#include "core/source_file.h"
#include "parser/load.h"
#include "parser/writer.h"

namespace {

// Every diagnostic, formatted, then the scene as the classic writer writes it.
std::string load(const std::string& text, std::size_t partBytes, std::uint32_t threads) {
    bumpview::core::SourceManager sources;
    bumpview::core::DiagnosticList diagnostics;
    bumpview::parser::LoadOptions options;
    options.loadInlines = false;
    options.parallelPartBytes = partBytes;
    options.parseThreads = threads;
    const auto scene = bumpview::parser::loadString(text, "fuzz.wrl", sources, diagnostics, options);
    std::string result;
    for (const bumpview::core::Diagnostic& d : diagnostics.all())
        result += bumpview::core::formatDiagnostic(d, sources) + "\n";
    const bumpview::nodes::Encoding encoding = scene->header().encoding == bumpview::nodes::Encoding::Vrml2
                                                   ? bumpview::nodes::Encoding::Vrml2
                                                   : bumpview::nodes::Encoding::X3dClassic;
    return result + bumpview::parser::writeClassic(*scene, encoding);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text{reinterpret_cast<const char*>(data), size};
    // Without a header the loader stops at once; give one so the bytes reach the parser.
    // Inputs starting with '#' keep their own header (VRML 2.0, X3D V3.x/4.x, VRML 1.0).
    if (text.empty() || text.front() != '#') text.insert(0, "#VRML V2.0 utf8\n");
    if (load(text, bumpview::parser::LoadOptions{}.parallelPartBytes, 1) != load(text, 32, 3)) __builtin_trap();
    return 0;
}
