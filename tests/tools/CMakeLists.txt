# tools/fibersph_render_orient.py end to end (render_orient_test.py): a short fibre run,
# fibersph-vtk, pvpython renders, PNG checks. Without pvpython the test is still registered and
# fails, so that a machine missing ParaView never passes it silently; -DFIBERSPH_TEST_RENDER=OFF
# leaves it out on a machine deliberately built without ParaView.
option(FIBERSPH_TEST_RENDER "Test the ParaView renderer (needs pvpython and Xvfb)" ON)
if(NOT FIBERSPH_TEST_RENDER)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(FIBERSPH_PVPYTHON AND NOT EXISTS "${FIBERSPH_PVPYTHON}")
  unset(FIBERSPH_PVPYTHON CACHE)  # removed since the last configure: look again
endif()
find_program(FIBERSPH_PVPYTHON pvpython)
if(NOT FIBERSPH_PVPYTHON)
  message(WARNING "pvpython not found: test tools_render_orient will fail "
                  "(scripts/install_deps.sh installs paraview; -DFIBERSPH_TEST_RENDER=OFF skips it)")
  set(FIBERSPH_PVPYTHON "")
endif()
add_test(NAME tools_render_orient
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/render_orient_test.py
                 --pvpython "${FIBERSPH_PVPYTHON}" --bin ${CMAKE_BINARY_DIR}/bin --source ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_render_orient PROPERTIES LABELS unit TIMEOUT 120)
