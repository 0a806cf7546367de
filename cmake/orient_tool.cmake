# fibersph-orient: the Folgar-Tucker orientation ODE at a point (header-only physics from
# src_common). Include from the top-level CMakeLists.txt after fsph_common is defined:
#   include(cmake/orient_tool.cmake)
add_executable(fibersph-orient ${PROJECT_SOURCE_DIR}/app/fibersph_orient_main.cpp)
target_link_libraries(fibersph-orient PRIVATE fsph_common)
# tests/unit/test_orientation.cpp runs it (and skips without it): build it with the tests.
if(TARGET fsph_unit_tests)
  add_dependencies(fsph_unit_tests fibersph-orient)
endif()
