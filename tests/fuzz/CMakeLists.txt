# libFuzzer targets (tests/fuzz/README.md). Built with clang only:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DBUMPVIEW_BUILD_FUZZERS=ON -DBUMPVIEW_SANITIZE=address,undefined
# Each target gets a 30-second smoke run as a ctest labelled "fuzz".
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BUMPVIEW_BUILD_FUZZERS needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(BUMPVIEW_FUZZ_SMOKE_SECONDS 30 CACHE STRING "Seconds of each fuzz target's ctest smoke run")

function(bumpview_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} bumpview::warnings)
  # Warnings are errors here even when the rest of a clang build cannot be (BUMPVIEW_WERROR).
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer -Werror)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_smoke.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:${name}> ${BUMPVIEW_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz_smoke.${name} PROPERTIES LABELS fuzz COST ${BUMPVIEW_FUZZ_SMOKE_SECONDS}
                       ENVIRONMENT "BUMPVIEW_CORPUS_DIR=${BUMPVIEW_CORPUS_DIR}")
endfunction()

bumpview_add_fuzzer(classic_fuzzer LIBRARIES bumpview::parser)
bumpview_add_fuzzer(xml_fuzzer LIBRARIES bumpview::parser)
bumpview_add_fuzzer(gzip_fuzzer LIBRARIES bumpview::parser)
bumpview_add_fuzzer(image_fuzzer LIBRARIES bumpview::imaging)
bumpview_add_fuzzer(normalmap_fuzzer LIBRARIES bumpview::imaging)
bumpview_add_fuzzer(load_mesh_fuzzer LIBRARIES bumpview::parser bumpview::scene bumpview::geometry)
