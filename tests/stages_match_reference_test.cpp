// Every kernel equals the CPU reference bit for bit: counters, intermediate
// buffers and map, on seeded random clouds and on the nasty cases.
#include <cmath>
#include <limits>
#include <random>

#include "core/pose.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// Both kernel variants: the PoCL one and the FPGA (on-chip) one.
const char* const kKernelVariants[] = {"opencl", "opencl-onchip"};

// Runs the scan stages on the reference and on each kernel variant and
// compares every buffer.
StageBuffers expect_scan_stages_match(const Params& p, const std::vector<float>& cloud) {
  auto ref = make_backend("reference", p);
  const StageBuffers a = run_scan_stages(*ref, cloud);
  for (const char* variant : kKernelVariants) {
    auto cl = make_backend(variant, p);
    EXPECT_TRUE(same_buffers(p, a, run_scan_stages(*cl, cloud))) << variant;
  }
  return a;
}

std::uint32_t sum4(const Counters& c, int base) {
  return c[base] + c[base + 1] + c[base + 2] + c[base + 3];
}

// Every point is accounted for: kept or dropped for a named reason.
void expect_points_accounted(const Counters& c) {
  EXPECT_EQ(c[ESOC_C_POINTS_IN], c[ESOC_C_NONFINITE] + c[ESOC_C_OUT_OF_RANGE] + c[ESOC_C_INPUT_CAP] + c[ESOC_C_KEPT]);
  EXPECT_EQ(c[ESOC_C_KEPT], c[ESOC_C_FLOOR] + sum4(c, ESOC_C_QUAD_COUNT) + sum4(c, ESOC_C_QUAD_DROP));
}

TEST(ScanStages, MatchReferenceOnSeededRandomClouds) {
  const Params p;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto c = expect_scan_stages_match(p, random_cloud(seed, 3000 * seed, 2.5f)).counters;
    expect_points_accounted(c);
    EXPECT_GT(c[ESOC_C_OUT_OF_RANGE], 0u);
    EXPECT_GT(sum4(c, ESOC_C_VOXEL_COUNT), 0u);
  }
}

TEST(ScanStages, MatchReferenceWhenEveryCapacityOverflows) {
  const Params p = small_capacities();
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto c = expect_scan_stages_match(p, random_cloud(seed, 5000, 2.0f)).counters;
    expect_points_accounted(c);
    EXPECT_GT(c[ESOC_C_INPUT_CAP], 0u);
    EXPECT_LE(c[ESOC_C_KEPT], p.scan.input_capacity);
    EXPECT_GT(sum4(c, ESOC_C_QUAD_DROP), 0u);
    EXPECT_GT(sum4(c, ESOC_C_VOXEL_DROP), 0u);
    for (int q = 0; q < 4; ++q) EXPECT_LE(c[ESOC_C_VOXEL_COUNT + q], p.paper.voxel_capacity);
  }
}

TEST(ScanStages, DecimationKeepsEveryKthPointInScope) {
  Params p = small_capacities();
  p.scan.input_capacity = 100;
  // 250 points in scope: k = ceil(250 / 100) = 3, so 84 are kept.
  std::vector<float> cloud;
  for (int i = 0; i < 250; ++i) cloud.insert(cloud.end(), {0.001f * i, 0.5f, 0.0f});
  const auto b = expect_scan_stages_match(p, cloud);
  EXPECT_EQ(b.counters[ESOC_C_KEPT], 84u);
  EXPECT_EQ(b.counters[ESOC_C_INPUT_CAP], 166u);
  EXPECT_EQ(b.kept[3], 0.003f);
}

TEST(ScanStages, NonFinitePointsAreCountedNotKept) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> cloud = {nan, 0, 0, 0, -inf, 0, 0, 0, inf, 0.5f, 0.5f, 0.1f, nan, nan, nan, 1e30f, 0, 0};
  const auto c = expect_scan_stages_match(Params{}, cloud).counters;
  EXPECT_EQ(c[ESOC_C_NONFINITE], 4u);
  EXPECT_EQ(c[ESOC_C_OUT_OF_RANGE], 1u);
  EXPECT_EQ(c[ESOC_C_KEPT], 1u);
}

TEST(ScanStages, EmptyScanProducesNoVoxels) {
  const auto c = expect_scan_stages_match(Params{}, {}).counters;
  EXPECT_EQ(c[ESOC_C_POINTS_IN], 0u);
  EXPECT_EQ(c[ESOC_C_KEPT], 0u);
  EXPECT_EQ(sum4(c, ESOC_C_VOXEL_COUNT), 0u);
}

TEST(ScanStages, RangeLimitIsInclusive) {
  // 1.5^2 + 1.2^2 + 0.7^2 is not exact in float; exactly 2.0 on one axis is.
  const std::vector<float> cloud = {2.0f, 0, 0, 0, -2.0f, 0, 2.0001f, 0, 0, 0, 0, 2.0001f};
  const auto c = expect_scan_stages_match(Params{}, cloud).counters;
  EXPECT_EQ(c[ESOC_C_KEPT], 2u);
  EXPECT_EQ(c[ESOC_C_OUT_OF_RANGE], 2u);
}

TEST(ScanStages, PointsOnTheAxesGoToTheQuadrantOfTheirRoundedValue) {
  // Quadrants are decided on the integer millimetres: -0.4 mm rounds to 0
  // (the x >= 0 / y >= 0 side), -0.6 mm to -1.
  const std::vector<float> cloud = {
      0.0f,     0.0f,     0.1f, -0.0f,     -0.0f, 0.1f, -0.0004f, -0.0004f,  0.1f, -0.0004f, 0.5f,  0.1f,  // Q1
      -0.0006f, 0.5f,     0.1f, -0.5f,     0.0f,  0.1f,                                                   // Q2
      -0.5f,    -0.0006f, 0.1f,                                                                           // Q3
      0.5f,     -0.0006f, 0.1f, 0.0f,      -0.5f, 0.1f};                                                  // Q4
  const auto c = expect_scan_stages_match(Params{}, cloud).counters;
  EXPECT_EQ(c[ESOC_C_QUAD_COUNT + 0], 4u);
  EXPECT_EQ(c[ESOC_C_QUAD_COUNT + 1], 2u);
  EXPECT_EQ(c[ESOC_C_QUAD_COUNT + 2], 1u);
  EXPECT_EQ(c[ESOC_C_QUAD_COUNT + 3], 2u);
}

TEST(ScanStages, FixedPointRoundsHalfToEven) {
  // 62.5, 187.5 and 312.5 mm are exact in float: they round to 62, 188, 312.
  const std::vector<float> cloud = {0.0625f, 0.1875f, 0.3125f, -0.0625f, -0.1875f, -0.3125f};
  const auto b = expect_scan_stages_match(Params{}, cloud);
  const std::size_t q3 = 3 * std::size_t{PaperParams{}.quadrant_capacity} * 2;
  EXPECT_EQ(std::vector<int>(b.quadrants.begin(), b.quadrants.begin() + 3), (std::vector<int>{62, 188, 312}));
  EXPECT_EQ(std::vector<int>(b.quadrants.begin() + q3, b.quadrants.begin() + q3 + 3),
            (std::vector<int>{-62, -188, -312}));
}

TEST(ScanStages, BothRoundingFormsRoundHalfToEvenAtEveryMagnitude) {
  // esoc_round_to_int as this compiler builds it (the reference, HLS) and the
  // truncation form (the kernels, i++) against std::nearbyint in the
  // default rounding mode: ties just above every power of two up to
  // 2^22 (beyond 2^23 floats have no halves), their neighbours, the ends of
  // the int range, and seeded floats of every exponent below 2^31.
  std::vector<float> values = {0.0f, -0.0f, 0.5f, -0.5f, 1.5f, -1.5f, 2.5f, 8388607.5f, -8388607.5f,
                               8388608.0f, 2147483520.0f, -2147483648.0f};
  for (int e = 0; e < 23; ++e) {
    const float tie = std::ldexp(1.0f, e) + 0.5f;
    for (const float v : {tie, std::nextafter(tie, 0.0f), std::nextafter(tie, 1e30f)}) values.insert(values.end(), {v, -v});
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> mantissa(1.0f, 2.0f);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 100000; ++i) values.push_back((i % 2 ? -1.0f : 1.0f) * std::ldexp(mantissa(rng), exponent(rng)));
  for (const float v : values) {
    ASSERT_EQ(esoc_round_to_int(v), static_cast<esoc_i32>(std::nearbyint(v))) << v;
    ASSERT_EQ(esoc_round_by_truncation(v), static_cast<esoc_i32>(std::nearbyint(v))) << v;
  }
}

TEST(ScanStages, FloorCutKeepsPointsAtTheCutAndDropsBelow) {
  const std::vector<float> cloud = {0.5f, 0.5f, -0.380f, 0.5f, 0.5f, -0.3805f, 0.5f, 0.5f, -0.381f};
  const auto c = expect_scan_stages_match(Params{}, cloud).counters;
  EXPECT_EQ(c[ESOC_C_FLOOR], 1u);  // -0.3805 rounds half-even to -380 (kept), -381 is cut
  EXPECT_EQ(c[ESOC_C_QUAD_COUNT + 0], 2u);
}

TEST(VoxelFilter, PointsExactlyOneRadiusApartShareAVoxel) {
  // 100 mm apart on every axis: one voxel; 101 mm apart: two.
  const std::vector<float> same = {0.5f, 0.5f, 0.2f, 0.6f, 0.6f, 0.3f};
  auto b = expect_scan_stages_match(Params{}, same);
  EXPECT_EQ(b.counters[ESOC_C_VOXEL_COUNT], 1u);
  EXPECT_EQ(b.voxels[0], 550);
  const std::vector<float> apart = {0.5f, 0.5f, 0.2f, 0.601f, 0.5f, 0.2f};
  b = expect_scan_stages_match(Params{}, apart);
  EXPECT_EQ(b.counters[ESOC_C_VOXEL_COUNT], 2u);
}

TEST(VoxelFilter, AllPointsInOneVoxelBecomeOneCentroid) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(0.50f, 0.55f);
  std::vector<float> cloud;
  for (int i = 0; i < 1500; ++i) cloud.insert(cloud.end(), {u(rng), u(rng), u(rng)});
  const auto b = expect_scan_stages_match(Params{}, cloud);
  EXPECT_EQ(b.counters[ESOC_C_VOXEL_COUNT], 1u);
  EXPECT_EQ(b.counters[ESOC_C_QUAD_COUNT], 1500u);
}

TEST(VoxelFilter, CentroidTruncatesTowardZero) {
  // Q3 points (-500, -500, -101) and (-500, -500, -100): z mean -100.5 -> -100.
  const std::vector<float> cloud = {-0.5f, -0.5f, -0.101f, -0.5f, -0.5f, -0.100f};
  const auto b = expect_scan_stages_match(Params{}, cloud);
  ASSERT_EQ(b.counters[ESOC_C_VOXEL_COUNT + 2], 1u);
  const std::size_t at = 3 * std::size_t{PaperParams{}.voxel_capacity} * 2;
  EXPECT_EQ(b.voxels[at + 2], -100);
}

// Map stages, from a given map.
struct MapCase {
  std::vector<float> map;
  std::vector<float> scan;
};

void expect_map_stages_match(const Params& p, const MapCase& mc, const esoc_motion& m) {
  auto ref = make_backend("reference", p);
  auto cl = make_backend("opencl", p);
  auto onchip = make_backend("opencl-onchip", p);
  for (PaperBackend* b : {ref.get(), cl.get(), onchip.get()}) {
    b->load_map(mc.map);
    b->map_transform(m);
    b->scope_limit(mc.scan.data(), static_cast<std::uint32_t>(mc.scan.size() / 3));
    b->quadrant_scatter();
    b->voxel_filter();
    b->map_update();
  }
  const StageBuffers expected = ref->read_buffers();
  EXPECT_TRUE(same_buffers(p, expected, cl->read_buffers()));
  EXPECT_TRUE(same_buffers(p, expected, onchip->read_buffers())) << "on-chip variant";
}

TEST(MapStages, TransformAndUpdateMatchReferenceOnSeededMaps) {
  for (std::uint64_t seed = 21; seed <= 24; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f), a(-3.2f, 3.2f);
    const float theta = a(rng);
    const esoc_motion m{u(rng), u(rng), std::sin(theta), std::cos(theta)};
    expect_map_stages_match(Params{}, {random_cloud(seed, 5000, 2.0f), random_cloud(seed + 100, 6000, 2.0f)}, m);
  }
}

TEST(MapStages, RigidTransformMatchesReferenceOnSeededMaps) {
  for (std::uint64_t seed = 51; seed <= 54; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    Pose3 j = Pose3::Identity(), k = Pose3::Identity();
    k.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()).toRotationMatrix();
    k.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    auto ref = make_backend("reference", Params{});
    auto cl = make_backend("opencl", Params{});
    for (PaperBackend* b : {ref.get(), cl.get()}) {
      b->load_map(random_cloud(seed, 7000, 3.0f));
      b->map_transform_rigid(relative_rigid(j, k));
    }
    const std::vector<float> a = ref->read_map();
    EXPECT_TRUE(same_bits(a, cl->read_map()));
    EXPECT_FALSE(same_bits(a, random_cloud(seed, 7000, 3.0f)));
  }
}

TEST(MapStages, MapCapacityDropsMatchReference) {
  const Params p = small_capacities();
  expect_map_stages_match(p, {random_cloud(31, 280, 2.0f), random_cloud(32, 4000, 2.0f)}, {0.05f, -0.02f, 0.0f, 1.0f});
  auto ref = make_backend("reference", p);
  ref->load_map(random_cloud(31, 280, 2.0f));
  const auto scan = random_cloud(32, 4000, 2.0f);
  run_scan_stages(*ref, scan);
  ref->map_update();
  const Counters c = ref->finish(nullptr);
  EXPECT_EQ(c[ESOC_C_MAP_SIZE], p.scan.map_capacity);
  EXPECT_GT(c[ESOC_C_MAP_DROP], 0u);
  EXPECT_EQ(c[ESOC_C_MAP_MATCHED] + c[ESOC_C_MAP_APPENDED] + c[ESOC_C_MAP_DROP], sum4(c, ESOC_C_VOXEL_COUNT));
}

TEST(MapStages, MatchToleranceDecidesReplaceOrAppend) {
  // A voxel at (500, 500, 100) mm against map points 34 mm and 36 mm away.
  const std::vector<float> scan = {0.5f, 0.5f, 0.1f};
  for (float offset : {0.034f, 0.035f, 0.036f}) {
    SCOPED_TRACE(offset);
    const MapCase mc{{0.5f + offset, 0.5f, 0.1f}, scan};
    expect_map_stages_match(Params{}, mc, {0, 0, 0, 1});
  }
  auto ref = make_backend("reference", Params{});
  ref->load_map({0.534f, 0.5f, 0.1f, 0.4f, 0.4f, 0.1f});
  run_scan_stages(*ref, scan);
  ref->map_update();
  std::vector<float> map = ref->read_map();
  ASSERT_EQ(map.size(), 6u);
  EXPECT_EQ(map[0], 0.5f);  // replaced: the newer view wins
  ref->load_map({0.536f, 0.5f, 0.1f});
  run_scan_stages(*ref, scan);
  ref->map_update();
  EXPECT_EQ(ref->read_map().size(), 6u);  // appended
}

TEST(MapStages, InitMatchesReferenceAndConvertsByMultiplying) {
  const auto cloud = random_cloud(41, 8000, 2.0f);
  auto ref = make_backend("reference", Params{});
  auto cl = make_backend("opencl", Params{});
  for (PaperBackend* b : {ref.get(), cl.get()}) {
    run_scan_stages(*b, cloud);
    b->map_init();
  }
  const StageBuffers a = ref->read_buffers();
  EXPECT_TRUE(same_buffers(Params{}, a, cl->read_buffers()));
  ASSERT_GT(a.counters[ESOC_C_MAP_SIZE], 0u);
  EXPECT_EQ(a.map[0], static_cast<float>(a.voxels[0]) * 0.001f);
}

}  // namespace
}  // namespace esoc::test
