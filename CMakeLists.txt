cmake_minimum_required(VERSION 3.16)
project(esoc_lam VERSION 0.1.0 LANGUAGES CXX)

# Options default on for the main project, off when included by another.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(ESOC_MAIN_PROJECT ON)
else()
  set(ESOC_MAIN_PROJECT OFF)
endif()
option(ESOC_BUILD_TESTS "Build the esoc-lam tests" ${ESOC_MAIN_PROJECT})
option(ESOC_FUZZ "Build the libFuzzer targets (tests/fuzz; clang only)" OFF)
# The recorded data the tests, the benchmarks and the accuracy script read.
set(ESOC_TEST_DATA "${PROJECT_SOURCE_DIR}/tests/data")

include(cmake/Warnings.cmake)

find_package(OpenCL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# The JSON report and quality files (and the tests that read them back):
# nlohmann-json escapes strings and formats numbers exactly, which a
# hand-written writer got right only by care.
find_package(nlohmann_json 3 REQUIRED)
# LZF for PCD's binary_compressed: liblzf (Debian liblzf-dev), the library
# PCL's files are compressed with. No CMake package: an imported target here.
find_path(LZF_INCLUDE_DIR lzf.h PATH_SUFFIXES liblzf)
find_library(LZF_LIBRARY lzf)
if(NOT LZF_INCLUDE_DIR OR NOT LZF_LIBRARY)
  message(FATAL_ERROR "esoc-lam: liblzf not found (Debian liblzf-dev; scripts/install-deps.sh installs it)")
endif()
add_library(esoc_lzf INTERFACE)
target_include_directories(esoc_lzf INTERFACE "${LZF_INCLUDE_DIR}")
target_link_libraries(esoc_lzf INTERFACE "${LZF_LIBRARY}")
add_library(esoc::lzf ALIAS esoc_lzf)

include(cmake/FindRosPackages.cmake)

# The default capacities, in one place: the host's parameter defaults
# (core/params.hpp), the HLS components and the aoc targets all read the
# header made from these. The hash engine takes the raw capacity after the
# scope limiter (no decimation) and its own map capacity.
set(ESOC_RAW_CAPACITY 262144 CACHE STRING "points of one raw scan")
set(ESOC_INPUT_CAPACITY 16384 CACHE STRING "paper engine: points after the scope limiter (4.3)")
set(ESOC_QUADRANT_CAPACITY 2048 CACHE STRING "paper engine: points per quadrant")
set(ESOC_VOXEL_CAPACITY 256 CACHE STRING "paper engine: voxels per quadrant")
set(ESOC_MAP_CAPACITY 16384 CACHE STRING "paper engine: map points")
set(ESOC_HASH_MAP_CAPACITY 2097152 CACHE STRING "hash engine: map voxels")
configure_file(cmake/esoc_capacities.h.in "${PROJECT_BINARY_DIR}/generated/esoc_capacities.h" @ONLY)

add_subdirectory(kernels)
add_subdirectory(host)

if(ESOC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
add_subdirectory(board/de1soc)
if(ESOC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(hls)
option(ESOC_BUILD_BENCHMARKS "Build esoc-bench (Google Benchmark)" ${ESOC_MAIN_PROJECT})
if(ESOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
esoc_warnings_for_targets("${PROJECT_SOURCE_DIR}")
