# The stages as Intel HLS components. Without i++ they compile with g++
# through shim/HLS/hls.h and run in the testbench against the reference; with
# i++ (found on PATH or under HLS_ROOT) the target esoc_hls_cyclonev builds the
# components and the testbench for the Cyclone V.

# One library of components per capacity set: the paper's, and small ones
# that overflow every capacity in the testbench.
function(esoc_hls_components name)
  add_library(${name} STATIC components.cpp hls_backend.cpp)
  target_include_directories(${name} PUBLIC . shim)
  target_compile_definitions(${name} PUBLIC ${ARGN})
  target_link_libraries(${name} PUBLIC esoc::core)
endfunction()
esoc_hls_components(esoc_hls_paper)
esoc_hls_components(esoc_hls_small ESOC_INPUT_CAP=1000u ESOC_QUAD_CAP=100u ESOC_VOXEL_CAP=20u ESOC_MAP_CAP=300u)

if(ESOC_BUILD_TESTS)
  foreach(caps paper small)
    add_executable(hls_testbench_${caps} testbench.cpp)
    target_link_libraries(hls_testbench_${caps} PRIVATE esoc_hls_${caps} esoc_test_support GTest::gtest_main)
    gtest_discover_tests(hls_testbench_${caps} TEST_PREFIX "${caps}." DISCOVERY_TIMEOUT 60)
  endforeach()
endif()

find_program(ESOC_IPP i++ HINTS "$ENV{HLS_ROOT}/bin")
if(ESOC_IPP)
  message(STATUS "esoc-lam: i++ found at ${ESOC_IPP}: target esoc_hls_cyclonev")
  # i++ compiles the components for the FPGA and the testbench for x86 with
  # a co-simulation of the generated RTL (ModelSim); it uses its own HLS/hls.h.
  add_custom_target(esoc_hls_cyclonev
    COMMAND ${ESOC_IPP} -march=CycloneV --fpc --clock 50MHz -I${CMAKE_CURRENT_SOURCE_DIR}
            -I${PROJECT_SOURCE_DIR}/kernels/common
            ${CMAKE_CURRENT_SOURCE_DIR}/components.cpp -o esoc_hls_cyclonev
    VERBATIM COMMENT "i++: HLS components for the Cyclone V")
else()
  message(STATUS "esoc-lam: i++ (Intel HLS Compiler) not found: the HLS components build with g++ through hls/shim")
endif()
