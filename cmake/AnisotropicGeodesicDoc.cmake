# Defines the target `doc`: Doxygen on the public headers, the user manual and
# the concepts. Output in ${CMAKE_BINARY_DIR}/doc/html. Warnings are errors
# (AG_DOC_WARN_AS_ERROR, default FAIL_ON_WARNINGS: every warning is printed,
# then doxygen exits non-zero).
include_guard(GLOBAL)

find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Anisotropic_geodesic: doxygen not found, no 'doc' target.")
  return()
endif()

set(AG_DOC_WARN_AS_ERROR "FAIL_ON_WARNINGS" CACHE STRING
    "Doxygen WARN_AS_ERROR for the doc target: NO, YES or FAIL_ON_WARNINGS")
set_property(CACHE AG_DOC_WARN_AS_ERROR PROPERTY STRINGS NO YES FAIL_ON_WARNINGS)

set(_ag_doc_src "${PROJECT_SOURCE_DIR}/doc/Anisotropic_geodesic")
set(AG_DOC_OUTPUT_DIR "${CMAKE_BINARY_DIR}/doc")

# Only existing inputs are listed (doxygen warns about missing ones). The glob
# with CONFIGURE_DEPENDS re-runs CMake when the header tree appears or changes.
file(GLOB _ag_doc_watch CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/CGAL/*"
     "${_ag_doc_src}/*.txt"
     "${_ag_doc_src}/Concepts/*.h")
set(_ag_inputs "")
foreach(_p "${PROJECT_SOURCE_DIR}/include/CGAL/Anisotropic_geodesic.h"
           "${PROJECT_SOURCE_DIR}/include/CGAL/Anisotropic_geodesic"
           "${_ag_doc_src}")
  if(EXISTS "${_p}")
    string(APPEND _ag_inputs " \"${_p}\"")
  endif()
endforeach()
set(AG_DOC_INPUT "${_ag_inputs}")

set(AG_DOC_IMAGE_PATH "")
if(EXISTS "${_ag_doc_src}/fig")
  set(AG_DOC_IMAGE_PATH "\"${_ag_doc_src}/fig\"")
endif()
set(AG_DOC_EXAMPLE_PATH "\"${PROJECT_SOURCE_DIR}/examples\"")

configure_file("${_ag_doc_src}/Doxyfile.in" "${AG_DOC_OUTPUT_DIR}/Doxyfile" @ONLY)

add_custom_target(doc
  COMMAND "${DOXYGEN_EXECUTABLE}" "${AG_DOC_OUTPUT_DIR}/Doxyfile"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Doxygen: Anisotropic_geodesic documentation -> ${AG_DOC_OUTPUT_DIR}/html/index.html"
  VERBATIM)
