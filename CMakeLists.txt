cmake_minimum_required(VERSION 3.25)
project(bumpview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BUMPVIEW_BUILD_TESTS "Build the unit tests" ON)
option(BUMPVIEW_BUILD_GL_TESTS "Build the OpenGL tests (run through OSMesa)" ON)
option(BUMPVIEW_WITH_GLFW "Build the GLFW window back-end" ON)
option(BUMPVIEW_WITH_OSMESA "Build the OSMesa headless back-end" ON)
option(BUMPVIEW_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(BUMPVIEW_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(BUMPVIEW_WERROR "Treat warnings as errors" OFF)
set(BUMPVIEW_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
# Build type "Sanitize" (scripts/sanitize.sh): -O2, because at -O1 clang inlines almost nothing
# under ASan (std::vector::operator[], std::clamp stay calls) and the image comparisons of the GL
# tests ran 3.8 times slower (renderer_multitexture_gltests: 170 against 44.5 CPU-seconds); line
# tables are all a sanitizer report needs.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(BUMPVIEW_SANITIZE_FLAGS "-O2 -gline-tables-only")
else()
  set(BUMPVIEW_SANITIZE_FLAGS "-O2 -g1")
endif()
# project() has already put these in the cache, empty, for a build type CMake does not know, so a
# plain cache set() would leave the build at -O0: fill them unless the user has set them.
foreach(lang C CXX)
  if(NOT CMAKE_${lang}_FLAGS_SANITIZE)
    set(CMAKE_${lang}_FLAGS_SANITIZE "${BUMPVIEW_SANITIZE_FLAGS}" CACHE STRING "${lang} flags of the Sanitize build type" FORCE)
  endif()
endforeach()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BumpviewWarnings)
include(GNUInstallDirs)

find_package(glm REQUIRED)

add_subdirectory(core)
add_subdirectory(nodes)
add_subdirectory(parser)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(imaging)
add_subdirectory(renderer)
add_subdirectory(platform)
add_subdirectory(conform)
add_subdirectory(apps)
if(BUMPVIEW_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(BUMPVIEW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
