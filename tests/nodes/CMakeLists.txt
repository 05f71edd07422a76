bumpview_add_test(nodes_tests SOURCES registry_test.cpp registry_meta_test.cpp name_index_test.cpp LIBRARIES bumpview::nodes)
