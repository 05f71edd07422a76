# The OpenGL loader, generated at build time by Debian's glad (python3-glad).
# Extensions are limited to those bumpview uses so that gl.c stays small.
set(BUMPVIEW_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
set(BUMPVIEW_GLAD_EXTENSIONS
  GL_ARB_texture_env_combine,GL_ARB_texture_env_dot3,GL_ARB_texture_cube_map,GL_EXT_texture_filter_anisotropic,GL_ARB_texture_filter_anisotropic,GL_KHR_debug)
add_custom_command(
  OUTPUT ${BUMPVIEW_GLAD_DIR}/src/gl.c ${BUMPVIEW_GLAD_DIR}/include/glad/gl.h ${BUMPVIEW_GLAD_DIR}/include/KHR/khrplatform.h
  COMMAND /usr/bin/python3 -m glad --quiet --api gl:compatibility=4.5 --extensions ${BUMPVIEW_GLAD_EXTENSIONS}
          --out-path ${BUMPVIEW_GLAD_DIR} --reproducible c
  COMMENT "Generating the OpenGL 4.5 compatibility loader with glad"
  VERBATIM)
add_library(bumpview_glad STATIC ${BUMPVIEW_GLAD_DIR}/src/gl.c)
set_target_properties(bumpview_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(bumpview_glad PUBLIC $<BUILD_INTERFACE:${BUMPVIEW_GLAD_DIR}/include>)

# GLSL sources live in renderer/shaders/*.glsl and are embedded as strings.
set(BUMPVIEW_SHADERS
  shaders/surface.vert.glsl
  shaders/surface_default_hooks.vert.glsl
  shaders/surface.frag.glsl
  shaders/surface_default_hooks.frag.glsl
  shaders/height_march.glsl
  shaders/displace.tesc.glsl
  shaders/displace.tese.glsl
  shaders/unlit.vert.glsl
  shaders/unlit.frag.glsl
  shaders/background.vert.glsl
  shaders/background.frag.glsl
  shaders/overlay.vert.glsl
  shaders/overlay.frag.glsl
  shaders/multitexture.glsl
)
list(TRANSFORM BUMPVIEW_SHADERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE BUMPVIEW_SHADER_PATHS)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
          "-DINPUTS=${BUMPVIEW_SHADER_PATHS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${BUMPVIEW_SHADER_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL sources"
  VERBATIM)

# The measured trade-off table that `--method auto` chooses from (spec/tradeoff.md).
set(BUMPVIEW_TRADEOFF_CSV ${PROJECT_SOURCE_DIR}/bench/results/tradeoff.csv)
# Committed with the project (bench/RESULTS.md has the command that made it), so always a dependency.
set(BUMPVIEW_TRADEOFF_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_tradeoff.cmake ${BUMPVIEW_TRADEOFF_CSV})
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_table.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/tradeoff_table.cpp
          -DINPUT=${BUMPVIEW_TRADEOFF_CSV} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_tradeoff.cmake
  DEPENDS ${BUMPVIEW_TRADEOFF_DEPENDS}
  COMMENT "Embedding the trade-off table"
  VERBATIM)

add_library(bumpview_renderer
  ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_table.cpp
  auto_method.cpp
  gl_loader.cpp
  gl_objects.cpp
  shader_key.cpp
  program_cache.cpp
  technique.cpp
  technique_normal.cpp
  technique_parallax.cpp
  technique_parallax_limited.cpp
  technique_steep.cpp
  technique_steep_shadow.cpp
  technique_relief.cpp
  technique_castle_steep.cpp
  fixed_function.cpp
  technique_emboss.cpp
  technique_dot3.cpp
  technique_dot3_cubemap.cpp
  technique_displace.cpp
  camera.cpp
  navigation.cpp
  mesh_cache.cpp
  text_cache.cpp
  texture_cache.cpp
  offscreen_target.cpp
  offscreen_render.cpp
  renderer.cpp
  overlay.cpp
  multitexture.cpp
  shape_plan.cpp
  bake.cpp
)
add_library(bumpview::renderer ALIAS bumpview_renderer)
target_include_directories(bumpview_renderer PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bumpview>)
target_include_directories(bumpview_renderer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bumpview_renderer
  PUBLIC bumpview::core bumpview::scene bumpview::geometry glm::glm
  PRIVATE bumpview::nodes bumpview::imaging bumpview_glad bumpview::warnings)
