# The command-line application `anisotropic_geodesic`: main.cpp and the sources of
#   commands/  the subcommands, their options and the parsers of option values, the demo's gallery;
#   domains/   per domain (plane, surface, implicit and volume, mesh): its problem as read from the
#              command line (*_options.cpp) and its adapter of the run pipeline (*_problem.cpp);
#   run/       the one run pipeline of distance and path (solve, paths, compared metrics, outputs)
#              and the solver calls the adapters share;
#   output/    folders, summary.json;  render/  the pictures.
# Included from the top-level CMakeLists.txt (option AG_BUILD_APPS); its tests are in test/.

find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG QUIET)
find_path(AG_CIMG_INCLUDE_DIR CImg.h)
find_package(AG_NIfTI QUIET)   # cmake/FindAG_NIfTI.cmake
find_package(Threads REQUIRED)

file(GLOB AG_APP_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/domains/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp")
list(SORT AG_APP_SOURCES)
add_executable(anisotropic_geodesic ${AG_APP_SOURCES})
# Sources include each other by folder: "domains/plane_problem.h".
target_include_directories(anisotropic_geodesic PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(anisotropic_geodesic PRIVATE
  CGAL::Anisotropic_geodesic Boost::program_options nlohmann_json::nlohmann_json Threads::Threads)

if(AG_CIMG_INCLUDE_DIR AND PNG_FOUND)
  # CImg is header-only; no display, PNG through libpng.
  target_include_directories(anisotropic_geodesic SYSTEM PRIVATE "${AG_CIMG_INCLUDE_DIR}")
  target_compile_definitions(anisotropic_geodesic PRIVATE cimg_display=0 cimg_use_png AG_HAVE_CIMG=1)
  target_link_libraries(anisotropic_geodesic PRIVATE PNG::PNG)
  if(AG_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # CImg's fonts are namespace-scope statics referenced from inline functions; GCC 12's ASan puts
    # each such global in a COMDAT section of its own, and linking several TUs that include CImg
    # fails ("defined in discarded section"). Skip ASan's global-buffer instrumentation in the
    # command line only (heap, stack and UB checks stay on; the library tests keep everything).
    target_compile_options(anisotropic_geodesic PRIVATE --param=asan-globals=0)
  endif()
else()
  message(STATUS "anisotropic_geodesic: CImg or libpng not found, no PNG pictures (AG_HAVE_CIMG undefined).")
endif()

if(TARGET AG::NIfTI)
  # NIfTI volumes (.nii, .nii.gz): #include <nifti1_io.h>
  target_link_libraries(anisotropic_geodesic PRIVATE AG::NIfTI)
  target_compile_definitions(anisotropic_geodesic PRIVATE AG_HAVE_NIFTI=1)
endif()

set_target_properties(anisotropic_geodesic PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
ag_configure_target(anisotropic_geodesic)
install(TARGETS anisotropic_geodesic RUNTIME DESTINATION bin)

if(AG_BUILD_TESTS)
  add_subdirectory(test)
endif()
