# The one `bumpview` command. Each subcommand is apps/<name>_command.cpp, declared in commands.h.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(bumpview
  main.cpp
  cli_support.cpp
  check_command.cpp
  conform_command.cpp
  convert_command.cpp
  info_command.cpp
  heightmap_command.cpp
  normalmap_command.cpp
  pattern_command.cpp
  sheet_command.cpp
  render_command.cpp
  view_command.cpp
)
# One translation unit: every file includes CLI11 (header-only in Debian's 2.1), whose parsing
# and code took 14 (GCC -O2) to 27 (clang -O2 under ASan) CPU-seconds per file.
set_target_properties(bumpview PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_compile_definitions(bumpview PRIVATE BUMPVIEW_VERSION="${PROJECT_VERSION}")
target_link_libraries(bumpview PRIVATE bumpview::parser bumpview::imaging bumpview::scene bumpview::renderer bumpview::osmesa bumpview::glfw bumpview::conform CLI11::CLI11 nlohmann_json::nlohmann_json bumpview::warnings)
# `bumpview bench`: the trade-off library lives in bench/tradeoff (added after apps/).
if(BUMPVIEW_BUILD_BENCHMARKS AND BUMPVIEW_WITH_OSMESA)
  target_sources(bumpview PRIVATE bench_command.cpp)
  target_link_libraries(bumpview PRIVATE bumpview::tradeoff)
  target_compile_definitions(bumpview PRIVATE BUMPVIEW_WITH_BENCH=1)
endif()
