add_library(esoc_test_support STATIC support/support.cpp support/registration.cpp)
target_include_directories(esoc_test_support PUBLIC .)
target_link_libraries(esoc_test_support PUBLIC esoc::opencl esoc::io esoc::sim esoc::eval GTest::gtest
                      nlohmann_json::nlohmann_json esoc::lzf)
target_compile_definitions(esoc_test_support PUBLIC
  ESOC_TEST_DATA="${ESOC_TEST_DATA}"
  ESOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ESOC_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  ESOC_CLI="$<TARGET_FILE:esoc-lam>")

# One executable per concern; each test is registered with ctest by name.
foreach(name
    stages_match_reference_test
    gate_test
    transform_test
    pipeline_test
    pcd_test
    sequence_test
    real_data_test
    cli_test
    cli_outputs_test
    cli_bounds_test
    cli_kill_test
    cli_registration_test
    cli_sweeps_test
    cli_defaults_test
    param_table_test
    run_record_test
    render_test
    opencl_runtime_test
    eval_test
    accuracy_test
    hash_engine_test
    registration_test
    registration_step_test
    registration_loop_test
    registration_street_test
    registration_balm_test
    registration_convergence_test
    cloud_layout_test
    pose_track_test
    motion_prior_test
    live_pairing_test
    latency_histogram_test
    output_set_test
    elevation_test
    sensor_crop_test
    deskew_test
    platform_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE esoc_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The DE1-SoC model (board/de1soc/model).
add_executable(fpga_model_test fpga_model_test.cpp)
target_link_libraries(fpga_model_test PRIVATE esoc::fpga_model GTest::gtest_main)
gtest_discover_tests(fpga_model_test DISCOVERY_TIMEOUT 60)

# rosbag2 recordings: the fixtures, and SQLite to break one; the MCAP output.
if(TARGET esoc_ros2)
  find_package(SQLite3 REQUIRED)
  add_executable(rosbag2_test rosbag2_test.cpp)
  target_link_libraries(rosbag2_test PRIVATE esoc_test_support esoc::ros2 SQLite::SQLite3 GTest::gtest_main)
  gtest_discover_tests(rosbag2_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_executable(mcap_output_test mcap_output_test.cpp)
  target_link_libraries(mcap_output_test PRIVATE esoc_test_support esoc::ros2 GTest::gtest_main)  # its reader
  gtest_discover_tests(mcap_output_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_dependencies(rosbag2_test esoc-lam)
  add_dependencies(mcap_output_test esoc-lam)
endif()

# The command-line tests run the built binary.
foreach(name cli_test cli_outputs_test cli_bounds_test cli_kill_test cli_registration_test cli_defaults_test cli_sweeps_test
             registration_convergence_test)
  add_dependencies(${name} esoc-lam)
endforeach()

# The ROS parts (when built with ROS): bags written through the rosbag API.
if(ESOC_ROS)
  add_library(esoc_test_bags STATIC ros/bag_writer.cpp)
  target_include_directories(esoc_test_bags PUBLIC ros)
  target_link_libraries(esoc_test_bags PUBLIC esoc::ros esoc::io esoc_ros::bag)
  add_executable(ros_bag_test ros/bag_source_test.cpp)
  target_link_libraries(ros_bag_test PRIVATE esoc_test_bags esoc_test_support GTest::gtest_main)
  add_dependencies(ros_bag_test esoc-lam)
  gtest_discover_tests(ros_bag_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_executable(ros_bag_check_test ros/bag_check_test.cpp)
  target_link_libraries(ros_bag_check_test PRIVATE esoc_test_bags esoc_test_support GTest::gtest_main)
  add_dependencies(ros_bag_check_test esoc-lam)
  gtest_discover_tests(ros_bag_check_test DISCOVERY_TIMEOUT 60)
endif()
if(ESOC_ROS)
  add_executable(ros_live_test ros/live_node_test.cpp ros/ros_processes.cpp)
  target_link_libraries(ros_live_test PRIVATE esoc_test_bags esoc_test_support esoc_ros::node GTest::gtest_main)
  target_compile_definitions(ros_live_test PRIVATE ESOC_NODE="$<TARGET_FILE:esoc_lam_node>")
  add_dependencies(ros_live_test esoc-lam esoc_lam_node)
  # One master for the binary: the cases run in one process, in order.
  add_test(NAME ros_live_test COMMAND ros_live_test)
  # COST: the suite's longest test (its waits are real time) starts first on
  # a fresh build, which has no timings, instead of last, alone on a core.
  set_tests_properties(ros_live_test PROPERTIES TIMEOUT 600 COST 100)
endif()
if(ESOC_ROS)
  add_executable(esoc-write-bag ros/write_bag_main.cpp)
  target_link_libraries(esoc-write-bag PRIVATE esoc_test_bags esoc::cli_support)
endif()

# The fuzz targets (tests/fuzz), when asked for and the compiler is clang.
if(ESOC_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_subdirectory(fuzz)
  else()
    message(STATUS "ESOC_FUZZ: libFuzzer needs clang; the fuzz targets are not built")
  endif()
endif()
