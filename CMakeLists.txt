cmake_minimum_required(VERSION 3.22)
project(FiberSPH LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# No fast-math anywhere: the CPU and GPU engines must agree.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(OpenMP REQUIRED)
find_package(pugixml REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

option(FIBERSPH_WITH_VTK "Build the VTK converter" ON)
option(FIBERSPH_WITH_CUDA "Build the CUDA engine where nvcc exists" ON)

include(CheckLanguage)
if(FIBERSPH_WITH_CUDA)
  check_language(CUDA)
endif()
if(FIBERSPH_WITH_CUDA AND CMAKE_CUDA_COMPILER)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)
  endif()
  enable_language(CUDA)
  set(CMAKE_CUDA_STANDARD 17)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
  set(CMAKE_CUDA_FLAGS_RELEASE "-O2")
  set(FIBERSPH_HAVE_CUDA ON)
else()
  set(FIBERSPH_HAVE_CUDA OFF)
endif()
message(STATUS "FiberSPH CUDA engine: ${FIBERSPH_HAVE_CUDA}")

# Everything that decides the results.
file(GLOB_RECURSE COMMON_SRC CONFIGURE_DEPENDS src_common/*.cpp)
add_library(fsph_common STATIC ${COMMON_SRC})
target_include_directories(fsph_common PUBLIC src_common)
target_link_libraries(fsph_common PUBLIC pugixml::pugixml nlohmann_json::nlohmann_json Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(fsph_common PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra>)

file(GLOB CPU_SRC CONFIGURE_DEPENDS src_cpu/*.cpp)
add_library(fsph_cpu STATIC ${CPU_SRC})
target_include_directories(fsph_cpu PUBLIC src_cpu)
target_link_libraries(fsph_cpu PUBLIC fsph_common)

add_subdirectory(src_gpu)

add_executable(fibersph app/fibersph_main.cpp)
target_link_libraries(fibersph PRIVATE fsph_cpu fsph_gpu_entry)

add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
include(cmake/orient_tool.cmake)
