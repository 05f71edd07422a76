bumpview_add_test(core_tests SOURCES diagnostics_test.cpp huge_pages_test.cpp shortest_decimal_test.cpp source_file_test.cpp
                  LIBRARIES bumpview::core)
