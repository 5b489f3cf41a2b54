#include "core/reference_backend.hpp"

#include <algorithm>
#include <chrono>

#include "core/reference_stages.hpp"

namespace esoc {

template <class F>
void StageClock::timed(Stage s, F&& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  double& t = times_[static_cast<int>(s)];  // summed: a stage may run several times a scan
  t = (t < 0 ? 0 : t) + std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void StageClock::take(StageTimes* out) {
  if (out) *out = times_;
  times_.fill(-1.0);
}

ReferencePaperBackend::ReferencePaperBackend(const Params& params)
    : params_(params), buffers_(allocate_buffers(params)) {}

void ReferencePaperBackend::scope_limit(const float* xyz, std::uint32_t n) {
  require_raw_fits(params_, n);
  clock_.timed(Stage::ScopeLimit, [&] { reference::scope_limit(params_, xyz, n, buffers_); });
}

void ReferencePaperBackend::quadrant_scatter() {
  clock_.timed(Stage::QuadrantScatter, [&] { reference::quadrant_scatter(params_, buffers_); });
}

void ReferencePaperBackend::voxel_filter() {
  for (int q = 0; q < 4; ++q)
    clock_.timed(static_cast<Stage>(static_cast<int>(Stage::VoxelQ1) + q),
                 [&] { reference::voxel_filter(params_, q, buffers_, &trips_.voxel[q]); });
}

void ReferencePaperBackend::map_init() {
  clock_.timed(Stage::MapInit, [&] { reference::map_init(params_, buffers_); });
}

void ReferencePaperBackend::map_transform(const esoc_motion& motion) {
  clock_.timed(Stage::MapTransform, [&] { reference::map_transform(motion, buffers_); });
}

void ReferencePaperBackend::map_transform_rigid(const esoc_rigid& motion) {
  clock_.timed(Stage::MapTransform, [&] { reference::map_transform_rigid(motion, buffers_); });
}

void ReferencePaperBackend::map_update() {
  clock_.timed(Stage::MapUpdate, [&] { reference::map_update(params_, buffers_, &trips_.map_update); });
}

void ReferencePaperBackend::load_map(const std::vector<float>& xyz) {
  require_map_fits(params_, xyz);
  std::copy(xyz.begin(), xyz.end(), buffers_.map.begin());
  buffers_.counters[ESOC_C_MAP_SIZE] = static_cast<std::uint32_t>(xyz.size() / 3);
}

Counters ReferencePaperBackend::finish(StageTimes* times) {
  clock_.take(times);
  finished_trips_ = trips_;
  trips_ = InnerTrips{};
  return buffers_.counters;
}

std::vector<float> ReferencePaperBackend::read_map() {
  return {buffers_.map.begin(), buffers_.map.begin() + 3 * std::size_t{buffers_.counters[ESOC_C_MAP_SIZE]}};
}

ReferenceHashBackend::ReferenceHashBackend(const Params& params)
    : params_(params), tables_(allocate_hash_tables(params)) {}

void ReferenceHashBackend::hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) {
  require_raw_fits(params_, n);
  if (advance_scan_number(tables_.scan_number)) {
    tables_.scan.assign(params_.hash_scan_slots(), free_scan_slot());
    clear_fit_marks(tables_.map);
  }
  const std::size_t voxels_at_most = std::min(n, params_.scan.input_capacity);
  if (tables_.sums.size() < voxels_at_most) tables_.sums.resize(voxels_at_most);
  const std::uint32_t slots = map_slots_needed(params_, counters_[ESOC_C_MAP_SIZE], n);
  if (slots > tables_.map.size()) tables_.map = rehash_map(tables_.map, slots);
  clock_.timed(Stage::HashScan, [&] { reference::hash_scan(params_, xyz, n, world_from_lidar, counters_, tables_); });
}

void ReferenceHashBackend::hash_merge() {
  clock_.timed(Stage::HashMerge, [&] { reference::hash_merge(params_, counters_, tables_); });
  clock_.timed(Stage::HashRefit, [&] { reference::hash_refit(counters_, tables_); });
}

RegistrationSystem ReferenceHashBackend::registration_system(const esoc_rigid& pose, float max_dist_sq,
                                                             float kernel_sq) {
  RegistrationSystem s{};
  clock_.timed(Stage::Register, [&] {
    s = reference::registration_system(params_, registration_points_, pose, tables_, max_dist_sq, kernel_sq);
  });
  return s;
}

Counters ReferenceHashBackend::finish(StageTimes* times) {
  clock_.take(times);
  return counters_;
}

}  // namespace esoc
