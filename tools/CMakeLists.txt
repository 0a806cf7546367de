# Post-processing tools: fibersph-vtk converts snapshots to VTK PolyData and/or CSV.
add_executable(fibersph-vtk fibersph_vtk_main.cpp csv_writer.cpp series_writer.cpp)
target_link_libraries(fibersph-vtk PRIVATE fsph_common)

set(FIBERSPH_HAVE_VTK OFF)
if(FIBERSPH_WITH_VTK)
  # CommonMisc: vtkErrorCode, for messages naming the failure.
  find_package(VTK QUIET COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)
  if(VTK_FOUND)
    set(FIBERSPH_HAVE_VTK ON)
  endif()
endif()
message(STATUS "FiberSPH fibersph-vtk VTK output: ${FIBERSPH_HAVE_VTK}")

if(FIBERSPH_HAVE_VTK)
  # Only vtk_writer.cpp sees VTK headers: they are slow to compile.
  target_sources(fibersph-vtk PRIVATE vtk_writer.cpp)
  target_link_libraries(fibersph-vtk PRIVATE ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS fibersph-vtk MODULES ${VTK_LIBRARIES})
else()
  target_sources(fibersph-vtk PRIVATE vtk_writer_none.cpp)
endif()

# fibersph-measure: flow front, spread and orientation bands from snapshots (tests/unit/test_measure.cpp).
# The measurements are a library too: validation tests measure their runs with the same code.
add_library(fsph_measure STATIC fibersph_measure_front.cpp fibersph_measure_spread.cpp
            fibersph_measure_orient.cpp fibersph_measure_io.cpp)
target_include_directories(fsph_measure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsph_measure PUBLIC fsph_common)
add_executable(fibersph-measure fibersph_measure_main.cpp)
target_link_libraries(fibersph-measure PRIVATE fsph_measure)
# The unit tests run it; fsph_unit_tests is defined later (tests/), hence the deferred call.
function(fsph_measure_before_unit_tests)
  if(TARGET fsph_unit_tests)
    add_dependencies(fsph_unit_tests fibersph-measure)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fsph_measure_before_unit_tests)
