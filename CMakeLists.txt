# Anisotropic_geodesic: header-only CGAL-style package.
#
#   cmake -S . -B build [-DAG_BUILD_TESTS=ON] [-DAG_BUILD_EXAMPLES=ON] [-DAG_BUILD_APPS=ON]
#         [-DAG_BUILD_BENCHMARKS=OFF] [-DAG_BUILD_DOC=ON] [-DAG_SANITIZE=OFF] [-DAG_WERROR=OFF]
#
# The library itself is the INTERFACE target CGAL::Anisotropic_geodesic.
cmake_minimum_required(VERSION 3.16)

project(Anisotropic_geodesic VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------- defaults
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING
      "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_package(Doxygen QUIET)
set(_ag_doc_default OFF)
if(DOXYGEN_FOUND)
  set(_ag_doc_default ON)
endif()

option(AG_BUILD_TESTS      "Build the GoogleTest suites (test/Anisotropic_geodesic)"         ON)
option(AG_BUILD_EXAMPLES   "Build the examples (examples/Anisotropic_geodesic)"              ON)
option(AG_BUILD_APPS       "Build the command line anisotropic_geodesic (apps/anisotropic_geodesic)" ON)
option(AG_BUILD_BENCHMARKS "Build the Google Benchmark programs (benchmark/Anisotropic_geodesic)" OFF)
option(AG_BUILD_DOC        "Add the Doxygen target 'doc'"                                    ${_ag_doc_default})
option(AG_SANITIZE         "Compile and link everything with ASan + UBSan"                   OFF)
option(AG_WERROR           "Treat compiler warnings in the package's own targets as errors" OFF)

# ccache, unless the user chose a launcher already.
if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(AG_CCACHE_PROGRAM ccache)
  if(AG_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${AG_CCACHE_PROGRAM}")
    message(STATUS "Anisotropic_geodesic: using ccache (${AG_CCACHE_PROGRAM})")
  endif()
endif()

# Sanitizers apply to every target (ours, and anything built in this tree).
if(AG_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined": a double too large for its integer or
  # float type is undefined behaviour that the readers must catch first.
  set(_ag_san_flags -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_options(${_ag_san_flags})
  add_link_options(${_ag_san_flags})
  message(STATUS "Anisotropic_geodesic: sanitizers enabled (${_ag_san_flags})")
endif()

# ---------------------------------------------------------------- dependencies
find_package(CGAL REQUIRED COMPONENTS ImageIO)

find_package(Eigen3 3.1.0 REQUIRED)   # FindEigen3 from CGAL's module path
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Anisotropic_geodesic needs Eigen 3 (Debian: libeigen3-dev).")
endif()

find_package(TBB QUIET)
include(CGAL_TBB_support)
if(NOT TARGET CGAL::TBB_support)
  message(STATUS "Anisotropic_geodesic: TBB not found; Parallel_tag runs sequentially.")
endif()

include(AnisotropicGeodesicHelpers)

# ---------------------------------------------------------------- the library
add_library(Anisotropic_geodesic INTERFACE)
add_library(CGAL::Anisotropic_geodesic ALIAS Anisotropic_geodesic)
target_include_directories(Anisotropic_geodesic INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Anisotropic_geodesic INTERFACE cxx_std_17)
target_link_libraries(Anisotropic_geodesic INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Anisotropic_geodesic INTERFACE CGAL::TBB_support)
endif()
if(TARGET CGAL::CGAL_ImageIO)
  # CGAL::Image_3 for volume images (defines CGAL_USE_ZLIB when zlib is present).
  target_link_libraries(Anisotropic_geodesic INTERFACE CGAL::CGAL_ImageIO)
  if(NOT CGAL_ImageIO_USE_ZLIB)
    message(STATUS "Anisotropic_geodesic: CGAL_ImageIO without zlib (Debian: zlib1g-dev): .inr.gz cannot be read.")
  endif()
else()
  message(STATUS "Anisotropic_geodesic: CGAL::CGAL_ImageIO not found: volume images (.inr, .hdr) cannot be read.")
endif()
# NIfTI volumes (.nii, .nii.gz) through libnifti (Debian: libnifti-dev, CMake package NIFTI).
# Not Debian's NIFTIConfig.cmake: in bookworm it names /usr/lib/libznz.so, which does not exist.
find_package(AG_NIfTI QUIET)   # cmake/FindAG_NIfTI.cmake
if(TARGET AG::NIfTI)
  target_link_libraries(Anisotropic_geodesic INTERFACE AG::NIfTI)
  target_compile_definitions(Anisotropic_geodesic INTERFACE CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI=1)
else()
  message(STATUS "Anisotropic_geodesic: libnifti not found (Debian: libnifti-dev): .nii volumes cannot be read.")
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL")
  install(DIRECTORY include/CGAL DESTINATION include FILES_MATCHING PATTERN "*.h")
endif()

# ---------------------------------------------------------------- sub-projects
# Each folder is optional, so that a partial tree still configures.
# The doc target is defined before the tests so that its check can be added.
if(AG_BUILD_TESTS OR AG_BUILD_EXAMPLES)
  enable_testing()   # examples are registered as tests too
endif()

if(AG_BUILD_EXAMPLES AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/examples/Anisotropic_geodesic/CMakeLists.txt")
  add_subdirectory(examples/Anisotropic_geodesic)
endif()

# The command line, with its tests (apps/anisotropic_geodesic/test) when AG_BUILD_TESTS is on.
if(AG_BUILD_APPS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/apps/anisotropic_geodesic/CMakeLists.txt")
  add_subdirectory(apps/anisotropic_geodesic)
endif()

if(AG_BUILD_DOC AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/doc/Anisotropic_geodesic/Doxyfile.in")
  include(AnisotropicGeodesicDoc)
endif()

if(AG_BUILD_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test/Anisotropic_geodesic/CMakeLists.txt")
  add_subdirectory(test/Anisotropic_geodesic)
endif()

# The fuzz harnesses' short run (fuzz/run_fuzzers.sh, with clang when installed).
# Off by default: building the five ASan harnesses with clang takes minutes that the default
# test run (CI: under 20 minutes on 2 cores) does not have; AG_WITH_FUZZ=1 scripts/install_dependencies.sh
# installs clang.
option(AG_FUZZ_SMOKE "Add CTest's fuzz_smoke (fuzz/run_fuzzers.sh 4: every harness for 4 s, needs clang)" OFF)
if(AG_BUILD_TESTS AND AG_FUZZ_SMOKE AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt")
  add_subdirectory(fuzz)
endif()

if(AG_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Anisotropic_geodesic/CMakeLists.txt")
  add_subdirectory(benchmark/Anisotropic_geodesic)
endif()

message(STATUS "Anisotropic_geodesic: build type ${CMAKE_BUILD_TYPE}; tests=${AG_BUILD_TESTS} "
               "examples=${AG_BUILD_EXAMPLES} apps=${AG_BUILD_APPS} benchmarks=${AG_BUILD_BENCHMARKS} doc=${AG_BUILD_DOC} "
               "sanitize=${AG_SANITIZE} werror=${AG_WERROR}")
