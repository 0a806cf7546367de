find_package(GTest REQUIRED)
include(GoogleTest)

# Fast host tests: physics functions, case reader, generation, snapshot I/O.
file(GLOB UNIT_SRC CONFIGURE_DEPENDS unit/*.cpp)
add_executable(fsph_unit_tests ${UNIT_SRC})
target_link_libraries(fsph_unit_tests PRIVATE fsph_cpu GTest::gtest_main)
target_compile_definitions(fsph_unit_tests PRIVATE
  FIBERSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FIBERSPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
# Some tests run the built executables.
add_dependencies(fsph_unit_tests fibersph fibersph-vtk)
gtest_discover_tests(fsph_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Validation runs: whole simulations against analytic and experimental references (minutes).
file(GLOB VALID_SRC CONFIGURE_DEPENDS validation/*.cpp)
if(VALID_SRC)
  add_executable(fsph_validation_tests ${VALID_SRC})
  target_link_libraries(fsph_validation_tests PRIVATE fsph_cpu fsph_measure GTest::gtest_main)
  target_compile_definitions(fsph_validation_tests PRIVATE
    FIBERSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FIBERSPH_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(fsph_validation_tests PROPERTIES LABELS long DISCOVERY_TIMEOUT 60)
endif()

# Device checks of the GPU's own arithmetic (skipped where no GPU is present; CI only compiles them).
if(FIBERSPH_HAVE_CUDA)
  file(GLOB GPU_TEST_SRC CONFIGURE_DEPENDS gpu/*.cu)
  add_executable(fsph_gpu_tests ${GPU_TEST_SRC})
  target_include_directories(fsph_gpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/src_common)
  target_link_libraries(fsph_gpu_tests PRIVATE GTest::gtest_main)
  gtest_discover_tests(fsph_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
endif()

# Post-processing scripts run end to end (ParaView rendering).
add_subdirectory(tools)
