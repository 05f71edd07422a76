# bumpview::warnings carries the project's warning flags (and sanitizers);
# every target links it PRIVATE.
add_library(bumpview_warnings INTERFACE)
add_library(bumpview::warnings ALIAS bumpview_warnings)
target_compile_options(bumpview_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(BUMPVIEW_WERROR)
  target_compile_options(bumpview_warnings INTERFACE -Werror)
endif()
if(BUMPVIEW_SANITIZE)
  target_compile_options(bumpview_warnings INTERFACE -fsanitize=${BUMPVIEW_SANITIZE} -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=all)
  target_link_options(bumpview_warnings INTERFACE -fsanitize=${BUMPVIEW_SANITIZE})
endif()
# Fuzz builds (tests/fuzz/README.md): the libraries the fuzz targets reach (core, nodes, parser,
# scene, geometry, imaging) link bumpview::fuzz_coverage, libFuzzer's coverage instrumentation.
# The renderer, the apps and the tests do not carry it: the sanitizer suite shares this build
# and has no use for it there.
add_library(bumpview_fuzz_coverage INTERFACE)
add_library(bumpview::fuzz_coverage ALIAS bumpview_fuzz_coverage)
if(BUMPVIEW_BUILD_FUZZERS)
  target_compile_options(bumpview_fuzz_coverage INTERFACE -fsanitize=fuzzer-no-link)
  target_link_options(bumpview_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
install(TARGETS bumpview_warnings bumpview_fuzz_coverage EXPORT bumpviewTargets)
