// The odometry gate and the revisit rule (paper 4.2.2, semantics step 1).
#pragma once

#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"

namespace esoc {

// Unconverged: registration's pose for the scan is not one to map at
// (core/registration/result.hpp); the gate did not see the scan.
enum class Outcome { Init, Integrated, Revisit, Skipped, Unconverged };

const char* outcome_name(Outcome o);
// Whether a scan of this outcome ran the map's stages: init, integrated, revisit.
bool maps(Outcome o);

class Gate {
 public:
  explicit Gate(const GateParams& params);

  // Decides what the pipeline does with a scan taken at `pose`, and records
  // the decision: triggered poses become the map's frame.
  Outcome decide(const PlanarPose& pose);

  // The pose the map is expressed in (valid after the first decide).
  const PlanarPose& map_frame() const { return last_triggered_; }

 private:
  bool visited(const PlanarPose& pose) const;

  double translation_, rotation_rad_, revisit_;
  bool started_ = false;
  PlanarPose last_triggered_;
  std::vector<PlanarPose> integrated_;
};

}  // namespace esoc
