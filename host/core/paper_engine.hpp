// The paper's engine (semantics steps 2-8): the map in the last triggered
// scan's LiDAR frame, moved by every triggered scan and updated from its
// quadrants' voxels.
#pragma once

#include "core/map_engine.hpp"
#include "core/paper_backend.hpp"

namespace esoc {

class PaperEngine final : public MapEngine {
 public:
  PaperEngine(const Params& params, std::unique_ptr<PaperBackend> backend);

  std::string describe() const override { return backend_->describe(); }
  void run(Outcome outcome, const std::vector<float>& xyz, const ScanPose& at) override;
  Counters finish(StageTimes* times) override { return backend_->finish(times); }
  std::vector<float> map(Frame frame, const Pose3& map_pose) override;

  PaperBackend& backend() { return *backend_; }

 private:
  bool six_dof_;
  std::unique_ptr<PaperBackend> backend_;
};

}  // namespace esoc
