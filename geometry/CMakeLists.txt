add_library(bumpview_geometry
  build_mesh.cpp
  composed.cpp
  grid_extrusion.cpp
  lines.cpp
  mesh_cache.cpp
  node_reading.cpp
  parallel.cpp
  polygon_soup.cpp
  primitives.cpp
  subdivide.cpp
  tangents.cpp
  teapot.cpp
  textured_quads.cpp
  triangle_order.cpp
  triangulate.cpp
)
add_library(bumpview::geometry ALIAS bumpview_geometry)
find_package(Threads REQUIRED)
target_link_libraries(bumpview_geometry PUBLIC bumpview::nodes glm::glm PRIVATE Threads::Threads bumpview::warnings bumpview::fuzz_coverage)
# The library never reads errno nor enables floating-point traps; without these GCC keeps a
# libm call beside every sqrt and does not turn conditional divisions into selects,
# which stops the tangent kernel's loops from vectorizing (geometry/tangents.cpp).
target_compile_options(bumpview_geometry PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -fno-trapping-math>)
