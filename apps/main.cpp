#include <CLI/CLI.hpp>

#include "apps/commands.h"

int main(int argc, char** argv) {
    CLI::App app{"bumpview: X3D/VRML viewer specialising in bump mapping"};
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
