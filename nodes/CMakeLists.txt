add_library(bumpview_nodes
  field_types.cpp
  node.cpp
  node_registry.cpp
  node_type.cpp
  scene.cpp
)
add_library(bumpview::nodes ALIAS bumpview_nodes)
target_link_libraries(bumpview_nodes PUBLIC bumpview::core glm::glm PRIVATE bumpview::warnings bumpview::fuzz_coverage)
