# The algorithm (no I/O, no OpenCL): gate, motion, reference stages, pipeline.
add_library(esoc_core STATIC
  core/backend.cpp
  core/deskew.cpp
  core/elevation.cpp
  core/frame_tree.cpp
  core/gate.cpp
  core/hash_engine.cpp
  core/hash_tables.cpp
  core/latency_histogram.cpp
  core/live_pairing.cpp
  core/map_engine.cpp
  core/paper_backend.cpp
  core/paper_engine.cpp
  core/param_table.cpp
  core/params.cpp
  core/pipeline.cpp
  core/platform.cpp
  core/pose.cpp
  core/pose_track.cpp
  core/reference_backend.cpp
  core/reference_classify.cpp
  core/reference_stages.cpp
  core/sensor_crop.cpp
  core/sweep_deskew.cpp
  core/registration/aligner.cpp
  core/registration/gauss_newton.cpp
  core/registration/motion_prior.cpp
  core/registration/point_choice.cpp
  core/registration/registrar.cpp
  core/registration/search_distance.cpp
  core/registration/starts.cpp
  core/summary.cpp)
add_library(esoc::core ALIAS esoc_core)
target_include_directories(esoc_core PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_core PUBLIC esoc::point_headers Eigen3::Eigen)
target_compile_features(esoc_core PUBLIC cxx_std_17)
# The per-point decisions and the elevation correction vectorise once the
# compiler may if-convert float compares (no FP traps are ever enabled, so
# results are unchanged) and, with GCC, vectorise at any optimisation level
# that optimises at all (Clang's loop vectoriser is on from -O2).
set_source_files_properties(core/reference_classify.cpp core/elevation.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math>;$<$<CXX_COMPILER_ID:GNU>:-ftree-loop-vectorize;-fvect-cost-model=dynamic>")

# The OpenCL backends of both engines, the runtime wrapper, and the factory
# that names every backend.
add_library(esoc_opencl STATIC
  opencl/backend_factory.cpp
  opencl/cl_device.cpp
  opencl/cl_runtime.cpp
  opencl/opencl_hash_backend.cpp
  opencl/opencl_paper_backend.cpp
  opencl/program_cache.cpp
  opencl/program_file.cpp)
add_library(esoc::opencl ALIAS esoc_opencl)
target_include_directories(esoc_opencl PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_opencl PUBLIC esoc_core OpenCL::OpenCL PRIVATE esoc_kernel_source esoc_io)

# Top-down pictures of a map (pixels only; io/png writes them).
add_library(esoc_render STATIC render/legend.cpp render/raster.cpp)
add_library(esoc::render ALIAS esoc_render)
target_include_directories(esoc_render PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_render PUBLIC Eigen3::Eigen)
target_compile_features(esoc_render PUBLIC cxx_std_17)

# Point-cloud, pose and report files.
add_library(esoc_io STATIC
  io/atomic_file.cpp
  io/cloud_layout.cpp
  io/folder_source.cpp
  io/interrupt.cpp
  io/kitti_bin.cpp
  io/lzf.cpp
  io/output_set.cpp
  io/pcd.cpp
  io/png.cpp
  io/pose_pairing.cpp
  io/poses.cpp
  io/recorded_poses.cpp
  io/recorded_topics.cpp
  io/recording_source.cpp
  io/report.cpp
  io/run_record.cpp
  io/sequence.cpp
  io/text.cpp
  io/world_file.cpp)
add_library(esoc::io ALIAS esoc_io)
target_include_directories(esoc_io PUBLIC "${PROJECT_SOURCE_DIR}/host")
find_package(PNG REQUIRED)
target_link_libraries(esoc_io PUBLIC esoc::core esoc::sim esoc::render PRIVATE PNG::PNG esoc::lzf nlohmann_json::nlohmann_json)

# The simulator: the RS-16 in a furnished room, a 64-beam LiDAR on a street.
add_library(esoc_sim STATIC
  sim/odometry.cpp
  sim/lidar.cpp
  sim/street.cpp
  sim/trajectory.cpp
  sim/world.cpp)
add_library(esoc::sim ALIAS esoc_sim)
target_include_directories(esoc_sim PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_sim PUBLIC esoc::core)

# Map quality: error against the truth, coverage, the naive baseline.
find_package(nanoflann REQUIRED)
add_library(esoc_eval STATIC
  eval/camera_truth.cpp
  eval/evaluate.cpp
  eval/nearest.cpp
  eval/quality.cpp
  eval/reference.cpp
  eval/trajectory_error.cpp
  eval/voxel_grid.cpp)
add_library(esoc::eval ALIAS esoc_eval)
target_include_directories(esoc_eval PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_eval PUBLIC esoc::core esoc::sim PRIVATE nanoflann::nanoflann)

# ROS 1 (when found, cmake/FindRosPackages.cmake): the bag source and the
# message conversions the live node shares.
if(ESOC_ROS)
  add_library(esoc_ros STATIC ros/bag_check.cpp ros/bag_source.cpp ros/ros_messages.cpp ros/serialized_check.cpp)
  add_library(esoc::ros ALIAS esoc_ros)
  target_include_directories(esoc_ros PUBLIC "${PROJECT_SOURCE_DIR}/host")
  target_link_libraries(esoc_ros PUBLIC esoc::core esoc_ros::bag PRIVATE esoc::io)
endif()

# The run as a ROS 2 MCAP (map --mcap): CDR messages, zstd chunks, CRCs by
# libdeflate. No ROS 2 library is needed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
add_library(esoc_mcap STATIC ros2/cdr.cpp ros2/mcap_writer.cpp ros2/run_mcap.cpp ros2/run_messages.cpp)
add_library(esoc::mcap ALIAS esoc_mcap)
target_include_directories(esoc_mcap PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_mcap PUBLIC esoc::core PRIVATE PkgConfig::ZSTD PkgConfig::DEFLATE)

# ROS 2 recordings in (rosbag2: MCAP and SQLite files, metadata.yaml), no
# ROS 2 library needed either. Not in the cross build for the DE1-SoC:
# Debian's libyaml-cpp-dev is not multi-arch (its armhf copy would replace
# the build machine's).
if(CMAKE_CROSSCOMPILING)
  message(STATUS "esoc-lam: cross-compiling: no rosbag2 reader (libyaml-cpp-dev is not multi-arch)")
else()
  find_package(SQLite3 REQUIRED)
  find_package(yaml-cpp REQUIRED)
  pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
  add_library(esoc_ros2 STATIC
    ros2/bag_source.cpp
    ros2/mcap_reader.cpp
    ros2/mcap_storage.cpp
    ros2/messages.cpp
    ros2/recording.cpp
    ros2/sqlite_storage.cpp)
  add_library(esoc::ros2 ALIAS esoc_ros2)
  target_include_directories(esoc_ros2 PUBLIC "${PROJECT_SOURCE_DIR}/host")
  target_link_libraries(esoc_ros2 PUBLIC esoc::core esoc::io esoc::mcap
                        PRIVATE SQLite::SQLite3 yaml-cpp PkgConfig::ZSTD PkgConfig::LZ4 PkgConfig::DEFLATE)
endif()

# The application layer under the command line: inputs (folders, and bags
# when built with ROS), the outputs checked before any work, the run loop.
add_library(esoc_app STATIC
  app/input.cpp
  app/map_run.cpp
  app/outputs.cpp
  app/progress.cpp)
add_library(esoc::app ALIAS esoc_app)
target_include_directories(esoc_app PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_app PUBLIC esoc::core esoc::io esoc::opencl PRIVATE esoc::mcap)
if(TARGET esoc_ros2)
  target_link_libraries(esoc_app PRIVATE esoc::ros2)
  target_compile_definitions(esoc_app PRIVATE ESOC_HAVE_ROS2)
endif()
if(ESOC_ROS)
  target_link_libraries(esoc_app PRIVATE esoc::ros)
  target_compile_definitions(esoc_app PRIVATE ESOC_HAVE_ROS)
endif()

# Command-line plumbing shared by esoc-lam and board/de1soc's model.
add_library(esoc_cli_support STATIC
  cli/args.cpp
  cli/input_flags.cpp
  cli/params_flags.cpp)
add_library(esoc::cli_support ALIAS esoc_cli_support)
target_include_directories(esoc_cli_support PUBLIC "${PROJECT_SOURCE_DIR}/host")
target_link_libraries(esoc_cli_support PUBLIC esoc::app esoc::core esoc::io)

add_executable(esoc-lam
  cli/cmd_compile.cpp
  cli/cmd_devices.cpp
  cli/cmd_evaluate.cpp
  cli/cmd_map.cpp
  cli/cmd_render.cpp
  cli/cmd_simulate.cpp
  cli/main.cpp
  cli/usage.cpp)
target_link_libraries(esoc-lam PRIVATE esoc::cli_support esoc::opencl esoc::io esoc::sim esoc::eval
                      nlohmann_json::nlohmann_json)
install(TARGETS esoc-lam)

# The live mapping node (ROS 1), when ROS is found.
if(ESOC_ROS)
  add_executable(esoc_lam_node ros/node/main.cpp ros/node/mapping_node.cpp ros/node/master_watch.cpp)
  target_link_libraries(esoc_lam_node PRIVATE esoc::ros esoc::opencl esoc::io esoc_ros::node Threads::Threads)
  install(TARGETS esoc_lam_node)
  # A ROS package folder for roslaunch (ROS_PACKAGE_PATH=build/ros): the
  # launch file, the RViz view and the node beside them.
  set(pkg "${PROJECT_BINARY_DIR}/ros/esoc_lam")
  foreach(f package.xml launch/esoc_lam.launch rviz/esoc_lam.rviz)
    configure_file("${PROJECT_SOURCE_DIR}/ros/esoc_lam/${f}" "${pkg}/${f}" COPYONLY)
  endforeach()
  add_custom_command(TARGET esoc_lam_node POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink "$<TARGET_FILE:esoc_lam_node>" "${pkg}/esoc_lam_node")
endif()
