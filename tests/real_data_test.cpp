// Real recordings from tests/data: every scan parses and both backends
// agree on it; the BALM sequence maps to the end with equal maps.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/esoc_hash.h"
#include "io/folder_source.hpp"
#include "io/pcd.hpp"
#include "core/pipeline.hpp"
#include "io/sequence.hpp"
#include "core/summary.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> nebula_scans() {
  std::vector<std::string> out;
  for (const char* sensor : {"nebula_16beam/vlp16", "nebula_16beam/helios16p"})
    for (const auto& e : fs::directory_iterator(test_data(sensor))) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RealData, EveryNebulaScanParsesWithPointsCount) {
  const auto scans = nebula_scans();
  ASSERT_EQ(scans.size(), 9u);
  for (const auto& path : scans) {
    SCOPED_TRACE(path);
    const PcdHeader h = parse_pcd_header(read_file(path), path);
    const auto xyz = read_pcd(path);
    EXPECT_EQ(xyz.size(), 3 * h.points);
    EXPECT_GT(h.points, 14000u);
  }
}

TEST(RealData, EveryNebulaScanVoxelisesEquallyOnBothBackends) {
  for (const double range : {2.0, 10.0}) {
    Params p;
    p.scan.max_range_m = range;
    auto ref = make_backend("reference", p);
    auto cl = make_backend("opencl", p);
    for (const auto& path : nebula_scans()) {
      SCOPED_TRACE(path + " at " + std::to_string(range) + " m");
      const auto xyz = read_pcd(path);
      const StageBuffers a = run_scan_stages(*ref, xyz);
      EXPECT_TRUE(same_buffers(p, a, run_scan_stages(*cl, xyz)));
      std::uint32_t voxels = 0;
      for (int q = 0; q < 4; ++q) voxels += a.counters[ESOC_C_VOXEL_COUNT + q];
      EXPECT_GT(voxels, 0u);
    }
  }
}

TEST(RealData, TrimmedBalmScanIsTheFullScanCropped) {
  const auto full = read_pcd(test_data("balm_indoor_5m/original/full127.pcd"));
  const auto trimmed = read_pcd(test_data("balm_indoor_5m/scans/full127.pcd"));
  ASSERT_EQ(full.size(), 3u * 65856);
  std::vector<float> cropped;
  for (std::size_t i = 0; i < full.size(); i += 3) {
    const double x = full[i], y = full[i + 1], z = full[i + 2];
    if (x * x + y * y + z * z <= 5.1 * 5.1) cropped.insert(cropped.end(), {full[i], full[i + 1], full[i + 2]});
  }
  EXPECT_TRUE(same_bits(cropped, trimmed));
}

struct BalmRun {
  std::vector<ScanRecord> records;
  std::vector<float> map;
};

BalmRun map_balm(const std::string& backend, const Params& p, const std::string& folder = "balm_indoor_5m") {
  const Sequence seq = Sequence::open(test_data(folder));
  Pipeline pipeline = pipeline_on(backend, p);
  BalmRun run;
  FolderSource source(seq);
  for (Scan scan; source.next(scan);) run.records.push_back(pipeline.process(scan.index, scan.xyz, *scan.pose));
  run.map = pipeline.map(Frame::World);
  return run;
}

// The key hash (four rounds of lookup3's final(), no multiplier) spreads a
// real map's keys like a random hash: linear probing's mean probes per hit
// within 3 % of Knuth's expectation at the load (a third here).
TEST(RealData, BalmsMapKeysProbeLikeARandomHash) {
  Params p = hash_engine_defaults(Params{});
  p.scan.max_range_m = 15.0;
  p.scan.floor_z_m = -100.0;
  p.registration.mode = Registration::Off;
  const std::vector<float> map = map_balm("reference", p, "balm_indoor_15m").map;
  std::uint32_t slots = 2;
  while (slots < 2 * map.size() / 3) slots <<= 1;
  const std::uint32_t mask = slots - 1;
  std::vector<esoc_map_slot> table(slots);
  for (esoc_map_slot& t : table) t.key = ESOC_EMPTY_KEY;
  // The engine's own probe (esoc_map_find); a key's probes when it is found
  // equal those when it went in. A centroid rounded onto its cell's far face
  // shares the next cell's key: once only.
  double probes = 0;
  std::uint32_t keys = 0;
  for (std::size_t i = 0; i < map.size(); i += 3) {
    const esoc_u64 key = esoc_voxel_key(esoc_p3f{map[i], map[i + 1], map[i + 2]}, p.hash.inv_leaf());
    const std::uint32_t slot = esoc_map_find(table.data(), key, mask);
    if (table[slot].key == key) continue;
    table[slot].key = key;
    probes += ((slot - esoc_first_slot(key, mask)) & mask) + 1;
    ++keys;
  }
  const double load = double(keys) / slots, knuth = 0.5 * (1 + 1 / (1 - load));
  std::printf("BALM 15 m: %u keys, load %.3f, %.4f probes per hit (random hash %.4f)\n", keys, load, probes / keys,
              knuth);
  EXPECT_GT(keys, 10000u);
  EXPECT_NEAR(probes / keys, knuth, 0.03 * knuth);
}

class Balm : public ::testing::TestWithParam<double> {};

TEST_P(Balm, MapsToTheEndWithEqualMapsAndConsistentTotals) {
  Params p;
  p.scan.max_range_m = GetParam();
  const BalmRun ref = map_balm("reference", p);
  const BalmRun cl = map_balm("opencl", p);
  ASSERT_EQ(ref.records.size(), 24u);
  for (std::size_t i = 0; i < ref.records.size(); ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    const ScanRecord& r = ref.records[i];
    EXPECT_EQ(r.outcome, cl.records[i].outcome);
    EXPECT_EQ(r.counters, cl.records[i].counters);
    if (r.outcome == Outcome::Init || r.outcome == Outcome::Integrated) {
      const Counters& c = r.counters;
      EXPECT_EQ(c[ESOC_C_POINTS_IN], r.points_in);
      EXPECT_EQ(r.points_in, c[ESOC_C_NONFINITE] + c[ESOC_C_OUT_OF_RANGE] + c[ESOC_C_INPUT_CAP] + c[ESOC_C_KEPT]);
    }
  }
  EXPECT_TRUE(same_bits(ref.map, cl.map));
  ASSERT_FALSE(ref.map.empty());

  const Summary s = summarize(ref.records);
  std::size_t scans = 0;
  for (const auto& [o, n] : s.outcomes) scans += n;
  EXPECT_EQ(scans, 24u);
  EXPECT_EQ(s.map_size, ref.map.size() / 3);
  std::uint64_t points = 0, out_of_range = 0;
  for (const auto& r : ref.records) {
    points += r.points_in;
    out_of_range += r.counters[ESOC_C_OUT_OF_RANGE];
  }
  EXPECT_EQ(s.points_in, points);
  const auto named = std::find_if(s.drops.begin(), s.drops.end(), [](const auto& d) { return d.first == "out_of_range"; });
  ASSERT_NE(named, s.drops.end());
  EXPECT_EQ(named->second, out_of_range);
}

INSTANTIATE_TEST_SUITE_P(Ranges, Balm, ::testing::Values(2.0, 5.0));

}  // namespace
}  // namespace esoc::test
