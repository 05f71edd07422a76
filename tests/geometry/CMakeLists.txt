# Tests of geometry.
bumpview_add_test(geometry_tests
  SOURCES
    grid_extrusion_test.cpp
    indexed_face_set_test.cpp
    mesh_cache_test.cpp
    parallel_test.cpp
    primitives_test.cpp
    sets_test.cpp
    subdivide_test.cpp
    tangents_test.cpp
    teapot_test.cpp
    texture_generator_test.cpp
    triangle_order_test.cpp
  LIBRARIES bumpview::geometry bumpview::scene)

# Every corpus world through the real loader.
bumpview_add_test(geometry_corpus_tests
  SOURCES corpus_test.cpp
  LIBRARIES bumpview::geometry bumpview::parser)
