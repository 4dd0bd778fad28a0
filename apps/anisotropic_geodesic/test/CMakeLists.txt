# Tests of the command line: one GoogleTest executable per test_cli*.cpp, each running the program
# built in this tree as a user runs it. Included from ../CMakeLists.txt when AG_BUILD_TESTS is on.
include(AnisotropicGeodesicTesting)

file(GLOB AG_APP_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(SORT AG_APP_TEST_SOURCES)

foreach(_src IN LISTS AG_APP_TEST_SOURCES)
  get_filename_component(_name "${_src}" NAME_WE)
  ag_add_gtest(${_name} "${_src}")
  target_compile_definitions(${_name} PRIVATE AG_CLI_EXECUTABLE="$<TARGET_FILE:anisotropic_geodesic>")
  add_dependencies(${_name} anisotropic_geodesic)
endforeach()
