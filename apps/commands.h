#pragma once

namespace CLI {
class App;
}

namespace bumpview {
/// Each subcommand lives in apps/<name>_command.cpp and registers itself here.
void addBenchCommand(CLI::App& app);  ///< Only with BUMPVIEW_WITH_BENCH (benchmarks and OSMesa built).
void addCheckCommand(CLI::App& app);
void addConformCommand(CLI::App& app);
void addConvertCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addHeightmapCommand(CLI::App& app);
void addNormalmapCommand(CLI::App& app);
void addPatternCommand(CLI::App& app);
void addSheetCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
}  // namespace bumpview
