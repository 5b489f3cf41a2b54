// The CPU reference backends of both engines: each stage runs at once on
// host memory; its "device time" is the stage's wall time.
#pragma once

#include "core/hash_backend.hpp"
#include "core/paper_backend.hpp"

namespace esoc {

// Iterations of the data-dependent inner loops since the last finish(): what
// the FPGA cycle model (board/de1soc) needs besides the counters.
struct InnerTrips {
  std::uint64_t voxel[4] = {0, 0, 0, 0};
  std::uint64_t map_update = 0;
};

// Stage wall times since the last finish().
class StageClock {
 public:
  StageClock() { times_.fill(-1.0); }
  template <class F>
  void timed(Stage s, F&& work);
  // The times since the last take, into `out` when given.
  void take(StageTimes* out);

 private:
  StageTimes times_;
};

class ReferencePaperBackend final : public PaperBackend {
 public:
  explicit ReferencePaperBackend(const Params& params);

  std::string describe() const override { return "reference (CPU)"; }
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
  StageBuffers read_buffers() override { return buffers_; }
  const InnerTrips& last_trips() const { return finished_trips_; }

 private:
  Params params_;
  StageBuffers buffers_;
  StageClock clock_;
  InnerTrips trips_, finished_trips_;
};

class ReferenceHashBackend final : public HashBackend {
 public:
  explicit ReferenceHashBackend(const Params& params);

  std::string describe() const override { return "reference (CPU)"; }
  void hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) override;
  void hash_merge() override;
  void set_registration_points(const std::vector<float>& xyz) override { registration_points_ = xyz; }
  RegistrationSystem registration_system(const esoc_rigid& pose, float max_dist_sq, float kernel_sq) override;
  std::vector<float> read_map() override { return hash_map_points(tables_.map); }
  Counters finish(StageTimes* times) override;

 private:
  Params params_;
  Counters counters_{};
  HashTables tables_;
  std::vector<float> registration_points_;
  StageClock clock_;
};

}  // namespace esoc
