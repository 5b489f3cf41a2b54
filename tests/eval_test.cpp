// The evaluator's own correctness: voxel averaging, surface distances, and
// scores that are right for a perfect, a shifted and an empty map.
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "common/esoc_hash.h"
#include "eval/evaluate.hpp"
#include "eval/nearest.hpp"
#include "eval/quality.hpp"
#include "support/support.hpp"
#include "eval/voxel_grid.hpp"
#include "sim/world.hpp"
#include "io/world_file.hpp"

namespace esoc::test {
namespace {

TEST(VoxelAverage, EmitsOneCentroidPerCellInKeyOrder) {
  const std::vector<float> xyz = {0.01f, 0.01f, 0.01f, 0.03f, 0.05f, 0.07f, 0.25f, 0.0f, 0.0f, -0.05f, 0.0f, 0.0f};
  const auto c = eval::voxel_average(xyz, 0.1);
  ASSERT_EQ(c.size(), 9u);
  EXPECT_FLOAT_EQ(c[0], -0.05f);  // cell x = -1 first
  EXPECT_FLOAT_EQ(c[3], 0.02f);   // the two points of cell (0, 0, 0) averaged
  EXPECT_FLOAT_EQ(c[5], 0.04f);
  EXPECT_FLOAT_EQ(c[6], 0.25f);
}

TEST(VoxelAverage, AGrowingTableKeepsEveryCellsSum) {
  // Seeded points over far more cells than the table starts with, the grid
  // corners among them, against per-cell sums kept in an ordered map.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<float> xyz;
  for (int i = 0; i < 60000; ++i) xyz.insert(xyz.end(), {u(rng), u(rng), u(rng) * 0.1f});
  const float edge = 0.125f * ESOC_KEY_HALF, top = edge - 0.0625f;  // in the grid's lowest and highest cells
  xyz.insert(xyz.end(), {-edge, -edge, -edge, top, top, top});
  std::map<std::array<long long, 3>, std::array<double, 4>> cells;
  for (std::size_t i = 0; i < xyz.size(); i += 3) {
    auto& c = cells[{static_cast<long long>(std::floor(xyz[i] / 0.125)), static_cast<long long>(std::floor(xyz[i + 1] / 0.125)),
                     static_cast<long long>(std::floor(xyz[i + 2] / 0.125))}];
    for (int a = 0; a < 3; ++a) c[a] += xyz[i + a];
    c[3] += 1;
  }
  const auto got = eval::voxel_average(xyz, 0.125);
  ASSERT_EQ(got.size(), 3 * cells.size());
  std::size_t k = 0;
  for (const auto& [key, c] : cells) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(got[k + a], static_cast<float>(c[a] / c[3])) << k / 3;
    k += 3;
  }
}

TEST(VoxelAverage, RejectsPointsOutsideTheKeyRange) {
  eval::VoxelAverage grid(0.02);
  EXPECT_THROW(grid.add(1e5f, 0, 0), std::out_of_range);
  EXPECT_THROW(eval::VoxelAverage(0.0), std::invalid_argument);
}

TEST(SurfaceDistance, MeasuresToTheNearestFaceOfRoomOrBox) {
  sim::World w;
  w.room = Eigen::Vector3d(4, 4, 2);
  w.boxes = {{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 1)}};
  EXPECT_NEAR(sim::surface_distance(w, {3.5, 3.0, 1.0}), 0.5, 1e-12);   // east wall
  EXPECT_NEAR(sim::surface_distance(w, {1.5, 1.5, 1.2}), 0.2, 1e-12);   // above the box
  EXPECT_NEAR(sim::surface_distance(w, {1.5, 1.5, 0.5}), 0.5, 1e-12);   // inside the box
  EXPECT_NEAR(sim::surface_distance(w, {2.3, 2.4, 0.5}), 0.5, 1e-12);   // beside its corner
  EXPECT_NEAR(sim::surface_distance(w, {3.0, 0.5, 0.0}), 0.0, 1e-12);   // on the floor
}

TEST(WorldFile, RoundTripsAndRejectsMalformedLines) {
  const std::string dir = temp_dir("world");
  const sim::World w = sim::furnished_room(5);
  write_world(dir + "/world.txt", w);
  const sim::World r = read_world(dir + "/world.txt");
  ASSERT_EQ(r.boxes.size(), w.boxes.size());
  EXPECT_EQ(r.room, w.room);
  EXPECT_EQ(r.boxes.back().max, w.boxes.back().max);
  std::ofstream(dir + "/bad.txt") << "room 1 2 3\nbox 0 0 0 1 1\n";
  try {
    read_world(dir + "/bad.txt");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/bad.txt:2: box: expected 6 numbers, found 5"), std::string::npos)
        << e.what();
  }
}

// A truth cloud on a plane, scored by the distance to that cloud.
std::vector<float> plane(float z) {
  std::vector<float> xyz;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) xyz.insert(xyz.end(), {0.02f * i, 0.02f * j, z});
  return xyz;
}

eval::CloudQuality score(const std::vector<float>& map, const std::vector<float>& truth) {
  const eval::Nearest near(truth);
  return eval::assess(
      map, [&](const Eigen::Vector3d& p) { return near.distance(float(p.x()), float(p.y()), float(p.z())); }, truth,
      eval::QualityOptions{});
}

TEST(Assess, MapEqualToTheTruthScoresNoErrorAndFullCoverage) {
  const auto truth = plane(0.5f);
  const auto q = score(truth, truth);
  EXPECT_EQ(q.error_share, 0.0);
  EXPECT_EQ(q.coverage_share, 1.0);
  EXPECT_EQ(q.points, 3600u);
  EXPECT_NEAR(q.mean_spacing_m, 0.02, 1e-6);
  EXPECT_FLOAT_EQ(q.max.x(), 1.18f);
}

TEST(Assess, MapShiftedByTenCentimetresScoresHighError) {
  const auto q = score(plane(0.6f), plane(0.5f));
  EXPECT_EQ(q.error_share, 1.0);
  EXPECT_NEAR(q.mean_error_m, 0.1, 1e-6);
  EXPECT_EQ(q.coverage_share, 1.0);  // 10 cm is still within the 15 cm coverage radius
  EXPECT_EQ(score(plane(0.7f), plane(0.5f)).coverage_share, 0.0);
}

TEST(Assess, SparseMapCoversOnlyWhatItIsNear) {
  const auto truth = plane(0.5f);
  const std::vector<float> corner = {0.0f, 0.0f, 0.5f};
  const auto q = score(corner, truth);
  EXPECT_EQ(q.error_share, 0.0);
  EXPECT_GT(q.coverage_share, 0.0);
  EXPECT_LT(q.coverage_share, 0.05);
}

TEST(Assess, EmptyMapIsAnErrorNotAPerfectScore) {
  EXPECT_THROW(score({}, plane(0.5f)), std::invalid_argument);
  EXPECT_THROW(score(plane(0.5f), {}), std::invalid_argument);
}

}  // namespace
}  // namespace esoc::test
