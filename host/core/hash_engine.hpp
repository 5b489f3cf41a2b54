// The hash engine (docs/hash-engine.md): the map in the world frame, so a
// step touches only the new scan's voxels; nothing moves on a revisit.
#pragma once

#include "core/hash_backend.hpp"
#include "core/map_engine.hpp"

namespace esoc {

class HashEngine final : public MapEngine {
 public:
  // `remake`: builds a backend like `backend` for restart (none: it cannot).
  explicit HashEngine(std::unique_ptr<HashBackend> backend, HashBackendMaker remake = {}, Params params = {});

  std::string describe() const override { return backend_->describe(); }
  void run(Outcome outcome, const std::vector<float>& xyz, const ScanPose& at) override;
  Counters finish(StageTimes* times) override { return backend_->finish(times); }
  std::vector<float> map(Frame frame, const Pose3& map_pose) override;

  // Whether no scan has been merged yet.
  bool empty() const { return empty_; }
  // An empty map on a new backend of the same kind.
  bool restart() override;
  HashBackend& backend() { return *backend_; }

 private:
  std::unique_ptr<HashBackend> backend_;
  HashBackendMaker remake_;
  Params params_;
  bool empty_ = true;
};

}  // namespace esoc
