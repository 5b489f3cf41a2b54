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
  // The most the search reaches: two voxel sides.
  double reach() const { return most_; }
  // The displacement (at the lever arm) registration corrected a prior by.
  void learn(double deviation_m);

 private:
  double least_, most_;
  double deviation_sq_sum_ = 0;  // squared motion errors seen (the prior against the result)
  std::uint32_t deviations_ = 0;
};

}  // namespace esoc
