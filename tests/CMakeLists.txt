# The shared corpus (read-only, never copied into the repository): beside the checkout by default;
# a worktree elsewhere sets -DBUMPVIEW_CORPUS_DIR=/work/shared/corpus.
get_filename_component(BUMPVIEW_DEFAULT_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" ABSOLUTE)
set(BUMPVIEW_CORPUS_DIR "${BUMPVIEW_DEFAULT_CORPUS_DIR}" CACHE PATH "folder of the shared corpus (MANIFEST.tsv)")

# One executable per module; each test file is listed in its module's folder.
#
# Each executable is one ctest test, or SHARDS of them (gtest's GTEST_TOTAL_SHARDS /
# GTEST_SHARD_INDEX split its tests round-robin), not one ctest test per gtest test: starting a
# test process (loading OpenImageIO's and Mesa's libraries, a GL context, compiling shaders) costs
# more than most tests, 0.7 CPU-seconds for a GL test executable and twice that under the
# sanitizers. Run single tests with the executable's --gtest_filter. A failing test's output
# (--output-on-failure) names it in gtest's "[  FAILED  ]" lines.
#
# SLOW_UNWIND FILTER: the tests matching the gtest filter read corrupt PNGs, where OpenImageIO
# leaks a string (tests/lsan.supp). Its suppression matches only on the whole malloc stack, which
# ASan's fast unwinder loses inside libstdc++, so in sanitizer builds they run as a ctest test of
# their own under the slow unwinder (ASAN_OPTIONS=fast_unwind_on_malloc=0), which costs a lot for
# allocation-heavy tests and hangs the GL tests; the other tests keep the fast one.
#
# COST SECONDS: about what the test (each shard) takes in the sanitizer build. ctest -j starts
# the costliest tests first, but it knows their times only after a run in the same build folder;
# on a fresh clone (CI) it would otherwise start them in the order they are declared, and a long
# test started last leaves one core idle while it finishes.
function(bumpview_add_test name)
  cmake_parse_arguments(ARG "" "SHARDS;SLOW_UNWIND;COST" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # One translation unit per test executable: most of a test file's compile time is GoogleTest's,
  # GLM's and the module headers, parsed once instead of once per file (CI builds everything twice).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main bumpview::warnings)
  target_compile_definitions(${name} PRIVATE
    BUMPVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BUMPVIEW_CORPUS_DIR="${BUMPVIEW_CORPUS_DIR}")
  if(NOT ARG_SHARDS)
    set(ARG_SHARDS 1)
  endif()
  set(filter "*")
  if(ARG_SLOW_UNWIND)
    set(filter "-${ARG_SLOW_UNWIND}")
    add_test(NAME ${name}.slow_unwind COMMAND ${name} --gtest_filter=${ARG_SLOW_UNWIND})
    set(slow_environment "")
    if(BUMPVIEW_SANITIZE)
      set(slow_environment ASAN_OPTIONS=fast_unwind_on_malloc=0)
    endif()
    set_tests_properties(${name}.slow_unwind PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${slow_environment}")
  endif()
  foreach(shard RANGE 1 ${ARG_SHARDS})
    set(test ${name})
    if(ARG_SHARDS GREATER 1)
      set(test ${name}.${shard}of${ARG_SHARDS})
    endif()
    math(EXPR index "${shard} - 1")
    add_test(NAME ${test} COMMAND ${name} --gtest_filter=${filter})
    set_tests_properties(${test} PROPERTIES LABELS "${ARG_LABELS}"
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${index}")
    if(ARG_COST)
      set_tests_properties(${test} PROPERTIES COST ${ARG_COST})
    endif()
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(nodes)
add_subdirectory(parser)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(imaging)
add_subdirectory(renderer)
add_subdirectory(apps)
add_subdirectory(conform)
add_subdirectory(hostile)
if(BUMPVIEW_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
