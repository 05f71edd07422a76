bumpview_add_test(imaging_tests
  SOURCES
    compare_test.cpp
    contact_sheet_test.cpp
    font_test.cpp
    height_map_test.cpp
    horizon_test.cpp
    image_io_test.cpp
    normal_map_test.cpp
    pattern_test.cpp
    text_panel_test.cpp
  LIBRARIES bumpview::imaging bumpview::core
  LABELS imaging
  SLOW_UNWIND "ImageIoTest.*")
