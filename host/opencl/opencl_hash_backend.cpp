#include "opencl/opencl_hash_backend.hpp"

#include <exception>
#include <stdexcept>

#include "opencl/cl_runtime.hpp"

extern const char esoc_hash_cl_source[];

namespace esoc {

OpenClHashBackend::OpenClHashBackend(const Params& params, const OpenClOptions& options)
    : params_(params), device_(options) {
  params_.validate();
  program_ = device_.program(esoc_hash_cl_source, params_, false);
  allocate();
  try {
    make_kernels();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("setting the hash kernels' arguments", e);
  }
  warm_up();
}

OpenClHashBackend::~OpenClHashBackend() {
  try {
    device_.queue().finish();
  } catch (const cl::Error&) {  // a failed queue runs nothing more
  }
}

void OpenClHashBackend::allocate() {
  raw_ = device_.buffer(sizeof(float) * 3 * params_.scan.raw_capacity, true);
  points_ = device_.buffer(sizeof(esoc_hash_point) * params_.scan.raw_capacity);
  scan_table_ = device_.buffer(sizeof(esoc_scan_slot) * params_.hash_scan_slots());
  voxel_sums_ = device_.buffer(sizeof(esoc_voxel_sum) * params_.scan.input_capacity);
  appended_ = device_.buffer(sizeof(cl_uint) * params_.scan.input_capacity);
  refits_ = device_.buffer(sizeof(cl_uint) * params_.scan.map_capacity);  // a scan lists a map voxel at most once
  registration_points_ = device_.buffer(sizeof(float) * 3 * params_.registration.points, true);
  rows_ = device_.buffer(sizeof(cl_long) * ESOC_REG_TERMS * params_.registration.points);
  system_ = device_.buffer(sizeof(RegistrationSystem), true);
  counters_ = device_.counters();
  // The empty map, made on the host: its records are not a power of two in
  // size, which enqueueFillBuffer needs. The first scan frees the scan table.
  install_map(rehash_map({}, map_slots_needed(params_, 0, 0)));
}

void OpenClHashBackend::install_map(MapTable map) {
  map_table_ = cl::Buffer();  // released before the memory under it
  map_host_ = std::move(map);
  map_table_ = device_.buffer_over(map_host_.data(), sizeof(esoc_map_slot) * map_host_.size());
  if (merge_kernel_()) set_map_args();
}

void OpenClHashBackend::set_map_args() {
  const auto mask = static_cast<cl_uint>(map_host_.size() - 1);
  merge_kernel_.setArg(6, mask);
  merge_kernel_.setArg(8, map_table_);
  refit_kernel_.setArg(1, mask);
  refit_kernel_.setArg(2, map_table_);
  rows_kernel_.setArg(5, map_table_);
  rows_kernel_.setArg(6, mask);
}

// Mapping a buffer made over host memory hands back that memory, brought
// up to date (the OpenCL 1.2 specification, clEnqueueMapBuffer): in place
// on a CPU device, a copy where the device has memory of its own.
template <typename Visit>
void OpenClHashBackend::visit_map_table(cl_map_flags access, Visit&& visit) {
  finish(nullptr);
  cl::CommandQueue& queue = device_.queue();
  void* mapped = nullptr;
  try {
    mapped = queue.enqueueMapBuffer(map_table_, CL_TRUE, access, 0, sizeof(esoc_map_slot) * map_host_.size());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the hash map table back", e);
  }
  std::exception_ptr failed;
  try {
    if (mapped != map_host_.data()) throw std::logic_error("the map table was mapped away from its host memory");
    visit(map_host_);
  } catch (...) {
    failed = std::current_exception();
  }
  try {
    cl::Event unmapped;
    queue.enqueueUnmapMemObject(map_table_, mapped, nullptr, &unmapped);
    unmapped.wait();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("handing the hash map table back to the device", e);
  }
  if (failed) std::rethrow_exception(failed);
}

void OpenClHashBackend::grow_map(std::uint32_t slots) {
  MapTable grown;
  visit_map_table(CL_MAP_READ, [&](const MapTable& map) { grown = rehash_map(map, slots); });
  install_map(std::move(grown));
}

void OpenClHashBackend::make_kernels() {
  points_kernel_ = device_.kernel(program_, "hash_points");
  points_kernel_.setArg(0, raw_);
  points_kernel_.setArg(2, params_.scan.max_range_sq());
  points_kernel_.setArg(6, params_.scan.scale_f());
  points_kernel_.setArg(7, static_cast<cl_int>(params_.scan.floor_fixed()));
  points_kernel_.setArg(8, params_.hash.inv_leaf());
  points_kernel_.setArg(9, points_);
  const auto scan_mask = static_cast<cl_uint>(params_.hash_scan_slots() - 1);
  scan_kernel_ = device_.kernel(program_, "hash_scan");
  scan_kernel_.setArg(0, points_);
  scan_kernel_.setArg(2, scan_mask);
  scan_kernel_.setArg(4, scan_table_);
  scan_kernel_.setArg(5, voxel_sums_);
  scan_kernel_.setArg(6, counters_);
  merge_kernel_ = device_.kernel(program_, "hash_merge");
  merge_kernel_.setArg(0, scan_table_);
  merge_kernel_.setArg(1, voxel_sums_);
  merge_kernel_.setArg(2, scan_mask);
  merge_kernel_.setArg(4, params_.scan.inv_scale());
  merge_kernel_.setArg(5, static_cast<cl_uint>(params_.hash.min_points));
  merge_kernel_.setArg(7, static_cast<cl_uint>(params_.scan.map_capacity));
  merge_kernel_.setArg(9, appended_);
  merge_kernel_.setArg(10, refits_);
  merge_kernel_.setArg(11, counters_);
  refit_kernel_ = device_.kernel(program_, "hash_refit");
  refit_kernel_.setArg(0, refits_);
  refit_kernel_.setArg(3, counters_);
  rows_kernel_ = device_.kernel(program_, "register_rows");
  rows_kernel_.setArg(0, registration_points_);
  rows_kernel_.setArg(7, params_.hash.inv_leaf());
  rows_kernel_.setArg(10, rows_);
  sum_kernel_ = device_.kernel(program_, "register_sum");
  sum_kernel_.setArg(0, rows_);
  sum_kernel_.setArg(2, system_);
  set_map_args();
}

// Every kernel once, hash_points at every launch size it will ever use, on
// an empty scan: PoCL compiles at first launch, which belongs to start-up.
void OpenClHashBackend::warm_up() {
  points_kernel_.setArg(1, cl_uint{0});
  set_rigid_args(points_kernel_, 3, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
  // One after the other: PoCL 3.1 asserts in its kernel cache
  // (pocl_release_dlhandle_cache) when one kernel runs concurrently in two
  // launch geometries on an out-of-order queue.
  for (const std::size_t global : ndrange_sizes(params_.scan.raw_capacity))
    done_ = decide_points(global, cl_runtime::present({&done_}));
  hash_scan(nullptr, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
  hash_merge();
  rows_kernel_.setArg(1, cl_uint{0});
  set_rigid_args(rows_kernel_, 2, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
  rows_kernel_.setArg(8, 0.0f);
  rows_kernel_.setArg(9, 1.0f);
  for (const std::size_t global : ndrange_sizes(params_.registration.points))
    done_ = device_.ndrange(rows_kernel_, Stage::Register, global, kLocalSize, cl_runtime::present({&done_}));
  sum_kernel_.setArg(1, cl_uint{0});
  done_ = device_.task(sum_kernel_, Stage::Register, cl_runtime::present({&done_}));
  finish(nullptr);
}

void OpenClHashBackend::hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& m) {
  require_raw_fits(params_, n);
  const std::uint32_t slots = map_slots_needed(params_, map_size_, n);
  if (slots > map_host_.size()) grow_map(slots);
  if (advance_scan_number(scan_number_)) {
    free_scan_table();
    if (map_size_ > 0)  // the plane-fit marks of the scans before the numbers started over
      visit_map_table(CL_MAP_READ | CL_MAP_WRITE, clear_fit_marks);
  }
  scan_kernel_.setArg(3, static_cast<cl_uint>(scan_number_));
  const cl::Event written = device_.upload_scan(raw_, xyz, n, cl_runtime::present({&done_}));
  cl::Event decided;
  if (n > 0) {
    // Data-parallel: a work-item per point or run (the padding ones return at once).
    points_kernel_.setArg(1, static_cast<cl_uint>(n));
    set_rigid_args(points_kernel_, 3, m);
    decided = decide_points(ndrange_size(n, params_.scan.raw_capacity), cl_runtime::present({&written, &done_}));
  }
  scan_kernel_.setArg(1, static_cast<cl_uint>(n));
  done_ = device_.task(scan_kernel_, Stage::HashScan, cl_runtime::present({&decided, &written, &done_}));
}

cl::Event OpenClHashBackend::decide_points(std::size_t points, const std::vector<cl::Event>& deps) {
  const std::size_t per_item = device_.points_per_item();
  return device_.ndrange(points_kernel_, Stage::HashScan, points / per_item, kLocalSize / per_item, deps);
}

void OpenClHashBackend::free_scan_table() {
  const auto deps = cl_runtime::present({&done_});
  cl::Event freed;
  try {
    device_.queue().enqueueFillBuffer(scan_table_, free_scan_slot(), 0,
                                      sizeof(esoc_scan_slot) * params_.hash_scan_slots(), &deps, &freed);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("freeing the hash scan table", e);
  }
  done_ = freed;
}

void OpenClHashBackend::hash_merge() {
  merge_kernel_.setArg(3, static_cast<cl_uint>(scan_number_));
  done_ = device_.task(merge_kernel_, Stage::HashMerge, cl_runtime::present({&done_}));
  done_ = device_.ndrange(refit_kernel_, Stage::HashRefit, kRefitItems, kLocalSize, cl_runtime::present({&done_}));
}

void OpenClHashBackend::set_registration_points(const std::vector<float>& xyz) {
  registration_n_ = static_cast<std::uint32_t>(xyz.size() / 3);
  if (registration_n_ > params_.registration.points)
    throw std::logic_error("more registration points than --registration-points");
  if (registration_n_ == 0) return;
  staged_points_ = xyz;  // the write may still read them after this returns
  cl::Event written;
  device_.upload(registration_points_, sizeof(float) * xyz.size(), staged_points_.data(),
                 cl_runtime::present({&done_}), &written);
  done_ = written;
}

RegistrationSystem OpenClHashBackend::registration_system(const esoc_rigid& pose, float max_dist_sq,
                                                          float kernel_sq) {
  RegistrationSystem system{};
  try {
    cl::Event rows;
    if (registration_n_ > 0) {
      rows_kernel_.setArg(1, static_cast<cl_uint>(registration_n_));
      set_rigid_args(rows_kernel_, 2, pose);
      rows_kernel_.setArg(8, max_dist_sq);
      rows_kernel_.setArg(9, kernel_sq);
      rows = device_.ndrange(rows_kernel_, Stage::Register, ndrange_size(registration_n_, params_.registration.points),
                             kLocalSize, cl_runtime::present({&done_}));
    }
    sum_kernel_.setArg(1, static_cast<cl_uint>(registration_n_));
    done_ = device_.task(sum_kernel_, Stage::Register, cl_runtime::present({&rows, &done_}));
    device_.download(system_, sizeof(system), system.data(), {done_});
  } catch (const cl::Error& e) {
    throw cl_runtime::error("registration's normal equations", e);
  }
  return system;
}

Counters OpenClHashBackend::finish(StageTimes* times) {
  const Counters c = device_.finish(counters_, times);
  done_ = cl::Event();
  map_size_ = c[ESOC_C_MAP_SIZE];
  return c;
}

std::vector<float> OpenClHashBackend::read_map() {
  std::vector<float> points;
  visit_map_table(CL_MAP_READ, [&](const MapTable& map) { points = hash_map_points(map); });
  return points;
}

}  // namespace esoc
