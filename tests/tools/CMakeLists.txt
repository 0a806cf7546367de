# bench/slump_profile.py on synthetic piles of known shape (slump_profile_test.py), run by an
# interpreter with numpy: the system's first (a pyenv or venv python found first may lack it).
# Without one the test still runs, and fails.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(FIBERSPH_NUMPY_PYTHON "")
foreach(py /usr/bin/python3 ${Python3_EXECUTABLE})
  execute_process(COMMAND ${py} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(FIBERSPH_NUMPY_PYTHON ${py})
    break()
  endif()
endforeach()
if(NOT FIBERSPH_NUMPY_PYTHON)
  message(WARNING "no python3 with numpy: test tools_slump_profile will fail (scripts/install_deps.sh installs python3-numpy)")
  set(FIBERSPH_NUMPY_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME tools_slump_profile COMMAND ${FIBERSPH_NUMPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slump_profile_test.py)
set_tests_properties(tools_slump_profile PROPERTIES LABELS unit TIMEOUT 120)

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
