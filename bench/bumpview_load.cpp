// Times bumpview's loader on one file: parser::loadFile, which reads the
// bytes, parses them and builds the typed node graph.
//
//   bench_bumpview_load [--threads N] FILE
// (N: LoadOptions::parseThreads, 1 = serial, 0 = the hardware's, the default) prints one line:
// tool=bumpview bytes=N seconds=S cpu_seconds=C peak_kib=K nodes=M parts=P (P: the file's parts
// read on other threads and taken in, spec/limits.md) and exits 1 if the load reported an error (a failed parse is not timed as a success).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <sys/stat.h>

#include "bench/load_measurement.h"
#include "core/diagnostics.h"
#include "core/source_file.h"
#include "parser/load.h"

namespace {

std::size_t countNodes(const bumpview::nodes::Scene& scene) {
    std::size_t count = scene.nodeCount();
    for (const auto& child : scene.inlineScenes()) count += countNodes(*child);
    return count;
}

}  // namespace

int main(int argc, char** argv) {
    bumpview::parser::LoadOptions options;
    if (argc == 4 && std::string_view{argv[1]} == "--threads") {
        options.parseThreads = static_cast<std::uint32_t>(std::strtoul(argv[2], nullptr, 10));
        argv += 2;
        argc -= 2;
    }
    if (argc != 2) {
        std::fputs("usage: bench_bumpview_load [--threads N] FILE\n", stderr);
        return 2;
    }
    struct stat info{};
    if (stat(argv[1], &info) != 0) {
        std::fprintf(stderr, "bench_bumpview_load: cannot stat '%s'\n", argv[1]);
        return 1;
    }
    bumpview::core::SourceManager sources;
    bumpview::core::DiagnosticList diagnostics;
    bumpview::bench::LoadTimer timer;
    auto scene = bumpview::parser::loadFile(argv[1], sources, diagnostics, options);
    timer.stop();
    for (const auto& diagnostic : diagnostics.all())
        std::fprintf(stderr, "%s\n", bumpview::core::formatDiagnostic(diagnostic, sources).c_str());
    if (diagnostics.hasErrors()) return 1;
    bumpview::bench::printLoadMeasurement("bumpview", static_cast<long long>(info.st_size), timer);
    std::printf(" nodes=%zu parts=%zu\n", countNodes(*scene), scene->absorbedParts());
    return 0;
}
