#include "core/registration/point_choice.hpp"

#include <algorithm>
#include <cmath>

#include "common/esoc_hash.h"

namespace esoc {

RegistrationPoints choose_registration_points(const Params& params, const std::vector<float>& xyz) {
  const float range_sq = params.max_range_sq(), scale = params.scale_f();
  const std::int32_t floor = params.floor_fixed();
  std::vector<std::uint32_t> usable;  // decided once: the stride needs their count first
  usable.reserve(xyz.size() / 3);     // one allocation a scan, not one per doubling
  for (std::uint32_t i = 0; i < xyz.size() / 3; ++i) {
    const esoc_p3f p{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    if (esoc_hash_local_status(p, range_sq, scale, floor) == ESOC_POINT_VOXEL) usable.push_back(i);
  }
  const std::size_t stride = (usable.size() + params.registration_points - 1) / params.registration_points;
  RegistrationPoints out;
  out.xyz.reserve(3 * std::min<std::size_t>(usable.size(), params.registration_points));
  for (std::size_t k = 0; k < usable.size(); k += stride)
    out.xyz.insert(out.xyz.end(), &xyz[3 * usable[k]], &xyz[3 * usable[k] + 3]);
  double sq = 0;
  for (const float v : out.xyz) sq += static_cast<double>(v) * v;
  out.count = static_cast<std::uint32_t>(out.xyz.size() / 3);
  out.lever_arm_m = out.count > 0 ? std::sqrt(sq / out.count) : 0.0;
  return out;
}

}  // namespace esoc
