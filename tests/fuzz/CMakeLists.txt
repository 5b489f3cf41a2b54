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
set(targets pcd kitti_bin poses world program_file cloud_layout cli_flags mcap cdr_message)
set(instrumented esoc_io esoc_cli_support esoc_ros2 esoc_mcap)  # esoc_mcap: the CDR reader
if(TARGET esoc_ros)  # the bag reader, when built with ROS
  list(APPEND targets bag bag_check ros_message)
  list(APPEND instrumented esoc_ros)
endif()
foreach(lib ${instrumented})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
set_property(SOURCE core/param_table.cpp opencl/program_file.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/host
             APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

add_library(esoc_pcd_mutator STATIC pcd_mutator.cpp)
target_compile_features(esoc_pcd_mutator PUBLIC cxx_std_17)

foreach(target ${targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE .)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  # The bags' seeds are made by scripts/fuzz.sh, not committed (16 KB and up).
  set(corpora "")
  foreach(dir seeds regressions)  # a target may have no crash found yet
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${target})
      list(APPEND corpora ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${target})
    endif()
  endforeach()
  add_test(NAME fuzz_${target}_regressions COMMAND fuzz_${target} -runs=0 ${corpora})
endforeach()
target_link_libraries(fuzz_pcd PRIVATE esoc::io esoc_pcd_mutator)
target_link_libraries(fuzz_kitti_bin PRIVATE esoc::io)
target_link_libraries(fuzz_poses PRIVATE esoc::io)
target_link_libraries(fuzz_world PRIVATE esoc::io)
target_link_libraries(fuzz_program_file PRIVATE esoc::opencl)
target_link_libraries(fuzz_cloud_layout PRIVATE esoc::io)
target_link_libraries(fuzz_cli_flags PRIVATE esoc::cli_support)
target_link_libraries(fuzz_mcap PRIVATE esoc::ros2)
target_link_libraries(fuzz_cdr_message PRIVATE esoc::ros2)
if(TARGET esoc_ros)
  target_link_libraries(fuzz_bag PRIVATE esoc::ros)
  target_link_libraries(fuzz_bag_check PRIVATE esoc::ros)
  target_link_libraries(fuzz_ros_message PRIVATE esoc::ros)
endif()
