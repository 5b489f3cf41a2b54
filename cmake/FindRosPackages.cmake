# ROS 1 (Debian 12's ros_comm 1.15) for the bag source and the live node,
# when its packages are present; esoc-lam builds without them (ESOC_ROS off).
# Through pkg-config rather than find_package(catkin ...): catkin's CMake
# set-up sets BUILD_SHARED_LIBS and adds targets of its own.
#
# esoc_ros::bag   reading and writing bags (rosbag_storage and the messages)
# esoc_ros::node  roscpp, tf2_ros and the messages
option(ESOC_WITH_ROS "Build the ROS bag source and the esoc_lam_node when ROS 1 is found" ON)
set(ESOC_ROS OFF)
if(ESOC_WITH_ROS AND NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(ESOC_ROS_NODE QUIET IMPORTED_TARGET
      roscpp tf2_ros sensor_msgs nav_msgs tf2_msgs diagnostic_msgs std_srvs)
    # rosbag_storage's .pc requires pluginlib, which has none: by hand. Its
    # bag.h includes pluginlib, class_loader and the ROS 2 utility headers
    # that Debian installs one folder deeper.
    find_path(ESOC_ROSBAG_INCLUDE rosbag/bag.h)
    find_library(ESOC_ROSBAG_LIBRARY rosbag_storage)
    find_path(ESOC_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
    find_path(ESOC_CLASS_LOADER_INCLUDE class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
    find_path(ESOC_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
    find_path(ESOC_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils)
    find_path(ESOC_AMENT_INDEX_INCLUDE ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp)
    # roslz4 and bz2: bag_check decompresses chunks as rosbag does.
    foreach(lib roscpp_serialization rostime cpp_common console_bridge boost_filesystem class_loader roslz4 bz2)
      find_library(ESOC_ROSBAG_DEP_${lib} ${lib})
      list(APPEND ESOC_ROSBAG_DEPS ESOC_ROSBAG_DEP_${lib})
    endforeach()
    set(missing "")
    foreach(v ESOC_ROS_NODE_FOUND ESOC_ROSBAG_INCLUDE ESOC_ROSBAG_LIBRARY ESOC_PLUGINLIB_INCLUDE
              ESOC_CLASS_LOADER_INCLUDE ESOC_RCPPUTILS_INCLUDE ESOC_RCUTILS_INCLUDE ESOC_AMENT_INDEX_INCLUDE
              ${ESOC_ROSBAG_DEPS})
      if(NOT ${v})
        list(APPEND missing ${v})
      endif()
    endforeach()
    if(NOT missing)
      set(ESOC_ROS ON)
      add_library(esoc_ros_bag_deps INTERFACE)
      target_include_directories(esoc_ros_bag_deps SYSTEM INTERFACE
        ${ESOC_ROSBAG_INCLUDE} ${ESOC_PLUGINLIB_INCLUDE} ${ESOC_CLASS_LOADER_INCLUDE} ${ESOC_RCPPUTILS_INCLUDE}
        ${ESOC_RCUTILS_INCLUDE} ${ESOC_AMENT_INDEX_INCLUDE})
      set(dep_libs "")
      foreach(v ${ESOC_ROSBAG_DEPS})
        list(APPEND dep_libs ${${v}})
      endforeach()
      target_link_libraries(esoc_ros_bag_deps INTERFACE ${ESOC_ROSBAG_LIBRARY} ${dep_libs})
      add_library(esoc_ros::bag ALIAS esoc_ros_bag_deps)
      add_library(esoc_ros::node ALIAS PkgConfig::ESOC_ROS_NODE)
    endif()
  endif()
endif()
if(ESOC_ROS)
  message(STATUS "esoc-lam: ROS 1 found: building --bag and esoc_lam_node")
elseif(CMAKE_CROSSCOMPILING)
  message(STATUS "esoc-lam: cross-compiling: no ROS parts (--bag, esoc_lam_node)")
elseif(NOT ESOC_WITH_ROS)
  message(STATUS "esoc-lam: ESOC_WITH_ROS off: no ROS parts (--bag, esoc_lam_node)")
else()
  message(STATUS "esoc-lam: ROS 1 not found (${missing}): no --bag, no esoc_lam_node (scripts/install-deps.sh --ros installs it)")
endif()
