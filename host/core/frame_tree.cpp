#include "core/frame_tree.hpp"

namespace esoc {

void FrameTree::add(const std::string& parent, const std::string& child, const Pose3& parent_T_child) {
  parent_[child] = {parent, parent_T_child};
}

std::optional<Pose3> FrameTree::find(const std::string& ancestor, const std::string& frame) const {
  Pose3 pose = Pose3::Identity();  // ancestor-so-far_T_frame
  std::string at = frame;
  for (std::size_t depth = 0; depth <= parent_.size(); ++depth) {  // bounded: a cycle ends the walk
    if (at == ancestor) return pose;
    const auto up = parent_.find(at);
    if (up == parent_.end()) return std::nullopt;
    pose = up->second.second * pose;
    at = up->second.first;
  }
  return std::nullopt;
}

}  // namespace esoc
