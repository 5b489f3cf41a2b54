// KITTI velodyne scans: float32 x, y, z, intensity per point, no header.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace esoc {

// Packed xyz; throws naming the file when its size is not a whole number of points.
std::vector<float> read_kitti_bin(const std::string& path);
// The same into `xyz`, reusing its memory: a sequence read scan after scan
// allocates and page-faults once, not per scan. A file of more than
// `max_points` points is refused from its size, before anything is read.
void read_kitti_bin(const std::string& path, std::vector<float>& xyz, std::size_t max_points = SIZE_MAX);

// Writes packed xyz with a zero intensity, atomically.
void write_kitti_bin(const std::string& path, const std::vector<float>& xyz, float intensity);

}  // namespace esoc
