#include "core/registration/search_distance.hpp"

#include <algorithm>
#include <cmath>

namespace esoc {

// Not below the flag, nor below a voxel side, the planes' scale
// (docs/registration.md, step 3, has the street that needs it).
SearchDistance::SearchDistance(const RegistrationParams& registration, const HashParams& hash)
    : least_(std::max(registration.distance_m, hash.leaf_m)),
      most_(2.0 * hash.leaf_m),
      odometry_error_(registration.odometry_error) {}

double SearchDistance::for_prior(PriorSource source) const {
  if (source == PriorSource::None) return most_;  // a car may have moved a metre
  if (deviations_ == 0) return least_;
  return std::clamp(3.0 * sigma(), least_, most_);
}

double SearchDistance::for_prior(const Prior& prior, double lever_arm_m) const {
  const double d = for_prior(prior.source);
  if (prior.source != PriorSource::Odometry) return d;
  return std::clamp(std::max(d, odometry_error_m(prior, lever_arm_m)), least_, most_);
}

double SearchDistance::odometry_error_m(const Prior& prior, double lever_arm_m) const {
  return odometry_error_ * (prior.travelled_m + prior.turned_rad * lever_arm_m);
}

bool SearchDistance::may_exceed_reach(const Prior& prior, double lever_arm_m) const {
  // A car's brisk acceleration or braking, m/s^2.
  constexpr double kAcceleration = 3.0;
  if (prior.source == PriorSource::None) return true;
  if (prior.source == PriorSource::Odometry && odometry_error_m(prior, lever_arm_m) > most_) return true;
  if (deviations_ > 0) return 3.0 * sigma() > most_;
  return prior.source == PriorSource::Motion && std::isfinite(prior.dt_s) &&
         kAcceleration * prior.dt_s * prior.dt_s > most_;
}

double SearchDistance::sigma() const { return deviations_ > 0 ? std::sqrt(deviation_sq_sum_ / deviations_) : 0.0; }

void SearchDistance::learn(double deviation_m) {
  deviation_sq_sum_ += deviation_m * deviation_m;
  ++deviations_;
}

}  // namespace esoc
