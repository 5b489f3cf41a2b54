// The paper engine's stages as the kernels of kernels/paper/ on one device.
// Stages are enqueued with explicit event dependencies, so that an
// out-of-order queue overlaps the map transform with the scan stages and the
// four voxel filters with each other (paper 4.3: concurrent voxel_quadrant
// instances), while an in-order queue simply runs them in turn.
#pragma once

#include <vector>

#include "opencl/cl_device.hpp"
#include "core/paper_backend.hpp"

namespace esoc {

class OpenClPaperBackend final : public PaperBackend {
 public:
  OpenClPaperBackend(const Params& params, const OpenClOptions& options);

  std::string describe() const override { return device_.description(); }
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

  // The program as the device built it, for --binary.
  std::vector<unsigned char> binary() const { return program_binary(program_); }

 private:
  void make_kernels();
  void allocate();
  void set_fixed_args();
  void warm_up();

  Params params_;
  OpenClDevice device_;
  cl::Program program_;
  cl::Kernel scope_, scatter_, voxel_, init_, transform_, rigid_, update_;
  cl::Buffer raw_, kept_, quadrants_, voxels_, map_, counters_;
  // Last event of the scan stages and of the map, the two chains that an
  // out-of-order queue may overlap.
  cl::Event scan_done_, map_done_;
  std::vector<cl::Event> voxels_done_;
};

}  // namespace esoc
