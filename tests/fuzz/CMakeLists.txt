# libFuzzer targets, one per input format (clang, -DESOC_FUZZ=ON; CI builds
# them in the sanitizer build). scripts/fuzz.sh makes their seed corpora and
# runs them; ctest runs each once over its committed seeds and the inputs
# of every crash found (regressions/TARGET/).

# The instrumented libraries below link only with a sanitizer's runtime.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  message(FATAL_ERROR "ESOC_FUZZ needs -fsanitize=address,undefined in CMAKE_CXX_FLAGS (scripts/fuzz.sh sets it)")
endif()

# Coverage for libFuzzer where inputs are parsed (the I/O and command-line
# libraries, the parameter table, the program envelope), not in the
# algorithm the other tests run.
foreach(lib esoc_io esoc_cli_support)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
set_property(SOURCE core/param_table.cpp opencl/program_file.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/host
             APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

add_library(esoc_pcd_mutator STATIC pcd_mutator.cpp)
target_compile_features(esoc_pcd_mutator PUBLIC cxx_std_17)

foreach(target pcd kitti_bin poses world program_file cloud_layout cli_flags)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE .)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${target}_regressions
           COMMAND fuzz_${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
endforeach()
target_link_libraries(fuzz_pcd PRIVATE esoc::io esoc_pcd_mutator)
target_link_libraries(fuzz_kitti_bin PRIVATE esoc::io)
target_link_libraries(fuzz_poses PRIVATE esoc::io)
target_link_libraries(fuzz_world PRIVATE esoc::io)
target_link_libraries(fuzz_program_file PRIVATE esoc::opencl)
target_link_libraries(fuzz_cloud_layout PRIVATE esoc::io)
target_link_libraries(fuzz_cli_flags PRIVATE esoc::cli_support)
