// Fixed transforms between named frames (a bag's /tf_static, REP 105): each
// child's pose in its parent, and the pose of one frame in another found by
// walking up from it. Used to find the LiDAR's mounting on the robot.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "core/pose.hpp"

namespace esoc {

class FrameTree {
 public:
  // parent_T_child; a later transform of the same child replaces the earlier.
  void add(const std::string& parent, const std::string& child, const Pose3& parent_T_child);

  // ancestor_T_frame when `ancestor` is `frame` or one of its ancestors.
  std::optional<Pose3> find(const std::string& ancestor, const std::string& frame) const;

 private:
  std::map<std::string, std::pair<std::string, Pose3>> parent_;  // child -> (parent, parent_T_child)
};

}  // namespace esoc
