#include "core/registration/registrar.hpp"

#include <algorithm>

#include "core/registration/aligner.hpp"
#include "core/registration/gauss_newton.hpp"
#include "core/registration/point_choice.hpp"
#include "core/registration/starts.hpp"

namespace esoc {
namespace {

// A residual this many times the median of the last kRecentScans aligned
// scans' is clearly worse: the turn-in-place failures end at 1.6-1.9 times
// the usual, 5-7 mm above it (docs/registration.md). The median is over
// every aligned scan, not only the mapped ones, so a lasting change (a room
// of more clutter) is followed within a few scans instead of stopping the
// map.
constexpr double kWorseRatio = 1.5;
// ... and by more than this: on a clean scan a residual of 1.6 mm against
// 1 mm is no sign of a wrong pose (a fifth of an RS-16's range noise).
constexpr double kWorseMargin = 0.004;  // m
constexpr std::size_t kRecentScans = 10;
constexpr std::size_t kLeastRecent = 5;  // no verdict before this many

}  // namespace

Registrar::Registrar(const Params& params, HashEngine& map, HashBackendMaker make_level)
    : params_(params), map_(map), make_level_(std::move(make_level)), distance_(params.registration, params.hash) {}

RegistrationResult Registrar::register_scan(const std::vector<float>& xyz, const Prior& prior) {
  // A constant-velocity guess whose error may be past the search's reach is
  // aligned as one with no motion known: the whole reach, and nothing the
  // geometry sees held at the guess.
  // An odometry prior whose motion since its keyframe may be off by more
  // than the search reaches (a long turn in place) is searched from the
  // coarse levels, with the whole reach.
  const RegistrationPoints points = choose_registration_points(params_.scan, params_.registration.points, xyz);
  const bool beyond = distance_.may_exceed_reach(prior, points.lever_arm_m);
  const PriorSource aligned_as = beyond && prior.source == PriorSource::Motion ? PriorSource::None : prior.source;
  RegistrationResult r;
  r.ran = true;
  r.pose = prior.pose;
  r.max_distance_m =
      aligned_as == prior.source ? distance_.for_prior(prior, points.lever_arm_m) : distance_.for_prior(aligned_as);
  if (map_.empty()) {
    r.fallback = kEmptyMapFallback;
    r.odometry_jump = prior.odometry_jump;
    return r;
  }
  HashBackend& backend = map_.backend();
  const bool unknown = prior.source == PriorSource::None;
  const Pose3 start = beyond ? coarse_start(params_, backend, make_level_, prior.pose, points) : prior.pose;
  backend.set_registration_points(points.xyz);
  r = align_to_map(params_.registration, backend, start, aligned_as, points, r.max_distance_m);
  // About the coarse start: once the coarse levels have found the motion
  // beyond the search's reach, the starts about the prior would find "no
  // motion" again, which a spinning LiDAR's rings on the road support best
  // (each lands on the map's rings only there; docs/registration.md).
  if (unknown && !r.fallback) r = other_starts(params_, backend, r, start, points);
  r.odometry_jump = prior.odometry_jump;
  if (!r.fallback) compare_residual(r);
  if (r.fallback) {
    r.pose = prior.pose;
  } else {
    const PoseChange correction = pose_change(prior.pose, r.pose);  // against the prior, not the coarse start
    r.correction_m = correction.m;
    r.correction_deg = correction.deg;
    // The motion error this scan's prior had (none to learn with no motion known).
    if (!unknown) distance_.learn(correction.displacement(points.lever_arm_m));
  }
  return r;
}

void Registrar::compare_residual(RegistrationResult& r) {
  if (recent_residuals_.size() >= kLeastRecent && r.convergence == Convergence::Converged) {
    std::vector<double> sorted(recent_residuals_.begin(), recent_residuals_.end());
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double usual = sorted[sorted.size() / 2];
    if (r.residual_m > kWorseRatio * usual && r.residual_m > usual + kWorseMargin)
      r.convergence = Convergence::WorseResidual;
  }
  recent_residuals_.push_back(r.residual_m);
  if (recent_residuals_.size() > kRecentScans) recent_residuals_.pop_front();
}

const char* unconverged_name(Convergence c) {
  switch (c) {
    case Convergence::Converged: return nullptr;
    case Convergence::IterationBound: return "iteration bound";
    case Convergence::WorseResidual: return "residual";
  }
  return "unknown";
}

}  // namespace esoc
