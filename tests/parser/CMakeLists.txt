# Tests of parser.
find_package(ZLIB REQUIRED)
bumpview_add_test(parser_writer_tests SOURCES writer_test.cpp roundtrip_test.cpp url_rebase_test.cpp LIBRARIES bumpview::parser ZLIB::ZLIB)
bumpview_add_test(parser_tests SOURCES values_test.cpp decimal_test.cpp diagnostics_test.cpp robustness_test.cpp corpus_test.cpp
  LIBRARIES bumpview::parser ZLIB::ZLIB)
bumpview_add_test(parser_parallel_tests SOURCES parallel_values_test.cpp parallel_parts_test.cpp LIBRARIES bumpview::parser ZLIB::ZLIB)
