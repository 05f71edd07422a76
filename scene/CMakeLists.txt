add_library(bumpview_scene
  appearance.cpp
  bounds.cpp
  text_layout.cpp
  transforms.cpp
  world_view.cpp
)
add_library(bumpview::scene ALIAS bumpview_scene)
target_link_libraries(bumpview_scene PUBLIC bumpview::nodes bumpview::core glm::glm PRIVATE bumpview::warnings bumpview::fuzz_coverage)
