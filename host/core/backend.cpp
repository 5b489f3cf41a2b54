#include "core/backend.hpp"

#include <stdexcept>

namespace esoc {

const char* stage_name(Stage s) {
  static const char* const names[kStageCount] = {"scope_limit",    "quadrant_scatter", "voxel_filter_q1",
                                                 "voxel_filter_q2", "voxel_filter_q3", "voxel_filter_q4",
                                                 "map_init",        "map_transform",   "map_update",
                                                 "hash_scan",       "hash_merge",      "hash_refit",
                                                 "register"};
  return names[static_cast<int>(s)];
}

void require_raw_fits(const Params& params, std::size_t n) {
  if (n > params.scan.raw_capacity)
    throw std::length_error("scan of " + std::to_string(n) + " points exceeds the raw capacity of " +
                            std::to_string(params.scan.raw_capacity) + " (raise --raw-capacity)");
}

}  // namespace esoc
