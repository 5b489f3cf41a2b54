// The hash engine's stages as the kernels of kernels/hash/ on one device:
// hash_points and register_rows data-parallel (a work-item per point, a few
// launch geometries), the plane fits over a fixed number of work-items, the
// insertion, the merge (which lists the planes to fit) and the registration
// sum as single work-item tasks. On a CPU device a hash_points
// work-item decides a run of points, in as many times smaller work-groups:
// a scan's work-groups, and so its spread over the cores, stay the same.
#pragma once

#include "opencl/cl_device.hpp"
#include "core/hash_backend.hpp"

namespace esoc {

// Work-items of a hash_refit launch, each fitting every kRefitItems-th
// listed plane: a fixed launch (the count is the device's) that spreads
// over the compute units.
constexpr std::size_t kRefitItems = 16 * kLocalSize;

class OpenClHashBackend final : public HashBackend {
 public:
  OpenClHashBackend(const Params& params, const OpenClOptions& options);
  // Waits for the queue: its commands may still use the host memory below.
  ~OpenClHashBackend() override;

  std::string describe() const override { return device_.description(); }
  void hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) override;
  void hash_merge() override;
  void set_registration_points(const std::vector<float>& xyz) override;
  RegistrationSystem registration_system(const esoc_rigid& pose, float max_dist_sq,
                                         float kernel_sq) override;
  std::vector<float> read_map() override;
  Counters finish(StageTimes* times) override;

  // The program as the device built it, for --binary.
  std::vector<unsigned char> binary() const { return program_binary(program_); }

 private:
  void allocate();
  void make_kernels();
  void warm_up();
  // hash_points over a launch of `points` (a size of ndrange_sizes), in
  // work-items of the program's run of points.
  cl::Event decide_points(std::size_t points, const std::vector<cl::Event>& deps);
  void free_scan_table();          // every slot of the scan table, before the first scan and when numbers start over
  void install_map(MapTable map);  // the device's map table, now made over `map`
  void set_map_args();
  void grow_map(std::uint32_t slots);  // the map rehashed into more slots, on the host
  // `visit` given the whole map table after the work so far, mapped for `access`.
  template <typename Visit>
  void visit_map_table(cl_map_flags access, Visit&& visit);

  Params params_;
  OpenClDevice device_;
  cl::Program program_;
  cl::Kernel points_kernel_, scan_kernel_, merge_kernel_, refit_kernel_, rows_kernel_, sum_kernel_;
  // The map table's memory, its size the table's (it grows by need), and
  // the device buffer made over it: on a CPU device a new table is not
  // copied, it is read back in place, and it keeps its huge pages.
  MapTable map_host_;
  cl::Buffer raw_, points_, scan_table_, voxel_sums_, map_table_, appended_, refits_, counters_;
  cl::Buffer registration_points_, rows_, system_;
  std::uint32_t registration_n_ = 0;  // points in registration_points_
  std::vector<float> staged_points_;  // their host copy, until the write is done
  std::uint32_t scan_number_ = 0;  // the current scan's, marking its scan-table slots
  std::uint32_t map_size_ = 0;     // voxels in the map after the last finish
  cl::Event done_;                 // the last command of the scan so far
};

}  // namespace esoc
