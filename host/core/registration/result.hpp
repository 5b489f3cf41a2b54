// What registration says of one scan: the pose it stands behind (or the
// prior it kept, and why), and how it got there.
#pragma once

#include <cstdint>

#include "core/pose.hpp"

namespace esoc {

// The fall-back of a scan with no map to align to (the first): its pose is
// the map's origin, not a guess to warn of.
constexpr const char* kEmptyMapFallback = "empty map";

// Whether an aligned scan's pose is one to map at.
enum class Convergence {
  Converged,       // the stop test met, the residual like the recent scans'
  IterationBound,  // ran to the iteration bound without meeting the stop test
  WorseResidual,   // converged, with a residual clearly worse than the recent scans'
};
// "iteration bound", "residual"; nullptr for Converged.
const char* unconverged_name(Convergence c);

struct RegistrationResult {
  bool ran = false;              // registration was on for this scan
  Pose3 pose = Pose3::Identity();  // registered, or the prior when it fell back
  const char* fallback = nullptr;  // why the prior was kept; nullptr when aligned
  // Aligned, but not a pose to map at unless Converged: the pose is the
  // best known, and the scan is not mapped.
  Convergence convergence = Convergence::Converged;
  bool odometry_jump = false;      // the prior ignored the odometry's step (longer than --odometry-jump)
  bool other_start = false;        // with no motion known, aligned from a start a search's reach off the prior
  std::uint32_t points = 0;       // scan points aligned (choose_registration_points)
  std::uint32_t iterations = 0;
  std::uint32_t correspondences = 0;  // at the last iteration
  std::uint32_t held = 0;             // directions the geometry left to the prior, last iteration
  std::uint32_t weighed = 0;          // directions weighed against the prior's error, last iteration
  double residual_m = 0;              // weighted RMS point-to-plane residual, last iteration
  double max_distance_m = 0;          // the correspondence distance used
  double correction_m = 0, correction_deg = 0;  // of the result against the prior
};

}  // namespace esoc
