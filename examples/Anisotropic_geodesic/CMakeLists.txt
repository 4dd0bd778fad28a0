# Examples: every *.cpp directly in this folder is one program, run by CTest as
# example_<name>. (The command line is in apps/anisotropic_geodesic/.)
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
