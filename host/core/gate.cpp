#include "core/gate.hpp"

#include <cmath>

namespace esoc {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Init: return "init";
    case Outcome::Integrated: return "integrated";
    case Outcome::Revisit: return "revisit";
    case Outcome::Skipped: return "skipped";
    case Outcome::Unconverged: return "unconverged";
  }
  return "unknown";
}

bool maps(Outcome o) { return o == Outcome::Init || o == Outcome::Integrated || o == Outcome::Revisit; }

Gate::Gate(const GateParams& params)
    : translation_(params.translation_m),
      rotation_rad_(params.rotation_deg * M_PI / 180.0),
      revisit_(params.revisit_m) {}

bool Gate::visited(const PlanarPose& pose) const {
  for (const auto& p : integrated_)
    if (std::fabs(pose.x - p.x) <= revisit_ && std::fabs(pose.y - p.y) <= revisit_) return true;
  return false;
}

Outcome Gate::decide(const PlanarPose& pose) {
  if (!started_) {
    started_ = true;
    last_triggered_ = pose;
    integrated_.push_back(pose);
    return Outcome::Init;
  }
  const bool triggered = std::fabs(pose.x - last_triggered_.x) >= translation_ ||
                         std::fabs(pose.y - last_triggered_.y) >= translation_ ||
                         std::fabs(wrap_angle(pose.yaw - last_triggered_.yaw)) >= rotation_rad_;
  if (!triggered) return Outcome::Skipped;
  last_triggered_ = pose;
  if (visited(pose)) return Outcome::Revisit;
  integrated_.push_back(pose);
  return Outcome::Integrated;
}

}  // namespace esoc
