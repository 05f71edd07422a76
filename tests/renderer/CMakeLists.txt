# Tests of renderer: OpenGL tests run through OSMesa (label gl), no display needed.
# The helpers several test executables share are compiled once, as libraries of their own.
add_library(renderer_bake_test_util STATIC bake_test_util.cpp)
target_link_libraries(renderer_bake_test_util PUBLIC bumpview::renderer bumpview::parser bumpview::scene
                      PRIVATE bumpview::warnings)
if(BUMPVIEW_BUILD_GL_TESTS AND BUMPVIEW_WITH_OSMESA)
  add_library(renderer_gl_test_context STATIC gl_test_context.cpp)
  target_link_libraries(renderer_gl_test_context PUBLIC bumpview::renderer bumpview::osmesa bumpview::parser
                        bumpview::scene bumpview::imaging GTest::gtest
                        PRIVATE bumpview::warnings)
  bumpview_add_test(renderer_gltests
    SOURCES
      flip_green_gltest.cpp
      mesh_cache_gltest.cpp
      overlay_gltest.cpp
      render_gltest.cpp
      statistics_gltest.cpp
      teapot_gltest.cpp
      text_gltest.cpp
    LIBRARIES renderer_gl_test_context bumpview_glad
    LABELS gl)
  target_compile_definitions(renderer_gltests PRIVATE
    BUMPVIEW_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
  # The height-field techniques (parallax family): goldens in tests/data/techniques.
  bumpview_add_test(renderer_height_technique_gltests
    SOURCES
      technique_height_gltest.cpp
    LIBRARIES renderer_gl_test_context
    LABELS gl)
  target_compile_definitions(renderer_height_technique_gltests PRIVATE
    BUMPVIEW_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/technique_output")
  # Numerical stability of every technique at the extremes (spec/tradeoff.md "Stability").
  bumpview_add_test(renderer_stability_gltests
    SOURCES
      stability_gltest.cpp
    LIBRARIES renderer_gl_test_context
    LABELS gl
    # About 190 s under ASan, in five shards of about 40 s that share the two cores with the
    # rest. gtest deals tests to shards round-robin and every TEST_P has 12 methods, so a shard
    # count prime to 12 spreads the slow methods (displace, the steep family).
    SHARDS 5
    COST 40)
  # `--method auto`: per-shape, per-frame choice from the measured table (spec/tradeoff.md "Auto").
  bumpview_add_test(renderer_auto_method_gltests
    SOURCES
      auto_method_gltest.cpp
    LIBRARIES renderer_gl_test_context
    LABELS gl)
  # The fixed-function techniques (emboss, dot3, dot3-cubemap) and displace: goldens in tests/data/techniques_ff.
  bumpview_add_test(renderer_fixed_technique_gltests
    SOURCES
      fixed_technique_test_util.cpp
      technique_emboss_gltest.cpp
      technique_dot3_gltest.cpp
      technique_displace_gltest.cpp
    LIBRARIES renderer_gl_test_context
    LABELS gl
    COST 30)
  target_compile_definitions(renderer_fixed_technique_gltests PRIVATE
    BUMPVIEW_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/technique_ff_output")
  # MultiTexture: per-mode formulas and Castle's multi_texturing worlds (spec/multitexture.md).
  bumpview_add_test(renderer_multitexture_gltests
    SOURCES
      multitexture_gltest.cpp
    LIBRARIES renderer_gl_test_context
    LABELS gl
    COST 60)
  target_compile_definitions(renderer_multitexture_gltests PRIVATE
    BUMPVIEW_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/multitexture_output")
  # A baked world renders like the original (spec/geometry.md "Baking").
  bumpview_add_test(renderer_bake_gltests
    SOURCES
      bake_gltest.cpp
    LIBRARIES renderer_gl_test_context renderer_bake_test_util
    LABELS gl)
endif()
# convert --bake: baked worlds read back give the renderer the same meshes.
bumpview_add_test(renderer_bake_tests
  SOURCES
    bake_test.cpp
  LIBRARIES renderer_bake_test_util)
bumpview_add_test(renderer_tests
  SOURCES
    shader_key_test.cpp
    camera_test.cpp
    navigation_test.cpp
  LIBRARIES bumpview::renderer)
