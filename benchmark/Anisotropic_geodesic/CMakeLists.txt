# Google Benchmark programs: one executable per bench_*.cpp (each provides its
# own BENCHMARK_MAIN()). Built only with -DAG_BUILD_BENCHMARKS=ON; not run by CTest.
if(NOT AG_BUILD_BENCHMARKS)
  return()
endif()

find_package(benchmark REQUIRED)

file(GLOB AG_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
list(SORT AG_BENCH_SOURCES)

foreach(_src IN LISTS AG_BENCH_SOURCES)
  get_filename_component(_name "${_src}" NAME_WE)
  add_executable(${_name} "${_src}")
  target_link_libraries(${_name} PRIVATE CGAL::Anisotropic_geodesic benchmark::benchmark)
  target_compile_definitions(${_name} PRIVATE AG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  ag_configure_target(${_name})
endforeach()
