# Context back-ends. They only create an OpenGL context and expose its
# get-proc-address; the renderer loads its functions through that.
if(BUMPVIEW_WITH_OSMESA)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  add_library(bumpview_osmesa osmesa_context.cpp)
  add_library(bumpview::osmesa ALIAS bumpview_osmesa)
  target_include_directories(bumpview_osmesa PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
  # Only OSMesa's header: the library is loaded with dlopen at the first context (spec/rendering.md,
  # "Loading OSMesa"), from the file pkg-config names, else by its file name.
  find_library(BUMPVIEW_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
  file(REAL_PATH "${BUMPVIEW_OSMESA_LIBRARY}" osmesa_file)
  execute_process(COMMAND objdump -p "${osmesa_file}" OUTPUT_VARIABLE osmesa_headers ERROR_QUIET)
  if(osmesa_headers MATCHES "SONAME +([^ \n]+)")
    set(osmesa_name "${CMAKE_MATCH_1}")
  else()
    get_filename_component(osmesa_name "${osmesa_file}" NAME)
  endif()
  target_include_directories(bumpview_osmesa PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(bumpview_osmesa PRIVATE
    BUMPVIEW_OSMESA_LIBRARY_PATH="${osmesa_file}" BUMPVIEW_OSMESA_LIBRARY_NAME="${osmesa_name}")
  target_link_libraries(bumpview_osmesa PRIVATE bumpview::core ${CMAKE_DL_LIBS} bumpview::warnings)
endif()

if(BUMPVIEW_WITH_GLFW)
  find_package(glfw3 REQUIRED)
  add_library(bumpview_glfw glfw_window.cpp)
  add_library(bumpview::glfw ALIAS bumpview_glfw)
  target_include_directories(bumpview_glfw PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
  target_link_libraries(bumpview_glfw PRIVATE glfw bumpview::warnings)
endif()
