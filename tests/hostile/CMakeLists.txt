# Hostile inputs from cases.tsv, through the library and the bumpview command.
find_package(ZLIB REQUIRED)
bumpview_add_test(hostile_tests
  SOURCES hostile_test.cpp
  LIBRARIES bumpview::parser bumpview::scene bumpview::geometry bumpview::imaging ZLIB::ZLIB
  LABELS hostile
  SLOW_UNWIND "Hostile.EveryImageCase*"
  COST 60)
target_compile_definitions(hostile_tests PRIVATE BUMPVIEW_EXECUTABLE="$<TARGET_FILE:bumpview>")
add_dependencies(hostile_tests bumpview)
