// The OpenCL backend's hash engine (--engine hash): its tables and kernels.
#include "cl_runtime.hpp"
#include "opencl_backend.hpp"

namespace esoc {

void OpenClBackend::setup_hash_engine() {
  // The empty map, written once: its records are not a power of two in size,
  // which enqueueFillBuffer needs. The first scan frees the scan table.
  const HashTables empty = allocate_hash_tables(params_);
  const std::size_t map = sizeof(esoc_map_slot) * empty.map.size();
  scan_table_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(esoc_scan_slot) * empty.scan.size());
  voxel_sums_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(esoc_voxel_sum) * params_.input_capacity);
  map_table_ = cl::Buffer(context_, CL_MEM_READ_WRITE, map);
  queue_.enqueueWriteBuffer(map_table_, CL_TRUE, 0, map, empty.map.data());
  points_ = cl::Buffer(context_, CL_MEM_READ_WRITE, sizeof(esoc_hash_point) * params_.raw_capacity);
  hash_points_ = cl::Kernel(program_, "hash_points");
  hash_points_.setArg(0, raw_);
  hash_points_.setArg(2, params_.max_range_sq());
  hash_points_.setArg(6, params_.scale_f());
  hash_points_.setArg(7, static_cast<cl_int>(params_.floor_fixed()));
  hash_points_.setArg(8, params_.hash_inv_leaf());
  hash_points_.setArg(9, points_);
  hash_scan_ = cl::Kernel(program_, "hash_scan");
  hash_scan_.setArg(0, points_);
  hash_scan_.setArg(2, static_cast<cl_uint>(empty.scan.size() - 1));
  hash_scan_.setArg(4, scan_table_);
  hash_scan_.setArg(5, voxel_sums_);
  hash_scan_.setArg(6, counters_);
  hash_merge_ = cl::Kernel(program_, "hash_merge");
  hash_merge_.setArg(0, scan_table_);
  hash_merge_.setArg(1, voxel_sums_);
  hash_merge_.setArg(2, static_cast<cl_uint>(empty.scan.size() - 1));
  hash_merge_.setArg(4, params_.inv_scale());
  hash_merge_.setArg(5, static_cast<cl_uint>(params_.hash_min_points));
  hash_merge_.setArg(6, static_cast<cl_uint>(empty.map.size() - 1));
  hash_merge_.setArg(7, static_cast<cl_uint>(params_.map_capacity));
  hash_merge_.setArg(8, map_table_);
  hash_merge_.setArg(9, counters_);
}

void OpenClBackend::hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& m) {
  if (advance_scan_number(scan_number_)) free_scan_table();
  hash_scan_.setArg(3, static_cast<cl_uint>(scan_number_));
  const cl::Event written = upload_scan(xyz, n);
  cl::Event decided;
  if (n > 0) {
    // Data-parallel: one work-item per point, spread over the device's cores.
    hash_points_.setArg(1, static_cast<cl_uint>(n));
    set_rigid_args(hash_points_, 3, m);
    const auto deps = cl_runtime::present({&written, &scan_done_});
    try {
      queue_.enqueueNDRangeKernel(hash_points_, cl::NullRange, cl::NDRange(n), cl::NullRange, &deps, &decided);
    } catch (const cl::Error& e) {
      throw cl_runtime::error("launching hash_points", e);
    }
    launched_.emplace_back(Stage::HashPoints, decided);
  }
  hash_scan_.setArg(1, static_cast<cl_uint>(n));
  scan_done_ = launch(hash_scan_, Stage::HashScan, cl_runtime::present({&decided, &written, &scan_done_}));
}

void OpenClBackend::free_scan_table() {
  const auto deps = cl_runtime::present({&scan_done_});
  cl::Event freed;
  try {
    queue_.enqueueFillBuffer(scan_table_, free_scan_slot(), 0, sizeof(esoc_scan_slot) * params_.hash_scan_slots(), &deps,
                             &freed);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("freeing the hash scan table", e);
  }
  scan_done_ = freed;
}

void OpenClBackend::hash_merge() {
  hash_merge_.setArg(3, static_cast<cl_uint>(scan_number_));
  map_done_ = scan_done_ = launch(hash_merge_, Stage::HashMerge, cl_runtime::present({&scan_done_, &map_done_}));
}

std::vector<float> OpenClBackend::read_hash_map() {
  finish(nullptr);
  std::vector<esoc_map_slot> map(params_.hash_map_slots());
  try {
    queue_.enqueueReadBuffer(map_table_, CL_TRUE, 0, sizeof(esoc_map_slot) * map.size(), map.data());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the hash map back", e);
  }
  return hash_map_points(map);
}

}  // namespace esoc
