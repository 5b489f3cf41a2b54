// The DE1-SoC resource budget and cycle model.
#include <gtest/gtest.h>

#include "cycles.hpp"
#include "resources.hpp"

namespace esoc::fpga {
namespace {

TEST(M10k, BlocksFollowTheBestWidthDepthMode) {
  EXPECT_EQ(m10k_blocks(256, 40), 1);
  EXPECT_EQ(m10k_blocks(257, 40), 2);
  EXPECT_EQ(m10k_blocks(8192, 1), 1);
  EXPECT_EQ(m10k_blocks(16384, 96), 160);  // the paper's 16384 x 96-bit map memory
  EXPECT_EQ(m10k_blocks(2048, 96), 20);
}

TEST(Budget, PaperConfigurationFitsWithRoomToSpare) {
  const Budget b = budget(Params{}, DesignOptions{});
  EXPECT_TRUE(b.fits());
  EXPECT_EQ(b.memory_bits(), 2 * 2048 * 96 + 2 * 2048 * 8 + 16384 * 96);
  EXPECT_EQ(b.memory_blocks(), 204);
  EXPECT_EQ(b.dsps(), 28);
  EXPECT_LE(b.dsps(), kPaperDsps);
}

TEST(Budget, ConfigurationsThatCannotFitAreNamed) {
  Params big;
  big.scan.map_capacity = 32768;
  const Budget b = budget(big, DesignOptions{});
  EXPECT_FALSE(b.fits());
  ASSERT_EQ(b.problems().size(), 1u);
  EXPECT_NE(b.problems()[0].find("M10K blocks"), std::string::npos);
  DesignOptions four;
  four.voxel_units = 4;
  Params wide;
  wide.paper.quadrant_capacity = 8192;
  EXPECT_FALSE(budget(wide, four).fits());
  EXPECT_TRUE(budget(Params{}, four).fits());
}

Counters scan_counters(std::uint32_t points, std::uint32_t per_quadrant, std::uint32_t voxels, std::uint32_t map) {
  Counters c{};
  c[ESOC_C_POINTS_IN] = points;
  c[ESOC_C_KEPT] = 4 * per_quadrant;
  for (int q = 0; q < 4; ++q) {
    c[ESOC_C_QUAD_COUNT + q] = per_quadrant;
    c[ESOC_C_VOXEL_COUNT + q] = voxels;
  }
  c[ESOC_C_MAP_SIZE] = map;
  return c;
}

TEST(Cycles, FollowTheTripCountsOfEachLoop) {
  const CycleAssumptions a;
  InnerTrips trips;
  for (auto& t : trips.voxel) t = 100000;
  trips.map_update = 500000;
  const Counters c = scan_counters(28800, 1000, 100, 5400);
  const StageCycles s = scan_cycles(Outcome::Integrated, c, trips, 5000, a);
  EXPECT_EQ(s.scope, 2 * (28800 + 100));
  EXPECT_EQ(s.scatter, 4000 + 100);
  EXPECT_EQ(s.transform, 5000 + 100);
  EXPECT_EQ(s.voxel, 4 * (3000 + 100 + 1000 + 10 + 1000 + 10 + 100000 + 100 * 10));
  EXPECT_EQ(s.update, 3 * 5000 + 100 + 500000 + 400 * 10 + 3 * 5400 + 100);
  EXPECT_EQ(s.total, s.scope + s.scatter + s.voxel + s.update);  // the transform hides beside the scan stages
  CycleAssumptions serial = a;
  serial.overlap_transform = false;
  EXPECT_EQ(scan_cycles(Outcome::Integrated, c, trips, 5000, serial).total, s.total + s.transform);
  CycleAssumptions four = a;
  four.voxel_units = 4;
  EXPECT_EQ(scan_cycles(Outcome::Integrated, c, trips, 5000, four).voxel, s.voxel / 4);
}

TEST(Cycles, ARevisitOnlyTransformsTheMap) {
  const StageCycles s = scan_cycles(Outcome::Revisit, scan_counters(28800, 1000, 100, 5000), InnerTrips{}, 5000,
                                    CycleAssumptions{});
  EXPECT_EQ(s.total, 5000 + 100);
}

TEST(Budget, TheHashProgramFitsTheCycloneVsDspBlocks) {
  const Budget b = hash_budget(0.10);
  long sum = 0;
  for (const auto& u : b.dsp_uses) sum += u.dsps;
  EXPECT_EQ(b.dsps(), sum);
  EXPECT_LE(b.dsps(), kDspBlocks);
  EXPECT_TRUE(b.fits());
}

TEST(HashCycles, LinearProbingCostsTheTextbookProbes) {
  EXPECT_DOUBLE_EQ(probes_hit(0), 1);
  EXPECT_DOUBLE_EQ(probes_miss(0), 1);
  EXPECT_DOUBLE_EQ(probes_hit(0.5), 1.5);
  EXPECT_DOUBLE_EQ(probes_miss(0.5), 2.5);
}

TEST(HashCycles, FollowTheRandomAccessesOfEachKernel) {
  const HashAssumptions a;
  HashWork w;
  w.outcome = Outcome::Integrated;
  w.counters[ESOC_C_POINTS_IN] = 1000;
  w.counters[ESOC_C_KEPT] = 900;
  w.counters[ESOC_C_FLOOR] = 100;
  w.counters[ESOC_C_SCAN_VOXELS] = 200;
  w.counters[ESOC_C_MAP_APPENDED] = 10;
  w.counters[ESOC_C_REFITS] = 100;
  w.map_before = 0;  // an empty table: one probe each
  w.map_slots = 1 << 20;
  w.scan_slots = 1 << 30;
  const HashStageCycles s = hash_scan_cycles(w, a);
  EXPECT_EQ(sizeof(esoc_hash_point), 24u);  // 12 bytes in, 24 out, 32 a cycle
  EXPECT_DOUBLE_EQ(s.points, 1000 * 36.0 / 32 + 100);
  EXPECT_DOUBLE_EQ(s.scan, 1000 + 100 + 800 * probes_hit(200.0 / (1 << 30)) * 2 * 40);  // two dependent reads
  // a probe a voxel, then the list of planes: 270 probes one after another
  EXPECT_DOUBLE_EQ(s.merge, 200 * 40 + 270 * 40 + 100);
  // the 100 fits' 29 reads each at the random rate
  EXPECT_DOUBLE_EQ(s.refit, 100 * 29 * 2 + 40 + 100);
  EXPECT_EQ(s.rows, 0);
  EXPECT_DOUBLE_EQ(s.total, s.points + s.scan + s.merge + s.refit);
  // Registration: per iteration, 8 candidate reads per point at the random
  // rate, and the rows streamed to the sum.
  w.registration_points = 2048;
  w.iterations = 3;
  const HashStageCycles r = hash_scan_cycles(w, a);
  EXPECT_DOUBLE_EQ(r.rows, 3 * (2048 * 8 * 2 + 40));
  EXPECT_DOUBLE_EQ(r.sum, 3 * (2048 * 29 * 8 / 32.0 + 100));
  // A memory fast enough leaves the row's loop of 6 the bound.
  HashAssumptions fast = a;
  fast.random_interval = 0.5;
  EXPECT_DOUBLE_EQ(hash_scan_cycles(w, fast).rows, 3 * (2048 * 6 + 40));
  // A scan the gate skips is registered, not merged.
  w.outcome = Outcome::Skipped;
  EXPECT_DOUBLE_EQ(hash_scan_cycles(w, a).total, r.rows + r.sum);
}

}  // namespace
}  // namespace esoc::fpga
