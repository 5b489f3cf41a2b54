// The hash engine (docs/hash-engine.md): the map in the world frame, so a
// step touches only the new scan's voxels; nothing moves on a revisit.
#pragma once

#include "hash_backend.hpp"
#include "map_engine.hpp"

namespace esoc {

class HashEngine final : public MapEngine {
 public:
  HashEngine(const Params& params, std::unique_ptr<HashBackend> backend);

  std::string describe() const override { return backend_->describe(); }
  void run(Outcome outcome, const std::vector<float>& xyz, const ScanPose& at) override;
  Counters finish(StageTimes* times) override { return backend_->finish(times); }
  std::vector<float> map(Frame frame, const Pose3& map_pose) override;
  bool registers() const override { return params_.registration != Registration::Off; }
  RegistrationResult align(const std::vector<float>& xyz, const Pose3& prior,
                           PriorSource source = PriorSource::Odometry) override;

  HashBackend& backend() { return *backend_; }

 private:
  // With no motion known (scans alone, the second scan) a car may have
  // moved further than the search reaches, two voxel sides: the alignment
  // starts on the map in voxels four, then two times as large, each level's
  // pose the next one's prior. Built on the CPU from the map's points, once
  // a run, so that every backend starts from the same pose.
  Pose3 coarse_start(const Pose3& prior, const std::vector<float>& points, std::uint32_t n, double lever_arm_m);
  // With no motion known the alignment from the prior ends in the basin the
  // prior is in, which need not be the world's: traffic moving with a car is
  // still in the LiDAR's frame, and its faces can hold the scan at "no
  // motion". The alignment also runs from starts a search's reach forward,
  // back, left and right of the prior; the pose that clearly more of the
  // scan supports (Registrar::support) is taken.
  RegistrationResult best_basin(const RegistrationResult& from_prior, const Pose3& prior, std::uint32_t n,
                                double lever_arm_m);

  Params params_;
  std::unique_ptr<HashBackend> backend_;
  Registrar registrar_;
  bool map_empty_ = true;
};

}  // namespace esoc
