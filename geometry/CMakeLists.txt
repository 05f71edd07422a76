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
