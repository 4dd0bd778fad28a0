# GoogleTest suites: one executable per test_*.cpp in this folder, each test
# discovered by CTest. Included from the top-level CMakeLists.txt.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json 3 QUIET)

# Folder `shared` beside the repository root (reference values, paper notes).
set(AG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with reference/reference_cases.json (default: shared/ beside the repository)")
get_filename_component(_ag_shared_dir "${AG_SHARED_DIR}" ABSOLUTE)
if(NOT EXISTS "${_ag_shared_dir}/reference/reference_cases.json")
  message(STATUS "Anisotropic_geodesic tests: ${_ag_shared_dir}/reference/reference_cases.json not found; "
                 "tests that need it should skip.")
endif()

file(GLOB AG_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(SORT AG_TEST_SOURCES)

foreach(_src IN LISTS AG_TEST_SOURCES)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE CGAL::Anisotropic_geodesic GTest::gtest_main)
  if(TARGET GTest::gmock)
    target_link_libraries(${_name} PRIVATE GTest::gmock)
  endif()
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${_name} PRIVATE nlohmann_json::nlohmann_json)
    target_compile_definitions(${_name} PRIVATE AG_HAVE_NLOHMANN_JSON=1)
  endif()
  target_compile_definitions(${_name} PRIVATE
    AG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AG_SHARED_DIR="${_ag_shared_dir}"
    AG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(TARGET anisotropic_geodesic AND _name MATCHES "^test_cli")
    # Tests of the command line run the program built in this tree.
    target_compile_definitions(${_name} PRIVATE
      AG_CLI_EXECUTABLE="$<TARGET_FILE:anisotropic_geodesic>")
    add_dependencies(${_name} anisotropic_geodesic)
  endif()
  if(_name STREQUAL "test_mesh")
    # CGAL's heat method, the reference of test_mesh, in its own unit: with AG_SANITIZE, UBSan's
    # bool check is off for that unit only (a CGAL 5.5 bug, see heat_method_reference.cpp).
    target_sources(${_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/heat_method_reference.cpp")
    if(AG_SANITIZE)
      set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/heat_method_reference.cpp" PROPERTIES
        COMPILE_OPTIONS "-fno-sanitize=bool")
    endif()
  endif()
  ag_configure_target(${_name})
  gtest_discover_tests(${_name}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endforeach()

# The documentation must build without a single Doxygen warning.
if(TARGET doc)
  add_test(NAME doxygen_warnings_as_errors
           COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target doc
           WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(doxygen_warnings_as_errors PROPERTIES
    TIMEOUT 600
    FAIL_REGULAR_EXPRESSION "[Ww]arning:;[Ee]rror:")
endif()
