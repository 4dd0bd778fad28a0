# Examples: every *.cpp directly in this folder is one program, run by CTest as
# example_<name>. The command line `anisotropic_geodesic` is built from cli/*.cpp.
# Included from the top-level CMakeLists.txt.

file(GLOB AG_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT AG_EXAMPLE_SOURCES)

foreach(_src IN LISTS AG_EXAMPLE_SOURCES)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE CGAL::Anisotropic_geodesic)
  ag_configure_target(${_name})
  add_test(NAME example_${_name} COMMAND ${_name}
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example_${_name} PROPERTIES TIMEOUT 600)
endforeach()

# ---------------------------------------------------------------- command line
file(GLOB AG_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
if(AG_CLI_SOURCES)
  find_package(Boost REQUIRED COMPONENTS program_options)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(PNG QUIET)
  find_path(AG_CIMG_INCLUDE_DIR CImg.h)
  find_package(AG_NIfTI QUIET)   # cmake/FindAG_NIfTI.cmake
  find_package(Threads REQUIRED)

  list(SORT AG_CLI_SOURCES)
  add_executable(anisotropic_geodesic ${AG_CLI_SOURCES})
  target_include_directories(anisotropic_geodesic PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cli")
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
endif()
