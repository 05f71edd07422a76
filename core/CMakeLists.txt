add_library(bumpview_core
  assert.cpp
  diagnostics.cpp
  huge_pages.cpp
  parallel.cpp
  shared_library.cpp
  shortest_decimal.cpp
  source_file.cpp
)
add_library(bumpview::core ALIAS bumpview_core)
target_include_directories(bumpview_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
find_package(Threads REQUIRED)
target_link_libraries(bumpview_core PUBLIC glm::glm PRIVATE Threads::Threads ${CMAKE_DL_LIBS} bumpview::warnings bumpview::fuzz_coverage)
