#include "io/recording_source.hpp"

namespace esoc {

std::vector<std::pair<std::string, std::size_t>> RecordingSource::skipped() const {
  return {{"no_odometry_on_both_sides", counts().unbracketed}};
}

std::string RecordingSource::description(const char* kind, const std::string& imu_topic,
                                         const std::string& mount_from) const {
  const RecordingCounts& c = counts();
  std::string d = std::string(kind) + ", " + std::to_string(c.clouds) + " clouds on " + cloud_topic();
  if (odom_topic().empty()) d += ", no odometry";
  else d += ", " + std::to_string(c.odometry) + " odometry on " + odom_topic();
  if (!imu_topic.empty()) d += ", " + std::to_string(c.imu) + " IMU on " + imu_topic;
  if (!mount_from.empty()) d += "; mount: " + mount_from;
  d += "; skipped (no odometry on both sides) " + std::to_string(c.unbracketed);
  return d;
}

}  // namespace esoc
