# Debian's OpenImageIOConfig.cmake points at /usr/include/opencv4 and the OIIO
# command-line tools, which a machine without libopencv-dev lacks; its pkg-config
# file names only the libraries, which is all imaging needs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BUMPVIEW_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Freetype REQUIRED)

add_library(bumpview_imaging
  compare.cpp
  contact_sheet.cpp
  font.cpp
  height_map.cpp
  horizon.cpp
  image.cpp
  image_io.cpp
  normal_map.cpp
  pattern.cpp
  text_panel.cpp
)
add_library(bumpview::imaging ALIAS bumpview_imaging)
target_include_directories(bumpview_imaging PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
target_link_libraries(bumpview_imaging
  PUBLIC bumpview::core
  PRIVATE PkgConfig::BUMPVIEW_OIIO Freetype::Freetype bumpview::warnings bumpview::fuzz_coverage)
