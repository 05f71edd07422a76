#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "core/huge_pages.h"

int main(int argc, char** argv) {
    // Page faults were a third of the 10k-node load and of llvmpipe's frames on the 1M-vertex
    // mesh (bench/RESULTS.md "Render"): back the heap with huge pages before anything fills it.
    bumpview::core::reserveHugePageHeap(std::size_t{1} << 30);
    CLI::App app{"bumpview: X3D/VRML viewer specialising in bump mapping"};
    app.set_version_flag("--version", "bumpview " BUMPVIEW_VERSION);
    app.require_subcommand(1);
#ifdef BUMPVIEW_WITH_BENCH
    bumpview::addBenchCommand(app);
#endif
    bumpview::addCheckCommand(app);
    bumpview::addConformCommand(app);
    bumpview::addConvertCommand(app);
    bumpview::addInfoCommand(app);
    bumpview::addHeightmapCommand(app);
    bumpview::addNormalmapCommand(app);
    bumpview::addPatternCommand(app);
    bumpview::addSheetCommand(app);
    bumpview::addRenderCommand(app);
    bumpview::addViewCommand(app);
    CLI11_PARSE(app, argc, argv);
    return 0;
}
