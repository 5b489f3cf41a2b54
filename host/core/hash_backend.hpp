// The hash engine's stages (docs/hash-engine.md): a raw scan, scope-limited
// on the way, into the scan's voxels through its pose, then those into the
// world-frame map table. The OpenCL kernels (kernels/hash/) and the CPU
// reference implement them.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/backend.hpp"
#include "common/esoc_hash.h"
#include "common/esoc_register.h"
#include "core/huge_pages.hpp"

namespace esoc {

// The hash engine's large tables, on huge pages where the kernel offers them.
template <class T>
using Table = std::vector<T, HugePageAllocator<T>>;
using MapTable = Table<esoc_map_slot>;

// The hash engine's tables.
struct HashTables {
  Table<esoc_scan_slot> scan;           // hash_scan_slots, free unless marked with scan_number
  Table<esoc_voxel_sum> sums;           // input_capacity: the scan's voxels, first seen first
  MapTable map;                         // hash_map_slots
  std::vector<std::uint32_t> appended;  // the map slots the last merge filled, in order
  std::vector<std::uint32_t> refits;    // the map slots whose planes the last merge changed, listed once
  std::uint32_t scan_number = 0;        // the current scan's; no slot of a scan holds 0
};

// One registration iteration's normal equations, summed (esoc_register.h).
using RegistrationSystem = std::array<std::int64_t, ESOC_REG_TERMS>;

// The tables of an empty map: the map table starts small and grows by need;
// the scan table is left for the first scan to free (advance_scan_number)
// and the sums for the scans to size (one per point at most).
HashTables allocate_hash_tables(const Params& params);

// Map-table slots (a power of two from kInitialMapSlots to the capacity's
// hash_map_slots) that hold the map and the most a scan of `scan_points`
// can append at a load of at most 1/2. The table's size changes only where
// probes end, never what the map holds: the export is in key order.
constexpr std::uint32_t kInitialMapSlots = 1u << 16;
std::uint32_t map_slots_needed(const Params& params, std::uint32_t map_size, std::uint32_t scan_points);
// The same map in a table of `slots` slots.
MapTable rehash_map(const MapTable& map, std::uint32_t slots);

// The number the next scan marks its scan-table slots with (a slot marked
// otherwise is free, so the table need not be cleared between scans). True
// when the number starts over at 1, at the first scan and after
// ESOC_LAST_SCAN_NUMBER scans: the caller then frees every slot
// (free_scan_slot) and clears the map slots' plane-fit marks first.
bool advance_scan_number(std::uint32_t& number);
// A free scan-table slot (key ESOC_EMPTY_KEY, scan 0).
esoc_scan_slot free_scan_slot();
// Forgets which scan fitted each plane (when the scan numbers start over, a
// new scan must not take an old mark for its own).
void clear_fit_marks(MapTable& map);

// The occupied map slots' points in key order (packed xyz): a deterministic
// export, whatever the table layout.
std::vector<float> hash_map_points(const MapTable& map);

class HashBackend : public Backend {
 public:
  virtual void hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) = 0;
  // The merge, then the planes around the appended voxels fitted again.
  virtual void hash_merge() = 0;
  // Registration (docs/registration.md): the scan points to align (packed
  // xyz, LiDAR frame, at most registration_points), then one iteration's
  // normal equations at `pose` against the map as the last merge left it,
  // correspondences within sqrt(max_dist_sq), weighted for the kernel width
  // sqrt(kernel_sq).
  virtual void set_registration_points(const std::vector<float>& xyz) = 0;
  virtual RegistrationSystem registration_system(const esoc_rigid& pose, float max_dist_sq,
                                                 float kernel_sq) = 0;
  // The map, world frame, in key order (hash_map_points).
  virtual std::vector<float> read_map() = 0;
};

// A new, empty hash backend of the run's kind for other parameters (the
// backend factory's, bound to the run's backend name and device): what
// registration's coarse levels build their maps on.
using HashBackendMaker = std::function<std::unique_ptr<HashBackend>(const Params&)>;

}  // namespace esoc
