# The one `bumpview` command. Each subcommand is apps/<name>_command.cpp, declared in commands.h.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(bumpview
  main.cpp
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
target_link_libraries(bumpview PRIVATE bumpview::parser bumpview::imaging bumpview::scene bumpview::renderer bumpview::osmesa bumpview::glfw bumpview::conform CLI11::CLI11 nlohmann_json::nlohmann_json bumpview::warnings)
# `bumpview bench`: the trade-off library lives in bench/tradeoff (added after apps/).
if(BUMPVIEW_BUILD_BENCHMARKS AND BUMPVIEW_WITH_OSMESA)
  target_sources(bumpview PRIVATE bench_command.cpp)
  target_link_libraries(bumpview PRIVATE bumpview::tradeoff)
  target_compile_definitions(bumpview PRIVATE BUMPVIEW_WITH_BENCH=1)
endif()
