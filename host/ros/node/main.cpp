// esoc_lam_node: see mapping_node.hpp. Exit 2 on a bad parameter.
#include <ros/ros.h>

#include "ros/node/mapping_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "esoc_lam");
  ros::NodeHandle nh, private_nh("~");
  esoc::ros1::NodeOptions options;
  try {
    options = esoc::ros1::read_node_options(private_nh);
  } catch (const std::exception& e) {
    ROS_FATAL("esoc_lam: %s", e.what());
    return 2;
  }
  try {
    esoc::ros1::MappingNode node(nh, private_nh, options);
    ros::AsyncSpinner spinner(2);  // callbacks and the publish_map service; the worker maps
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("esoc_lam: %s", e.what());
    return 1;
  }
  return 0;
}
