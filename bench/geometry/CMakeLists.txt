# Geometry-stage speed (Google Benchmark); see bench/RESULTS.md "Geometry".
find_package(benchmark REQUIRED)
add_executable(bench_geometry geometry_bench.cpp)
target_link_libraries(bench_geometry PRIVATE bumpview::geometry bumpview::parser benchmark::benchmark bumpview::warnings)
