#include "core/hash_backend.hpp"

#include <algorithm>
#include <cstdint>

namespace esoc {

HashTables allocate_hash_tables(const Params& params) {
  HashTables t;  // the scan table is freed (filled) at the first scan, the sums sized by the scans
  t.map = rehash_map({}, map_slots_needed(params, 0, 0));
  return t;
}

std::uint32_t map_slots_needed(const Params& params, std::uint32_t map_size, std::uint32_t scan_points) {
  // A scan appends at most one voxel per point, and no more than the input
  // capacity; the table keeps a load of at most 1/2 through the merge.
  const std::uint64_t most = std::uint64_t{map_size} + std::min(scan_points, params.scan.input_capacity);
  std::uint64_t slots = kInitialMapSlots;
  while (slots < 2 * most) slots *= 2;
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(slots, params.hash_map_slots()));
}

MapTable rehash_map(const MapTable& map, std::uint32_t slots) {
  esoc_map_slot free_map{};
  free_map.key = ESOC_EMPTY_KEY;
  MapTable out(slots, free_map);
  for (const esoc_map_slot& s : map)
    if (s.key != ESOC_EMPTY_KEY) out[esoc_map_find(out.data(), s.key, slots - 1)] = s;
  return out;
}

esoc_scan_slot free_scan_slot() { return esoc_scan_slot{ESOC_EMPTY_KEY, 0, 0}; }

void clear_fit_marks(MapTable& map) {
  for (esoc_map_slot& s : map) s.fitted_in = 0;
}

bool advance_scan_number(std::uint32_t& number) {
  number = number >= ESOC_LAST_SCAN_NUMBER ? 1 : number + 1;
  return number == 1;
}

std::vector<float> hash_map_points(const MapTable& map) {
  std::vector<const esoc_map_slot*> occupied;
  for (const auto& s : map)
    if (s.key != ESOC_EMPTY_KEY) occupied.push_back(&s);
  std::sort(occupied.begin(), occupied.end(), [](const auto* a, const auto* b) { return a->key < b->key; });
  std::vector<float> xyz;
  xyz.reserve(3 * occupied.size());
  for (const auto* s : occupied) xyz.insert(xyz.end(), {s->x, s->y, s->z});
  return xyz;
}

}  // namespace esoc
