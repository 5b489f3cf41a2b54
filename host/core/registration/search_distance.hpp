// How far apart correspondences may be (docs/registration.md, step 3): from
// --registration-distance up to the two voxel sides the map's search
// reaches, as the priors' errors grow; the whole reach with no motion known.
#pragma once

#include <cstdint>

#include "core/params.hpp"
#include "core/registration/motion_prior.hpp"

namespace esoc {

class SearchDistance {
 public:
  SearchDistance(const RegistrationParams& registration, const HashParams& hash);
  // The distance for a prior of `source`: three standard deviations of the
  // motion errors learned so far (KISS-ICP's rule) within the bounds.
  double for_prior(PriorSource source) const;
  // ... and for `prior` itself: an odometry prior's distance covers the
  // error its motion since the keyframe may have, at `lever_arm_m`.
  double for_prior(const Prior& prior, double lever_arm_m) const;
  // The most the search reaches: two voxel sides.
  double reach() const { return most_; }
  // Whether `prior` may be off by more than the search reaches: then the
  // coarse levels look first. With no motion known it may. A prior's error
  // is three standard deviations of the errors learned; before any, a
  // constant-velocity guess's is what a vehicle's acceleration makes of it
  // over the time since the last scan (a car speeding up between scans half
  // a second apart: 0.75 m; a tenth of a second: 3 cm).
  // An odometry prior may when its motion's error may (at `lever_arm_m`).
  bool may_exceed_reach(const Prior& prior, double lever_arm_m = 0) const;
  // The displacement (at the lever arm) registration corrected a prior by.
  void learn(double deviation_m);

 private:
  double sigma() const;  // of the errors learned; 0 before any
  double odometry_error_m(const Prior& prior, double lever_arm_m) const;
  double least_, most_, odometry_error_;
  double deviation_sq_sum_ = 0;  // squared motion errors seen (the prior against the result)
  std::uint32_t deviations_ = 0;
};

}  // namespace esoc
