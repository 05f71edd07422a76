# The technique speed/accuracy trade-off (spec/tradeoff.md), run by `bumpview bench tradeoff`.
# A library so that the app stays thin; it needs the OSMesa back-end to render headless.
if(BUMPVIEW_WITH_OSMESA)
  add_library(bumpview_tradeoff tradeoff.cpp)
  add_library(bumpview::tradeoff ALIAS bumpview_tradeoff)
  target_include_directories(bumpview_tradeoff PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(bumpview_tradeoff
    PRIVATE bumpview::renderer bumpview::osmesa bumpview::parser bumpview::scene bumpview::imaging bumpview::core
            bumpview::warnings)
  # The textures and the plot script are read from the source tree.
  target_compile_definitions(bumpview_tradeoff PRIVATE BUMPVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
