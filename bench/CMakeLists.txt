# Benchmarks (Google Benchmark): esoc-lam per scan, per stage and in sweeps,
# and the peers when found: PCL (libpcl-dev), OctoMap (liboctomap-dev) and
# Open3D (libopen3d-dev, registration only).
# bench/run.sh installs them, runs everything and writes bench/RESULTS.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "esoc-lam: Google Benchmark not found (libbenchmark-dev): no esoc-bench")
  return()
endif()

add_executable(esoc-bench main.cpp esoc_bench.cpp fixtures.cpp peers_bench.cpp registration_bench.cpp
  street_bench.cpp machine_bench.cpp)
target_link_libraries(esoc-bench PRIVATE esoc::opencl esoc::io esoc::sim esoc::eval benchmark::benchmark)
target_compile_definitions(esoc-bench PRIVATE ESOC_TEST_DATA="${ESOC_TEST_DATA}")

# VTK 9.1, which PCLConfig loads, names MPI::MPI_C (libvtk9-dev depends on
# an MPI) but does not find it in a C++-only project: find it first, in C.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
endif()
find_package(PCL 1.10 QUIET COMPONENTS common filters registration)
if(PCL_FOUND)
  message(STATUS "esoc-lam: PCL ${PCL_VERSION} found: VoxelGrid, GICP and NDT peers")
  target_include_directories(esoc-bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(esoc-bench PRIVATE ${PCL_LIBRARIES})
  target_compile_definitions(esoc-bench PRIVATE ESOC_HAVE_PCL)
  # GCC 12 sees Eigen's SSE load of a 3-vector in Eigen::umeyama, which PCL's
  # registration headers instantiate in this file, as out of bounds (Eigen
  # loads 4 floats of a padded packet): not this project's code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(registration_bench.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
  endif()
else()
  message(STATUS "esoc-lam: PCL not found (libpcl-dev): no VoxelGrid, GICP or NDT peers")
endif()

find_package(Open3D QUIET)
if(Open3D_FOUND)
  message(STATUS "esoc-lam: Open3D ${Open3D_VERSION} found: point-to-plane ICP peer")
  target_link_libraries(esoc-bench PRIVATE Open3D::Open3D)
  target_compile_definitions(esoc-bench PRIVATE ESOC_HAVE_OPEN3D)
else()
  message(STATUS "esoc-lam: Open3D not found (libopen3d-dev): no Open3D peer")
endif()

find_package(octomap QUIET)
if(octomap_FOUND)
  message(STATUS "esoc-lam: OctoMap ${octomap_VERSION} found: insertPointCloud peer")
  target_include_directories(esoc-bench PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(esoc-bench PRIVATE ${OCTOMAP_LIBRARIES})
  target_compile_definitions(esoc-bench PRIVATE ESOC_HAVE_OCTOMAP)
else()
  message(STATUS "esoc-lam: OctoMap not found (liboctomap-dev): no OctoMap peer")
endif()
