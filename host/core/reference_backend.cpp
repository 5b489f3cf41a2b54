#include "reference_backend.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "reference_stages.hpp"

namespace esoc {

ReferenceBackend::ReferenceBackend(const Params& params)
    : params_(params), buffers_(allocate_buffers(params)), tables_(allocate_hash_tables(params)) {
  times_.fill(-1.0);
}

template <class F>
void ReferenceBackend::timed(Stage s, F&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  times_[static_cast<int>(s)] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void ReferenceBackend::scope_limit(const float* xyz, std::uint32_t n) {
  require_raw_fits(params_, n);
  timed(Stage::ScopeLimit, [&] { reference::scope_limit(params_, xyz, n, buffers_); });
}

void ReferenceBackend::quadrant_scatter() {
  timed(Stage::QuadrantScatter, [&] { reference::quadrant_scatter(params_, buffers_); });
}

void ReferenceBackend::voxel_filter() {
  for (int q = 0; q < 4; ++q)
    timed(static_cast<Stage>(static_cast<int>(Stage::VoxelQ1) + q),
          [&] { reference::voxel_filter(params_, q, buffers_, &trips_.voxel[q]); });
}

void ReferenceBackend::map_init() {
  timed(Stage::MapInit, [&] { reference::map_init(params_, buffers_); });
}

void ReferenceBackend::map_transform(const esoc_motion& motion) {
  timed(Stage::MapTransform, [&] { reference::map_transform(motion, buffers_); });
}

void ReferenceBackend::map_transform_rigid(const esoc_rigid& motion) {
  timed(Stage::MapTransform, [&] { reference::map_transform_rigid(motion, buffers_); });
}

void ReferenceBackend::map_update() {
  timed(Stage::MapUpdate, [&] { reference::map_update(params_, buffers_, &trips_.map_update); });
}

void ReferenceBackend::hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) {
  require_raw_fits(params_, n);
  if (advance_scan_number(tables_.scan_number)) std::fill(tables_.scan.begin(), tables_.scan.end(), free_scan_slot());
  timed(Stage::HashScan, [&] { reference::hash_scan(params_, xyz, n, world_from_lidar, buffers_, tables_); });
}

void ReferenceBackend::hash_merge() {
  timed(Stage::HashMerge, [&] { reference::hash_merge(params_, buffers_, tables_); });
}

std::vector<float> ReferenceBackend::read_hash_map() { return hash_map_points(tables_.map); }

void ReferenceBackend::load_map(const std::vector<float>& xyz) {
  require_map_fits(params_, xyz);
  std::copy(xyz.begin(), xyz.end(), buffers_.map.begin());
  buffers_.counters[ESOC_C_MAP_SIZE] = static_cast<std::uint32_t>(xyz.size() / 3);
}

Counters ReferenceBackend::finish(StageTimes* times) {
  if (times) *times = times_;
  times_.fill(-1.0);
  finished_trips_ = trips_;
  trips_ = InnerTrips{};
  return buffers_.counters;
}

std::vector<float> ReferenceBackend::read_map() {
  return {buffers_.map.begin(), buffers_.map.begin() + 3 * std::size_t{buffers_.counters[ESOC_C_MAP_SIZE]}};
}

}  // namespace esoc
