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
  oiio_loader.cpp
  pattern.cpp
  text_panel.cpp
)
add_library(bumpview::imaging ALIAS bumpview_imaging)
target_include_directories(bumpview_imaging PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
target_link_libraries(bumpview_imaging
  PUBLIC bumpview::core
  PRIVATE Freetype::Freetype ${CMAKE_DL_LIBS} bumpview::warnings bumpview::fuzz_coverage)

# OpenImageIO lives in a module that bumpview_imaging dlopens on first use (imaging/oiio_api.h):
# its ~260 shared libraries would otherwise load, and cost close to a second, in every process.
add_library(bumpview_oiio MODULE oiio_module.cpp)
target_include_directories(bumpview_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpview_oiio PRIVATE PkgConfig::BUMPVIEW_OIIO bumpview::warnings)
set_target_properties(bumpview_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Whatever links bumpview_imaging gets the module built, and finds it where this build put it.
add_dependencies(bumpview_imaging bumpview_oiio)
target_compile_definitions(bumpview_imaging PRIVATE
  BUMPVIEW_OIIO_MODULE_PATH="$<TARGET_FILE:bumpview_oiio>"
  BUMPVIEW_OIIO_MODULE_NAME="$<TARGET_FILE_NAME:bumpview_oiio>")
