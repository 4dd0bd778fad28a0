# GoogleTest executables of the package (test/Anisotropic_geodesic and the application's tests).
# Per directory: the imported targets of find_package() are visible in the including directory only.
include_guard(DIRECTORY)

find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json 3 QUIET)

# Folder `shared` beside the repository root (reference values, paper notes).
set(AG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with reference/reference_cases.json (default: shared/ beside the repository)")
get_filename_component(AG_SHARED_DIR_ABSOLUTE "${AG_SHARED_DIR}" ABSOLUTE)
if(NOT EXISTS "${AG_SHARED_DIR_ABSOLUTE}/reference/reference_cases.json")
  message(STATUS "Anisotropic_geodesic tests: ${AG_SHARED_DIR_ABSOLUTE}/reference/reference_cases.json not found; "
                 "tests that need it should skip.")
endif()

# ag_add_gtest(<name> <source>...)
#   A GoogleTest executable linked with the library (and nlohmann_json when found, defining
#   AG_HAVE_NLOHMANN_JSON), with AG_SOURCE_DIR, AG_SHARED_DIR and AG_TEST_DATA_DIR defined, whose
#   tests CTest discovers (each run in the binary folder, 600 s at most).
function(ag_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL::Anisotropic_geodesic GTest::gtest_main)
  if(TARGET GTest::gmock)
    target_link_libraries(${name} PRIVATE GTest::gmock)
  endif()
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
    target_compile_definitions(${name} PRIVATE AG_HAVE_NLOHMANN_JSON=1)
  endif()
  target_compile_definitions(${name} PRIVATE
    AG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AG_SHARED_DIR="${AG_SHARED_DIR_ABSOLUTE}"
    AG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/Anisotropic_geodesic/data")
  ag_configure_target(${name})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endfunction()
