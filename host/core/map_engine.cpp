#include "core/map_engine.hpp"

namespace esoc {

std::vector<float> transform_points(const std::vector<float>& xyz, const Pose3& pose) {
  std::vector<float> out(xyz.size());
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const Eigen::Vector3d p = pose * Eigen::Vector3d(xyz[i], xyz[i + 1], xyz[i + 2]);
    out[i] = static_cast<float>(p.x());
    out[i + 1] = static_cast<float>(p.y());
    out[i + 2] = static_cast<float>(p.z());
  }
  return out;
}

}  // namespace esoc
