// The sensor's blind zone and the platform's own body (--min-range,
// --self-box): returns a LiDAR reports that are not the world, dropped on
// the host before the scope limiter so that every backend gets the same
// points, and counted. And the scan as every backend gets it: corrected
// (--elevation-correction), then cropped.
#pragma once

#include <cstdint>
#include <vector>

#include "core/params.hpp"

namespace esoc {

struct CropCounts {
  std::uint32_t blind_zone = 0, self_box = 0;
};

// Whether the scan parameters drop any return here.
bool crops(const ScanParams& scan);

// Removes from `xyz` (packed, LiDAR frame) the finite points closer than
// scan.min_range_m and those inside scan.self_box, keeping the others in
// order. A point in both counts for the blind zone. Non-finite points stay
// for the scope limiter to count. `along`: a value per point (its time),
// kept or dropped with it.
CropCounts crop_sensor_returns(std::vector<float>& xyz, const ScanParams& scan, std::vector<float>* along = nullptr);

// Whether prepare_scan changes a scan: a correction or a crop to apply.
bool prepares(const ScanParams& scan);
// The elevation correction (core/elevation), then the crops above: the
// points the pipeline, the platform guess and the evaluator all see, the
// correction first because the body and the blind zone are where the
// points truly are.
CropCounts prepare_scan(std::vector<float>& xyz, const ScanParams& scan, std::vector<float>* along = nullptr);

}  // namespace esoc
