// Scan-to-map registration, one call a scan (docs/registration.md): the
// scan and the motion prior's prediction in, the pose registration stands
// behind and its record out. It chooses the points, runs the coarse start
// and the other starts when no motion is known, the Gauss-Newton loop, and
// learns from each correction how far the next prior may be off. It marks
// an alignment that did not converge, or whose residual stands out from
// the recent scans', as not one to map at.
#pragma once

#include <deque>
#include <vector>

#include "core/hash_engine.hpp"
#include "core/params.hpp"
#include "core/registration/motion_prior.hpp"
#include "core/registration/result.hpp"
#include "core/registration/search_distance.hpp"

namespace esoc {

class Registrar {
 public:
  // Aligns to `map`'s table; `make_level` builds the coarse levels' backends.
  Registrar(const Params& params, HashEngine& map, HashBackendMaker make_level);

  RegistrationResult register_scan(const std::vector<float>& xyz, const Prior& prior);

 private:
  // Marks `r` unconverged when its residual is clearly above the recent
  // aligned scans', and remembers it among them.
  void compare_residual(RegistrationResult& r);

  Params params_;
  HashEngine& map_;
  HashBackendMaker make_level_;
  SearchDistance distance_;
  std::deque<double> recent_residuals_;  // of the last aligned scans, mapped or not
};

}  // namespace esoc
