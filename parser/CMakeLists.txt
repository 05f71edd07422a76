find_package(ZLIB REQUIRED)
find_package(pugixml REQUIRED)

add_library(bumpview_parser
  classic_parser.cpp
  classic_writer.cpp
  gzip.cpp
  lexer.cpp
  load.cpp
  mapped_file.cpp
  scene_builder.cpp
  url_rebase.cpp
  value_parser.cpp
  xml_writer.cpp
  xml_reader.cpp
)
add_library(bumpview::parser ALIAS bumpview_parser)
target_link_libraries(bumpview_parser PUBLIC bumpview::nodes PRIVATE ZLIB::ZLIB pugixml::pugixml bumpview::warnings bumpview::fuzz_coverage)
