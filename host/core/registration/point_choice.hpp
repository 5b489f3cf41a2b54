// The points registration aligns (docs/registration.md, step 2): the scan's
// points in scope and above the floor, every k-th so that at most
// params.registration.points remain, and their lever arm.
#pragma once

#include <cstdint>
#include <vector>

#include "core/params.hpp"

namespace esoc {

struct RegistrationPoints {
  std::vector<float> xyz;  // packed, LiDAR frame
  std::uint32_t count = 0;
  // Their RMS range: a rotation is weighed as the displacement it makes there.
  double lever_arm_m = 0;
};

// `most`: RegistrationParams::points.
RegistrationPoints choose_registration_points(const ScanParams& scan, std::uint32_t most, const std::vector<float>& xyz);

}  // namespace esoc
