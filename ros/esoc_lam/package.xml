<?xml version="1.0"?>
<!-- A ROS package only so that roslaunch finds the node and this folder's
     files: CMake copies it to build/ros/esoc_lam with the built node beside
     (ROS_PACKAGE_PATH=build/ros; docs/ros.md). esoc-lam itself builds with
     CMake, not catkin. -->
<package format="2">
  <name>esoc_lam</name>
  <version>0.1.0</version>
  <description>esoc-lam's live LiDAR mapping node, its launch file and RViz view.</description>
  <maintainer email="esoc-lam@invalid">esoc-lam</maintainer>
  <license>GPL-2.0-or-later</license>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
