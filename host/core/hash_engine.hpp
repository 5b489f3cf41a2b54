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
  Params params_;
  std::unique_ptr<HashBackend> backend_;
  Registrar registrar_;
  bool map_empty_ = true;
};

}  // namespace esoc
