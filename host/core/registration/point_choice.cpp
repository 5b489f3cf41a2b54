#include "core/registration/point_choice.hpp"

#include <algorithm>
#include <cmath>

#include "common/esoc_hash.h"

namespace esoc {

RegistrationPoints choose_registration_points(const ScanParams& scan, std::uint32_t most, const std::vector<float>& xyz) {
  const float range_sq = scan.max_range_sq(), scale = scan.scale_f();
  const std::int32_t floor = scan.floor_fixed();
  std::vector<std::uint32_t> usable;  // decided once: the stride needs their count first
  usable.reserve(xyz.size() / 3);     // one allocation a scan, not one per doubling
  for (std::uint32_t i = 0; i < xyz.size() / 3; ++i) {
    const esoc_p3f p{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    if (esoc_hash_local_status(p, range_sq, scale, floor) == ESOC_POINT_VOXEL) usable.push_back(i);
  }
  const std::size_t stride = (usable.size() + most - 1) / most;
  RegistrationPoints out;
  out.xyz.reserve(3 * std::min<std::size_t>(usable.size(), most));
  for (std::size_t k = 0; k < usable.size(); k += stride)
    out.xyz.insert(out.xyz.end(), &xyz[3 * usable[k]], &xyz[3 * usable[k] + 3]);
  double sq = 0;
  for (const float v : out.xyz) sq += static_cast<double>(v) * v;
  out.count = static_cast<std::uint32_t>(out.xyz.size() / 3);
  out.lever_arm_m = out.count > 0 ? std::sqrt(sq / out.count) : 0.0;
  return out;
}

}  // namespace esoc
