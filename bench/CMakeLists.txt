# bumpview benchmarks. Left out of ctest; bench/run_parse.sh drives them and
# bench/RESULTS.md records their numbers. Other modules' benchmarks live in
# subfolders, each added below with one add_subdirectory line.

# Deterministic synthetic worlds (generated into the build dir, never committed).
add_executable(bench_world_generator world_generator.cpp)
target_link_libraries(bench_world_generator PRIVATE bumpview::warnings)

# Wall time and peak RSS of a child process (for tools we cannot instrument).
add_executable(bench_measure_process measure_process.cpp)
target_link_libraries(bench_measure_process PRIVATE bumpview::warnings)

# bumpview's own loader, once the parser library exists.
if(TARGET bumpview::parser)
  add_executable(bench_bumpview_load bumpview_load.cpp)
  target_link_libraries(bench_bumpview_load PRIVATE bumpview::parser bumpview::core bumpview::warnings)
endif()

# Coin3D's reader, for comparison. Optional: built only when Coin is installed
# (Debian libcoin-dev, a bench extra in scripts/setup.sh), never required.
option(BUMPVIEW_BENCH_COIN "Build the Coin3D comparison reader when Coin is found" ON)
if(BUMPVIEW_BENCH_COIN)
  find_package(Coin CONFIG QUIET)
  if(TARGET Coin::Coin)
    set(bumpview_coin_target Coin::Coin)
  else()
    # Coin builds that ship only a pkg-config file (Debian's libcoin-dev ships the CMake config).
    find_package(PkgConfig QUIET)
    if(PkgConfig_FOUND)
      pkg_check_modules(COIN QUIET IMPORTED_TARGET Coin)
      if(COIN_FOUND)
        set(bumpview_coin_target PkgConfig::COIN)
      endif()
    endif()
  endif()
  if(bumpview_coin_target)
    add_executable(bench_coin_read coin_read.cpp)
    target_link_libraries(bench_coin_read PRIVATE ${bumpview_coin_target} bumpview::warnings)
    target_include_directories(bench_coin_read PRIVATE ${PROJECT_SOURCE_DIR})
    message(STATUS "bench: Coin3D found, building bench_coin_read")
  else()
    message(STATUS "bench: Coin3D not found, bench_coin_read not built (BUMPVIEW_SETUP_EXTRA=libcoin-dev)")
  endif()
endif()

# Geometry stage (buildMesh, tangents).
add_subdirectory(geometry)

# Speed/accuracy trade-off of the bump techniques (`bumpview bench tradeoff`).
add_subdirectory(tradeoff)
