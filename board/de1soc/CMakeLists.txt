# The DE1-SoC (Cyclone V 5CSEMA5F31C6) build of the kernels with the Intel FPGA
# SDK for OpenCL 18.1 Standard and the de1soc_sharedonly BSP. Enabled only when
# the SDK is found (INTELFPGAOCLSDKROOT set and aoc on PATH):
#   esoc_aocx_emulator  aoc -march=emulator: the x86 emulator, also run by ctest
#   esoc_aoc_report     aoc -rtl -report: RTL and the HTML area/loop report (minutes)
#   esoc_aocx           aoc: the hardware bitstream esoc_lam.aocx (hours)
# for the paper engine's program (kernels/paper/), and esoc_hash_aocx_emulator,
# esoc_hash_aoc_report, esoc_hash_aocx (esoc_hash.aocx) for the hash engine's
# (kernels/hash/; neither verified here).
# The capacities are baked into a program; the host checks them when it loads it.

# The resource budget and cycle model: plain C++, built and tested everywhere.
add_library(esoc_fpga_model STATIC model/cycles.cpp model/resources.cpp)
add_library(esoc::fpga_model ALIAS esoc_fpga_model)
target_include_directories(esoc_fpga_model PUBLIC model)
target_link_libraries(esoc_fpga_model PUBLIC esoc::core)
add_executable(esoc-fpga-model model/main.cpp)
target_link_libraries(esoc-fpga-model PRIVATE esoc::fpga_model esoc::cli_support esoc::opencl esoc::io)
if(ESOC_BUILD_TESTS)
  # The paper's configuration and the hash program must fit the Cyclone V; a
  # doubled map must not.
  add_test(NAME Board.PaperConfigurationFitsTheCycloneV COMMAND esoc-fpga-model budget)
  add_test(NAME Board.HashProgramFitsTheCycloneV COMMAND esoc-fpga-model budget --engine hash)
  add_test(NAME Board.DoubledMapDoesNotFit COMMAND esoc-fpga-model budget --map-capacity 32768)
  set_tests_properties(Board.DoubledMapDoesNotFit PROPERTIES WILL_FAIL TRUE)
endif()

set(ESOC_AOC_BOARD "de1soc_sharedonly" CACHE STRING "aoc -board= for the DE1-SoC")
find_program(ESOC_AOC aoc HINTS "$ENV{INTELFPGAOCLSDKROOT}/bin")
if(NOT DEFINED ENV{INTELFPGAOCLSDKROOT} OR NOT ESOC_AOC)
  message(STATUS "esoc-lam: Intel FPGA SDK for OpenCL not found (INTELFPGAOCLSDKROOT unset or no aoc on PATH): "
                 "the DE1-SoC targets esoc_aocx_emulator, esoc_aoc_report and esoc_aocx are not available")
  return()
endif()
message(STATUS "esoc-lam: aoc found at ${ESOC_AOC}; board ${ESOC_AOC_BOARD}")

set(kernels "${PROJECT_SOURCE_DIR}/kernels")
# The paper's capacities unless configured otherwise; no -fp-relaxed or -fpc,
# which would reorder or fuse float operations and break bit-exactness.
# The host's default capacities (the root CMakeLists.txt), so that a
# bitstream takes the parameters a run has without capacity flags.
set(ESOC_AOC_CAPACITIES -DESOC_INPUT_CAP=${ESOC_INPUT_CAPACITY}u -DESOC_QUAD_CAP=${ESOC_QUADRANT_CAPACITY}u
    -DESOC_VOXEL_CAP=${ESOC_VOXEL_CAPACITY}u -DESOC_MAP_CAP=${ESOC_MAP_CAPACITY}u)
# The hash engine's (input = raw capacity).
set(ESOC_AOC_HASH_CAPACITIES -DESOC_INPUT_CAP=${ESOC_RAW_CAPACITY}u -DESOC_QUAD_CAP=${ESOC_QUADRANT_CAPACITY}u
    -DESOC_VOXEL_CAP=${ESOC_VOXEL_CAPACITY}u -DESOC_MAP_CAP=${ESOC_HASH_MAP_CAPACITY}u)

# Emulator, report and hardware targets of one program: paper (esoc_aocx,
# esoc_aoc_report, esoc_aocx_emulator, as before) or hash (esoc_hash_aocx, ...).
function(esoc_aoc_targets program prefix capacities sources)
  set(common "-I${kernels}" ${capacities} -board=${ESOC_AOC_BOARD} "${kernels}/${program}/${program}.cl")
  add_custom_command(OUTPUT ${prefix}_emulator.aocx
    COMMAND ${ESOC_AOC} -march=emulator ${common} -o ${prefix}_emulator.aocx
    DEPENDS ${sources} VERBATIM COMMENT "aoc: ${program} program, emulator build")
  set(target_prefix esoc)
  if(NOT program STREQUAL "paper")
    set(target_prefix esoc_${program})
  endif()
  if(ESOC_BUILD_TESTS AND program STREQUAL "paper")
    add_custom_target(${target_prefix}_aocx_emulator ALL DEPENDS ${prefix}_emulator.aocx)  # the emulator test needs it
  else()
    add_custom_target(${target_prefix}_aocx_emulator DEPENDS ${prefix}_emulator.aocx)
  endif()
  add_custom_target(${target_prefix}_aoc_report
    COMMAND ${ESOC_AOC} -rtl -report ${common} -o ${prefix}_report.aocr
    DEPENDS ${sources} VERBATIM COMMENT "aoc: ${program} program, RTL and report (${prefix}_report/reports/report.html)")
  add_custom_command(OUTPUT ${prefix}.aocx
    COMMAND ${ESOC_AOC} -report ${common} -o ${prefix}.aocx
    DEPENDS ${sources} VERBATIM COMMENT "aoc: ${program} program, hardware build for ${ESOC_AOC_BOARD} (hours)")
  add_custom_target(${target_prefix}_aocx DEPENDS ${prefix}.aocx)
endfunction()
esoc_aoc_targets(paper esoc_lam "${ESOC_AOC_CAPACITIES}" "${ESOC_PAPER_KERNEL_SOURCES}")
esoc_aoc_targets(hash esoc_hash "${ESOC_AOC_HASH_CAPACITIES}" "${ESOC_HASH_KERNEL_SOURCES}")

if(ESOC_BUILD_TESTS)
  # The emulated kernels against the reference, on a simulated sequence.
  add_test(NAME Board.EmulatorMapEqualsReference
    COMMAND "${CMAKE_COMMAND}" -DLAM=$<TARGET_FILE:esoc-lam> -DAOCX=${CMAKE_CURRENT_BINARY_DIR}/esoc_lam_emulator.aocx
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/emulator-check -P "${CMAKE_CURRENT_SOURCE_DIR}/emulator_check.cmake")
  set_tests_properties(Board.EmulatorMapEqualsReference PROPERTIES
    ENVIRONMENT "CL_CONTEXT_EMULATOR_DEVICE_INTELFPGA=1")
endif()
