# Benchmarks (Google Benchmark): esoc-lam per scan, per stage and in sweeps,
# and the peers when found: PCL (libpcl-dev) and OctoMap (liboctomap-dev).
# bench/run.sh installs them, runs everything and writes bench/RESULTS.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "esoc-lam: Google Benchmark not found (libbenchmark-dev): no esoc-bench")
  return()
endif()

add_executable(esoc-bench main.cpp esoc_bench.cpp fixtures.cpp peers_bench.cpp)
target_link_libraries(esoc-bench PRIVATE esoc::opencl esoc::io esoc::sim esoc::eval benchmark::benchmark)
target_include_directories(esoc-bench PRIVATE "${PROJECT_SOURCE_DIR}/host/eval")
target_compile_definitions(esoc-bench PRIVATE ESOC_TEST_DATA="${ESOC_TEST_DATA}")

find_package(PCL 1.10 QUIET COMPONENTS common filters)
if(PCL_FOUND)
  message(STATUS "esoc-lam: PCL ${PCL_VERSION} found: VoxelGrid peers")
  target_include_directories(esoc-bench PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(esoc-bench PRIVATE ${PCL_LIBRARIES})
  target_compile_definitions(esoc-bench PRIVATE ESOC_HAVE_PCL)
else()
  message(STATUS "esoc-lam: PCL not found (libpcl-dev): no VoxelGrid peers")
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
