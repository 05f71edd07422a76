# Every test here is labelled conform (a directory label).
set_property(DIRECTORY PROPERTY LABELS conform)

bumpview_add_test(conform_test
  SOURCES conform_test.cpp
  LIBRARIES bumpview::conform bumpview::core)

if(BUMPVIEW_BUILD_GL_TESTS AND BUMPVIEW_WITH_OSMESA)
  bumpview_add_test(conform_gltest
    SOURCES conform_gltest.cpp
    LIBRARIES bumpview::conform bumpview::core
    LABELS gl
    COST 50)

  # The HTML report checked in a real browser (headless Chromium, scripts/setup.sh installs it).
  add_test(NAME conform_report_browser
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:bumpview> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
  set_tests_properties(conform_report_browser PROPERTIES LABELS "gl;browser")
endif()
