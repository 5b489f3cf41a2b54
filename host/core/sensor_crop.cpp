#include "core/sensor_crop.hpp"

#include <cmath>
#include <stdexcept>

#include "core/elevation.hpp"

namespace esoc {

bool crops(const ScanParams& scan) { return scan.min_range_m > 0 || scan.has_self_box; }

bool prepares(const ScanParams& scan) { return scan.elevation_correction_deg != 0 || crops(scan); }

CropCounts prepare_scan(std::vector<float>& xyz, const ScanParams& scan, std::vector<float>* along) {
  if (scan.elevation_correction_deg != 0) correct_elevation(xyz, scan.elevation_correction_deg);
  return crops(scan) ? crop_sensor_returns(xyz, scan, along) : CropCounts{};
}

CropCounts crop_sensor_returns(std::vector<float>& xyz, const ScanParams& scan, std::vector<float>* along) {
  if (along && along->size() != xyz.size() / 3) throw std::invalid_argument("crop_sensor_returns: a value per point is needed");
  CropCounts counts;
  const double min_sq = scan.min_range_m * scan.min_range_m;
  const std::array<double, 6>& b = scan.self_box;
  std::size_t out = 0;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const double x = xyz[i], y = xyz[i + 1], z = xyz[i + 2];
    const bool finite = std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
    if (finite && x * x + y * y + z * z < min_sq) {
      ++counts.blind_zone;
      continue;
    }
    if (finite && scan.has_self_box && x >= b[0] && y >= b[1] && z >= b[2] && x <= b[3] && y <= b[4] && z <= b[5]) {
      ++counts.self_box;
      continue;
    }
    xyz[out] = xyz[i], xyz[out + 1] = xyz[i + 1], xyz[out + 2] = xyz[i + 2];
    if (along) (*along)[out / 3] = (*along)[i / 3];
    out += 3;
  }
  xyz.resize(out);
  if (along) along->resize(out / 3);
  return counts;
}

}  // namespace esoc
