# GoogleTest suites: one executable per test_*.cpp in this folder, each test
# discovered by CTest. Included from the top-level CMakeLists.txt.
# (The command line's tests are in apps/anisotropic_geodesic/test/.)
include(AnisotropicGeodesicTesting)

file(GLOB AG_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(SORT AG_TEST_SOURCES)

foreach(_src IN LISTS AG_TEST_SOURCES)
  get_filename_component(_name "${_src}" NAME_WE)
  ag_add_gtest(${_name} "${_src}")
  if(_name STREQUAL "test_io")
    # test_io compiles the command line's rasteriser (render/surface_picture.cpp), which includes
    # its neighbours by folder.
    target_include_directories(${_name} PRIVATE "${PROJECT_SOURCE_DIR}/apps/anisotropic_geodesic")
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

# The layers of the headers (manual, section Architecture): no header includes one of a later
# layer, the umbrella header is in layer order; the self-test checks that violations are found.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME check_layers
           COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_layers.py"
                   "${PROJECT_SOURCE_DIR}/include")
  add_test(NAME check_layers_self_test
           COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check_layers.py" --self-test)
else()
  message(STATUS "Anisotropic_geodesic tests: no Python 3: the layer check (scripts/check_layers.py) is not run.")
endif()
