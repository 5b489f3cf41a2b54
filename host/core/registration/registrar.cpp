#include "core/registration/registrar.hpp"

#include "core/registration/aligner.hpp"
#include "core/registration/gauss_newton.hpp"
#include "core/registration/point_choice.hpp"
#include "core/registration/starts.hpp"

namespace esoc {

Registrar::Registrar(const Params& params, HashEngine& map, HashBackendMaker make_level)
    : params_(params), map_(map), make_level_(std::move(make_level)), distance_(params.registration, params.hash) {}

RegistrationResult Registrar::register_scan(const std::vector<float>& xyz, const Prior& prior) {
  RegistrationResult r;
  r.ran = true;
  r.pose = prior.pose;
  r.max_distance_m = distance_.for_prior(prior.source);
  if (map_.empty()) {
    r.fallback = kEmptyMapFallback;
    r.odometry_jump = prior.odometry_jump;
    return r;
  }
  HashBackend& backend = map_.backend();
  const RegistrationPoints points = choose_registration_points(params_.scan, params_.registration.points, xyz);
  const bool unknown = prior.source == PriorSource::None;
  const Pose3 start = unknown ? coarse_start(params_, backend, make_level_, prior.pose, points) : prior.pose;
  backend.set_registration_points(points.xyz);
  r = align_to_map(params_.registration, backend, start, prior.source, points, r.max_distance_m);
  if (!r.fallback && !unknown) distance_.learn(PoseChange{r.correction_m, r.correction_deg}.displacement(points.lever_arm_m));
  if (unknown && !r.fallback) r = other_starts(params_, backend, r, prior.pose, points);
  r.odometry_jump = prior.odometry_jump;
  if (r.fallback) {
    r.pose = prior.pose;
  } else {
    const PoseChange correction = pose_change(prior.pose, r.pose);  // against the prior, not the coarse start
    r.correction_m = correction.m;
    r.correction_deg = correction.deg;
  }
  return r;
}

}  // namespace esoc
