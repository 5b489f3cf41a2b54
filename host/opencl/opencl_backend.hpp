// The pipeline's stages as OpenCL kernels (kernels/*.cl) on one command queue
// with profiling. Buffers are allocated once at capacity. Stages are enqueued
// with explicit event dependencies, so that an out-of-order queue overlaps the
// map transform with the scan stages and the four voxel filters with each
// other (paper 4.3: concurrent voxel_quadrant instances), while an in-order
// queue simply runs them in turn.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "backend.hpp"
#include "cl.hpp"

namespace esoc {

enum class BufferMode {
  Device,    // buffers in device memory; explicit writes and reads
  ZeroCopy,  // host-visible buffers (CL_MEM_ALLOC_HOST_PTR), mapped and unmapped:
             // no copy on the SoC, where the FPGA and the ARM share DDR
};

struct OpenClOptions {
  std::string device;     // platform or device name to match; empty: first
  bool in_order = false;  // force an in-order queue
  std::string binary;     // a precompiled program (.aocx); empty: build the embedded source
  BufferMode buffers = BufferMode::Device;
  bool onchip = false;    // build the FPGA variant (-DESOC_ONCHIP=1) for this device
};

class OpenClBackend final : public Backend {
 public:
  OpenClBackend(const Params& params, const OpenClOptions& options);

  std::string describe() const override { return description_; }
  void scope_limit(const float* xyz, std::uint32_t n) override;
  void quadrant_scatter() override;
  void voxel_filter() override;
  void map_init() override;
  void map_transform(const esoc_motion& motion) override;
  void map_transform_rigid(const esoc_rigid& motion) override;
  void map_update() override;
  void hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) override;
  void hash_merge() override;
  std::vector<float> read_hash_map() override;
  void load_map(const std::vector<float>& xyz) override;
  Counters finish(StageTimes* times) override;
  std::vector<float> read_map() override;
  StageBuffers read_buffers() override;

  // The program as the device built it (clGetProgramInfo), for --binary.
  std::vector<unsigned char> program_binary() const;

 private:
  // Host to buffer; non-blocking only when `done` is given to wait on.
  void upload(const cl::Buffer& buffer, std::size_t bytes, const void* data, const std::vector<cl::Event>& deps,
              cl::Event* done);
  void download(const cl::Buffer& buffer, std::size_t bytes, void* data, const std::vector<cl::Event>& deps = {});
  void check_build_info(const std::string& source);
  void setup_hash_engine();
  void free_scan_table();  // every slot of the hash scan table, after the last merge
  cl::Event upload_scan(const float* xyz, std::uint32_t n);  // into raw_

  cl::Event launch(cl::Kernel& kernel, Stage stage, const std::vector<cl::Event>& deps);
  // Sets arguments first..first+2 to the rows of [R | t] (esoc_rigid_from_rows).
  static void set_rigid_args(cl::Kernel& kernel, cl_uint first, const esoc_rigid& m);

  Params params_;
  BufferMode buffers_;
  std::string description_;
  cl::Context context_;
  cl::Device device_;
  cl::CommandQueue queue_;
  cl::Program program_;
  cl::Kernel scope_, scatter_, voxel_, init_, transform_, rigid_, update_, hash_points_, hash_scan_, hash_merge_;
  cl::Buffer raw_, kept_, quadrants_, voxels_, map_, counters_;
  // The hash engine's tables (allocated for Engine::Hash only).
  cl::Buffer points_, scan_table_, voxel_sums_, map_table_;
  std::uint32_t scan_number_ = 0;  // the current scan's, marking its scan-table slots
  // Last event of the scan stages and of the map, the two chains that an
  // out-of-order queue may overlap.
  cl::Event scan_done_, map_done_;
  std::vector<cl::Event> voxels_done_;
  std::vector<std::pair<Stage, cl::Event>> launched_;
};

}  // namespace esoc
