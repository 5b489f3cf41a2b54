// The HLS components (the paper engine) behind the PaperBackend interface, so that the
// testbench runs the same scans through them as through the reference and the
// kernels. The streams between components are tapped into StageBuffers for
// the stage-by-stage comparison. One instance at a time: the map handler's
// map is the component's own static on-chip memory.
#pragma once

#include "core/paper_backend.hpp"
#include "components.hpp"

namespace esoc::hls {

class HlsBackend final : public PaperBackend {
 public:
  explicit HlsBackend(const Params& params);  // params' capacities must be the components' (ESOC_*_CAP)
  ~HlsBackend() override;

  std::string describe() const override { return "HLS components (g++ shim or i++ testbench)"; }
  void scope_limit(const float* xyz, std::uint32_t n) override;
  void quadrant_scatter() override;
  void voxel_filter() override;
  void map_init() override;
  void map_transform(const esoc_motion& motion) override;
  void map_transform_rigid(const esoc_rigid& motion) override;
  void map_update() override;
  void load_map(const std::vector<float>& xyz) override;
  Counters finish(StageTimes* times) override;
  std::vector<float> read_map() override;
  StageBuffers read_buffers() override;

 private:
  void run_map_handler(std::uint32_t command, const esoc_motion& motion, const esoc_rigid& rigid);

  Params params_;
  StageBuffers taps_;  // what flowed between the components
  ihc::stream_out<esoc_p3f> kept_;
  ihc::stream_out<esoc_p3i> quadrants_[4];
};

}  // namespace esoc::hls
