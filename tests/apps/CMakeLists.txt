# Tests of apps: the command line itself (each command's work is tested in its library's tests).
add_test(NAME bumpview_version COMMAND bumpview --version)
set_tests_properties(bumpview_version PROPERTIES PASS_REGULAR_EXPRESSION "^bumpview ${PROJECT_VERSION}\n$")
