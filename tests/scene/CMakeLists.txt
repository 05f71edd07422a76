# Tests of scene.
bumpview_add_test(scene_tests
  SOURCES appearance_test.cpp lights_test.cpp text_layout_test.cpp transforms_test.cpp traversal_test.cpp
  LIBRARIES bumpview::scene)
