#include "hash_backend.hpp"

#include <algorithm>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace esoc {

namespace {

// Transparent huge pages for the whole 2 MiB pages inside [p, p + bytes), where
// the kernel offers them (Linux); elsewhere, or when refused, nothing changes.
void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace

HashTables allocate_hash_tables(const Params& params) {
  HashTables t;
  esoc_map_slot free_map{};
  free_map.key = ESOC_EMPTY_KEY;
  t.scan.assign(params.hash_scan_slots(), free_scan_slot());
  t.sums.assign(params.input_capacity, esoc_voxel_sum{});
  // The map table is far larger than the TLB covers (96 MiB at the default
  // capacity) and probed at random: ask for huge pages before it is touched.
  t.map.reserve(params.hash_map_slots());
  advise_huge_pages(t.map.data(), sizeof(esoc_map_slot) * params.hash_map_slots());
  t.map.assign(params.hash_map_slots(), free_map);
  return t;
}

esoc_scan_slot free_scan_slot() { return esoc_scan_slot{ESOC_EMPTY_KEY, 0, 0}; }

bool advance_scan_number(std::uint32_t& number) {
  number = number == UINT32_MAX ? 1 : number + 1;
  return number == 1;
}

std::vector<float> hash_map_points(const std::vector<esoc_map_slot>& map) {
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
