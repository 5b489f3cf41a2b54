// The hash engine (--engine hash): kernels equal to the reference bit for bit,
// its semantics, its drops, and its accuracy against the paper's engine.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "eval/evaluate.hpp"
#include "core/pipeline.hpp"
#include "core/reference_stages.hpp"
#include "sim/lidar.hpp"
#include "opencl/opencl_hash_backend.hpp"
#include "support/support.hpp"
#include "sim/trajectory.hpp"

namespace esoc::test {
namespace {

Params hash_params() {
  Params p = hash_engine_defaults(Params{});
  p.scan.max_range_m = 5.0;
  p.scan.input_capacity = 50000;
  p.scan.map_capacity = 100000;
  p.hash.min_points = 1;  // the hand-made scans below put one point in a voxel
  return p;
}

Pose3 pose_at(double x, double y, double yaw, double pitch = 0) {
  return pose_xyz_rpy(x, y, 0.4, 0, pitch, yaw);
}

struct Step {
  std::vector<float> scan;
  Pose3 pose;
};

// Runs the steps on a backend; returns each step's counters and the final map.
std::pair<std::vector<Counters>, std::vector<float>> run(const std::string& backend, const Params& p,
                                                         const std::vector<Step>& steps) {
  auto b = make_hash(backend, p);
  std::vector<Counters> counters;
  for (const auto& s : steps) {
    b->hash_scan(s.scan.data(), static_cast<std::uint32_t>(s.scan.size() / 3), rigid_of(s.pose));
    b->hash_merge();
    counters.push_back(b->finish(nullptr));
  }
  return {counters, b->read_map()};
}

void expect_backends_agree(const Params& p, const std::vector<Step>& steps) {
  const auto ref = run("reference", p, steps);
  const auto cl = run("opencl", p, steps);
  ASSERT_EQ(ref.first.size(), cl.first.size());
  for (std::size_t i = 0; i < ref.first.size(); ++i) EXPECT_EQ(ref.first[i], cl.first[i]) << "step " << i;
  EXPECT_TRUE(same_bits(ref.second, cl.second));
}

TEST(HashEngine, KernelsMatchReferenceOnSeededScansAndPoses) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3, 3), a(-3.2, 3.2), tilt(-0.3, 0.3);
  std::vector<Step> steps;
  for (std::uint64_t k = 0; k < 6; ++k) steps.push_back({random_cloud(k + 1, 20000, 6.0f), pose_at(u(rng), u(rng), a(rng), tilt(rng))});
  expect_backends_agree(hash_params(), steps);
  Params sparse = hash_params();
  sparse.hash.min_points = 2;  // random points in 6 m: many voxels of one point
  expect_backends_agree(sparse, steps);
}

TEST(HashEngine, KernelsMatchReferenceOnEdgeCases) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<float> edges = {nan, 0, 0, 0, inf, 0, 0.1f, 0.2f, 0.3f, -0.1f, -0.2f, 0.3f, 0.0f, 0.0f, 0.0f,
                              -0.0f, -0.0f, 0.0f, 0.0999999f, 0.1f, 0.05f, 0.5f, 0.5f, -0.38f, 0.5f, 0.5f, -0.381f};
  for (int i = -20; i <= 20; ++i) edges.insert(edges.end(), {0.1f * i, -0.1f * i, 0.05f * i});  // cell borders
  expect_backends_agree(hash_params(), {{{}, Pose3::Identity()}, {edges, Pose3::Identity()}, {edges, pose_at(-1.05, 2.35, 1.0)}});
}


// On a CPU device a hash_points work-item decides a run of points: scans
// whose last run is short, one point long or full decide every point.
TEST(HashEngine, KernelsMatchReferenceWhateverTheScansLastRunOfPoints) {
  for (const std::uint32_t n : {1u, 2u, 15u, 16u, 17u, 31u, 33u, 4095u, 65537u}) {
    std::vector<Step> steps;
    for (std::uint64_t k = 0; k < 2; ++k) steps.push_back({random_cloud(n + k, n, 6.0f), pose_at(0.3 * k, 0.1, 0.2 * k)});
    expect_backends_agree(hash_params(), steps);
  }
}
TEST(HashEngine, VectorisedDecisionsEqualThePerPointFunctionBitForBit) {
  // reference::classify_chunk is compiled for SIMD (an AVX2 clone on x86);
  // each lane must decide exactly as the scalar esoc_hash_classify does.
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float tiny = std::numeric_limits<float>::denorm_min(), big = std::numeric_limits<float>::max();
  std::vector<float> xyz = random_cloud(11, 5000, 7.0f);
  const float nasty[] = {nan, -nan, inf, -inf, big, -big, tiny, -tiny, 0.0f, -0.0f, 4.9999f, 5.0f, -0.38f, -0.381f};
  for (float a : nasty)
    for (float b : {0.0f, 1.5f, -0.05f, nan}) xyz.insert(xyz.end(), {a, b, 0.2f, b, a, -0.1f, 0.3f, b, a});
  // Leaf 1 mm, 1048.5 m from the origin: the cells straddle the key range's end (2^20).
  Params p = hash_params();
  p.hash.leaf_m = 0.001;
  const Pose3 poses[] = {pose_at(0.3, -0.2, 1.1, 0.2), pose_at(1048.5, -1048.5, 0.3, 0.1)};
  for (int k = 0; k < 2; ++k) {
    const esoc_rigid m = rigid_of(poses[k]);
    const auto n = static_cast<std::uint32_t>(xyz.size() / 3);
    std::array<std::uint32_t, 5> outcomes{};
    for (std::uint32_t first = 0; first < n; first += reference::DecidedChunk::kPoints) {
      const std::uint32_t size = std::min(n - first, reference::DecidedChunk::kPoints);  // the last chunk is partial
      reference::DecidedChunk simd;
      reference::classify_chunk(xyz.data() + 3 * first, size, p.scan.max_range_sq(), m, p.scan.scale_f(), p.scan.floor_fixed(),
                                p.hash.inv_leaf(), simd);
      for (std::uint32_t j = 0; j < size; ++j) {
        const std::uint32_t i = first + j;
        const esoc_hash_point one = esoc_hash_classify({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}, p.scan.max_range_sq(),
                                                       m, p.scan.scale_f(), p.scan.floor_fixed(), p.hash.inv_leaf());
        ASSERT_EQ(simd.status[j], one.status) << "point " << i;
        ASSERT_EQ(simd.key[j], one.key) << "point " << i;
        ASSERT_EQ(simd.x[j], one.x) << "point " << i;
        ASSERT_EQ(simd.y[j], one.y) << "point " << i;
        ASSERT_EQ(simd.z[j], one.z) << "point " << i;
        ++outcomes.at(one.status);
      }
    }
    for (std::uint32_t status : {ESOC_POINT_VOXEL, ESOC_POINT_NONFINITE, ESOC_POINT_OUT_OF_RANGE, ESOC_POINT_FLOOR})
      EXPECT_GT(outcomes[status], 0u) << "status " << status;
    if (k == 1) {
      EXPECT_GT(outcomes[ESOC_POINT_OFF_GRID], 0u);
    }
  }
}

TEST(HashEngine, AScaleThatWouldOverflowWorldCoordinatesIsRefused) {
  Params p = hash_params();
  p.scan.scale = 10000;
  EXPECT_NO_THROW(p.validate());
  p.scan.scale = 20000;  // 100 km would be 2e9 units: past 2^30
  try {
    p.validate();
    ADD_FAILURE() << "scale 20000 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter scale"), std::string::npos) << e.what();
  }
  p.engine = Engine::Paper;  // the paper's map is sensor-local: range * scale bounds it
  p.registration.mode = Registration::Off;
  EXPECT_NO_THROW(p.validate());
}

TEST(HashEngine, PointsBeyondTheWorldLimitAreCountedAsKeyRange) {
  const Params p = hash_params();
  Pose3 far = Pose3::Identity();
  far.translation() = Eigen::Vector3d(99999.5, 0, 0);
  const std::vector<Step> steps = {{{0.2f, 0, 0.1f, 0.8f, 0, 0.1f}, far}};
  expect_backends_agree(p, steps);
  const auto [counters, map] = run("reference", p, steps);
  EXPECT_EQ(counters[0][ESOC_C_KEY_RANGE], 1u);  // 99999.5 + 0.8 m is past 100 km
  EXPECT_EQ(map.size(), 3u);
}

TEST(HashEngine, OverflowsAreCountedLikeTheReference) {
  Params p = hash_params();
  p.scan.input_capacity = 5000;  // decimation
  p.scan.map_capacity = 700;     // a full map
  const std::vector<Step> steps = {{random_cloud(8, 30000, 4.0f), Pose3::Identity()},
                                   {random_cloud(9, 30000, 4.0f), pose_at(0.5, 0, 0.2)}};
  expect_backends_agree(p, steps);
  const auto [counters, map] = run("reference", p, steps);
  EXPECT_GT(counters[0][ESOC_C_INPUT_CAP], 0u);
  EXPECT_LE(counters[0][ESOC_C_KEPT], p.scan.input_capacity);
  EXPECT_GT(counters[1][ESOC_C_MAP_DROP], 0u);
  EXPECT_EQ(map.size() / 3, p.scan.map_capacity);
  EXPECT_EQ(counters[1][ESOC_C_MAP_MATCHED] + counters[1][ESOC_C_MAP_APPENDED] + counters[1][ESOC_C_MAP_DROP],
            counters[1][ESOC_C_SCAN_VOXELS]);
}

TEST(HashEngine, AVoxelIsTheMeanOfItsPointsInFixedPoint) {
  const auto [counters, map] = run("reference", hash_params(), {{{0.11f, 0.12f, 0.13f, 0.15f, 0.18f, 0.19f}, Pose3::Identity()}});
  ASSERT_EQ(map.size(), 3u);
  EXPECT_EQ(counters[0][ESOC_C_SCAN_VOXELS], 1u);
  EXPECT_EQ(map[0], 130 * 0.001f);
  EXPECT_EQ(map[1], 150 * 0.001f);
  EXPECT_EQ(map[2], 160 * 0.001f);
}

TEST(HashEngine, ASparseVoxelNextToADenseOneIsDroppedAndAnIsolatedOneIsKept) {
  // Minimum 3. Cell (1, 1, 1) holds three points; one point in the face
  // neighbour (2, 1, 1) and two in the corner neighbour (0, 0, 0) are taken
  // for its outliers, dropped and counted as sparse; one point alone in
  // (5, 5, 5) and one in (3, 1, 1), next only to the sparse (2, 1, 1), are
  // kept. A second scan's sparse voxel in the mapped cell (5, 5, 5) is
  // matched, and its lone point in (2, 1, 1), dense-free this time, mapped.
  Params p = hash_params();
  p.hash.min_points = 3;
  const std::vector<Step> steps = {{{0.11f, 0.12f, 0.13f, 0.15f, 0.18f, 0.19f, 0.12f, 0.14f, 0.16f,  // (1, 1, 1)
                                     0.21f, 0.15f, 0.15f,                                          // (2, 1, 1)
                                     0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f,                     // (0, 0, 0)
                                     0.55f, 0.55f, 0.55f,                                          // (5, 5, 5)
                                     0.35f, 0.15f, 0.15f},                                         // (3, 1, 1)
                                    Pose3::Identity()},
                                   {{0.52f, 0.52f, 0.52f, 0.25f, 0.15f, 0.15f}, Pose3::Identity()}};
  expect_backends_agree(p, steps);
  const auto [counters, map] = run("reference", p, steps);
  EXPECT_EQ(counters[0][ESOC_C_SCAN_VOXELS], 5u);
  EXPECT_EQ(counters[0][ESOC_C_SPARSE], 3u);
  EXPECT_EQ(counters[0][ESOC_C_MAP_APPENDED], 3u);
  EXPECT_EQ(counters[1][ESOC_C_MAP_MATCHED], 1u);
  EXPECT_EQ(counters[1][ESOC_C_MAP_APPENDED], 1u);
  EXPECT_EQ(counters[1][ESOC_C_SPARSE], 0u);
  // In key order (x, then y, then z), centroids in mm, truncated: (380, 440, 480) / 3 first.
  const std::vector<int> expected_mm = {126, 146, 160, 250, 150, 150, 350, 150, 150, 550, 550, 550};
  ASSERT_EQ(map.size(), expected_mm.size());
  for (std::size_t i = 0; i < map.size(); ++i) EXPECT_EQ(map[i], expected_mm[i] * 0.001f) << i;
  p.hash.min_points = 0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(HashEngine, NeighbourKeysStayOnTheirAxisAtTheKeyRangesEnds) {
  const auto key = [](esoc_u64 x, esoc_u64 y, esoc_u64 z) { return x << 42 | y << 21 | z; };
  const esoc_u64 last = 2 * ESOC_KEY_HALF - 1;
  EXPECT_EQ(esoc_offset_key(key(0, 5, 7), 1, -1, 1), key(1, 4, 8));
  EXPECT_EQ(esoc_offset_key(key(0, 5, 7), -1, 0, 0), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(3, 0, 7), 0, -1, 0), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(3, 5, 0), 0, 0, -1), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(last, 5, 7), 1, 0, 0), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(3, last, 7), 0, 1, 0), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(3, 5, last), 0, 0, 1), ESOC_EMPTY_KEY);
  EXPECT_EQ(esoc_offset_key(key(last, last, last), -1, -1, -1), key(last - 1, last - 1, last - 1));
  EXPECT_EQ(esoc_offset_key(key(last, last, last), 0, 0, 0), key(last, last, last));
}

TEST(HashEngine, ScanNumbersStartOverAtOneAndThenAskForAFreedTable) {
  // A scan-table slot is free unless it holds the current scan's number, so
  // the number must never come back to one a slot may still hold: the first
  // scan and the one after 65535 scans free the whole table (and the map
  // slots' plane-fit marks, 16-bit, are cleared).
  std::uint32_t number = 0;
  EXPECT_TRUE(advance_scan_number(number));
  EXPECT_EQ(number, 1u);
  EXPECT_FALSE(advance_scan_number(number));
  EXPECT_EQ(number, 2u);
  number = ESOC_LAST_SCAN_NUMBER - 1;
  EXPECT_FALSE(advance_scan_number(number));
  EXPECT_EQ(number, ESOC_LAST_SCAN_NUMBER);
  EXPECT_TRUE(advance_scan_number(number));
  EXPECT_EQ(number, 1u);
  EXPECT_EQ(free_scan_slot().key, ESOC_EMPTY_KEY);
  EXPECT_EQ(free_scan_slot().scan, 0u);
}

TEST(HashEngine, LargeTablesStartOnAHugePageAndAGrownMapKeepsItsVoxels) {
  // A huge page covers a 2 MiB aligned range only: a table that is not so
  // aligned lies on 4 KiB pages at its ends, or wholly when smaller than
  // two huge pages.
  MapTable map = rehash_map({}, kInitialMapSlots);
  ASSERT_GE(sizeof(esoc_map_slot) * map.size(), kHugePageBytes);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(map.data()) % kHugePageBytes, 0u);
  const std::uint32_t mask = kInitialMapSlots - 1;
  for (std::uint64_t k = 0; k < 1000; ++k) map[esoc_map_find(map.data(), k * 7919, mask)].key = k * 7919;
  const MapTable grown = rehash_map(map, 4 * kInitialMapSlots);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(grown.data()) % kHugePageBytes, 0u);
  for (std::uint64_t k = 0; k < 1000; ++k)
    EXPECT_EQ(grown[esoc_map_find(grown.data(), k * 7919, 4 * kInitialMapSlots - 1)].key, k * 7919);
  const Table<esoc_scan_slot> small(16, free_scan_slot());  // below a huge page: an ordinary block
  EXPECT_EQ(small.back().key, ESOC_EMPTY_KEY);
}

// A map slot marks the scan that last fitted its plane with the scan's
// 16-bit number. After ESOC_LAST_SCAN_NUMBER scans the numbers start over:
// a new scan numbered 1 must fit again the planes scan 1 fitted, or the
// planes beside its new voxels go stale. The map of a wall's two halves,
// the second after the numbers started over, has the planes of the same
// two scans mapped one after the other, on both backends.
TEST(HashEngine, PlanesAreFittedAgainAfterTheScanNumbersStartOver) {
  Params p = hash_params();
  p.registration.points = 4096;
  auto wall = [](float from, float to) {
    std::vector<float> xyz;
    for (float y = from; y < to; y += 0.02f)
      for (float z = -0.3f; z < 0.5f; z += 0.02f) xyz.insert(xyz.end(), {2.0f, y, z});
    return xyz;
  };
  const std::vector<float> left = wall(-1.0f, 0.0f), right = wall(0.0f, 1.0f);
  auto system_after = [&](const std::string& backend, std::uint32_t empty_scans) {
    auto b = make_hash(backend, p);
    auto scan = [&](const std::vector<float>& xyz) {
      b->hash_scan(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3), rigid_of(Pose3::Identity()));
      b->hash_merge();
      b->finish(nullptr);
    };
    scan(left);
    for (std::uint32_t i = 0; i < empty_scans; ++i) scan({});
    scan(right);
    std::vector<float> both = left;
    both.insert(both.end(), right.begin(), right.end());
    b->set_registration_points(both);
    const RegistrationSystem s = b->registration_system(rigid_of(pose_at(0.01, 0, 0.01)), 0.01f, 0.001f);
    b->finish(nullptr);
    return s;
  };
  const RegistrationSystem fresh = system_after("reference", 0);
  EXPECT_GT(fresh[ESOC_REG_N], 0);
  for (const std::string backend : {"reference", "opencl"})
    EXPECT_EQ(system_after(backend, ESOC_LAST_SCAN_NUMBER - 1), fresh) << backend;
}

// The OpenCL backend fits the listed planes a work-item each, each of its
// kRefitItems work-items every kRefitItems-th plane. A wall of more voxels
// than that (so that work-items fit several) lists as many planes on both
// backends, each once, and the planes give the same registration system.
TEST(HashEngine, PlanesFittedAtOnceEqualThoseFittedInTurn) {
  Params p = hash_params();
  p.scan.max_range_m = 10;
  p.registration.points = 16384;
  std::vector<float> wall;
  for (float y = -4.0f; y < 4.0f; y += 0.05f)
    for (float z = -0.3f; z < 3.0f; z += 0.05f) wall.insert(wall.end(), {3.0f, y, z + 0.02f * std::sin(7 * y)});
  std::vector<float> some;  // every 4th point: registration's
  for (std::size_t i = 0; i < wall.size(); i += 12) some.insert(some.end(), &wall[i], &wall[i + 3]);
  Counters counters[2];
  RegistrationSystem systems[2];
  const char* backends[2] = {"reference", "opencl"};
  for (int b = 0; b < 2; ++b) {
    auto engine = make_hash(backends[b], p);
    engine->hash_scan(wall.data(), static_cast<std::uint32_t>(wall.size() / 3), rigid_of(Pose3::Identity()));
    engine->hash_merge();
    counters[b] = engine->finish(nullptr);
    engine->set_registration_points(some);
    systems[b] = engine->registration_system(rigid_of(pose_at(0.01, 0.01, 0.01)), 0.04f, 0.01f);
    engine->finish(nullptr);
  }
  EXPECT_GT(counters[0][ESOC_C_REFITS], 2 * kRefitItems);
  EXPECT_EQ(counters[0][ESOC_C_REFITS], counters[0][ESOC_C_MAP_SIZE]);  // each voxel of the new map once
  EXPECT_EQ(counters[1][ESOC_C_REFITS], counters[0][ESOC_C_REFITS]);
  EXPECT_GT(systems[0][ESOC_REG_N], 1000);
  EXPECT_EQ(systems[1], systems[0]);
}

TEST(HashEngine, AVoxelAtTheKeyRangesEndHasNoNeighbourAcrossIt) {
  // At a 1 mm leaf the key range ends at +-1048.576 m. The cell below z's
  // lowest, by packed key arithmetic, would be the highest z of the y row
  // below, 2 km away: three points there must not make the lone point at the
  // lowest z an outlier, on either backend.
  Params p = hash_params();
  p.hash.leaf_m = 0.001;
  p.scan.max_range_m = 1100;
  p.registration.mode = Registration::Off;  // its lever arms are bounded to 200 m
  p.scan.floor_z_m = -1100;
  p.hash.min_points = 3;
  const std::vector<Step> steps = {{{0.0005f, 0.0005f, -1048.5755f, 0.0005f, -0.0005f, 1048.5755f,
                                     0.0005f, -0.0005f, 1048.5755f, 0.0005f, -0.0005f, 1048.5755f},
                                    Pose3::Identity()}};
  expect_backends_agree(p, steps);
  const auto [counters, map] = run("reference", p, steps);
  EXPECT_EQ(counters[0][ESOC_C_SCAN_VOXELS], 2u);
  EXPECT_EQ(counters[0][ESOC_C_KEY_RANGE], 0u);
  EXPECT_EQ(counters[0][ESOC_C_SPARSE], 0u);
  EXPECT_EQ(counters[0][ESOC_C_MAP_APPENDED], 2u);
}

TEST(HashEngine, TheMapIsInTheWorldFrameAndTheFirstViewStays) {
  // The same world cell from two poses: one voxel, holding the first view;
  // the second view is counted as matched and changes nothing.
  const Pose3 a = pose_at(0, 0, 0), b = pose_at(1.0, 0.5, 0.7);
  const Eigen::Vector3d world(1.23, 0.77, 0.55);
  auto in = [&](const Pose3& pose, const Eigen::Vector3d& offset) {
    const Eigen::Vector3d p = pose.inverse() * (world + offset);
    return std::vector<float>{float(p.x()), float(p.y()), float(p.z())};
  };
  const std::vector<Step> steps = {{in(a, {0, 0, 0}), a}, {in(b, {0.01, 0.01, 0.01}), b}};
  const auto [counters, map] = run("reference", hash_params(), steps);
  ASSERT_EQ(map.size(), 3u);
  EXPECT_EQ(counters[1][ESOC_C_MAP_MATCHED], 1u);
  EXPECT_EQ(counters[1][ESOC_C_MAP_APPENDED], 0u);
  EXPECT_NEAR(map[0], 1.23, 0.0015);
  EXPECT_NEAR(map[1], 0.77, 0.0015);
  EXPECT_NEAR(map[2], 0.55, 0.0015);
  expect_backends_agree(hash_params(), steps);
}

TEST(HashEngine, PipelineMapsEqualOnBothBackendsAndAreNoLessAccurateThanThePaperEngine) {
  const sim::World world = sim::furnished_room(1);
  const std::vector<Pose3> poses = sim::loop_around_table(sim::Drive{});
  std::mt19937_64 rng(1);
  sim::Lidar sensor;
  sensor.range_noise_m = 0.01;
  std::vector<std::vector<float>> scans;
  for (const auto& pose : poses) scans.push_back(sim::scan(world, pose, sensor, rng));
  auto map_with = [&](const std::string& backend, const Params& p) {
    Pipeline pipeline = pipeline_on(backend, p);
    for (std::size_t i = 0; i < scans.size(); ++i) pipeline.process(i, scans[i], poses[i]);
    return pipeline.map(Frame::World);
  };
  Params hash = hash_engine_defaults(Params{});
  hash.scan.map_capacity = 1 << 16;
  const auto hash_ref = map_with("reference", hash);
  EXPECT_TRUE(same_bits(hash_ref, map_with("opencl", hash)));
  const auto score = [&](const std::vector<float>& map) {
    MemorySource source(scans, poses);
    return eval::evaluate(map, source, poses, poses, eval::mapped_scans(poses, Params{}), world, Params{},
                          eval::QualityOptions{})
        .map;
  };
  const eval::CloudQuality h = score(hash_ref), paper = score(map_with("reference", Params{}));
  EXPECT_LE(h.error_share, paper.error_share + 0.001);
  EXPECT_GE(h.coverage_share, paper.coverage_share);
}

// The engine's own defaults (the CLI's), a sensor pitched on its mount (a
// world frame that mixes every axis), and the fixed launch geometry of
// hash_points: OpenCL C contracts a * b + c into an FMA unless the program
// says otherwise, which this caught when a program's first include was a
// per-point header.
TEST(HashEngine, ATiltedDriveMapsEqualOnBothBackendsAtTheDefaultCapacities) {
  const sim::World world = sim::furnished_room(2);
  sim::Drive drive;
  drive.mount_pitch_deg = 8;
  std::vector<Pose3> poses = sim::loop_around_table(drive);
  poses.resize(150);
  std::mt19937_64 rng(2);
  std::vector<std::vector<float>> scans;
  for (const auto& pose : poses) scans.push_back(sim::scan(world, pose, sim::Lidar{}, rng));
  Params p = hash_engine_defaults(Params{});
  auto map_with = [&](const std::string& backend) {
    Pipeline pipeline = pipeline_on(backend, p);
    for (std::size_t i = 0; i < scans.size(); ++i) pipeline.process(i, scans[i], poses[i]);
    return pipeline.map(Frame::World);
  };
  const auto ref = map_with("reference");
  EXPECT_GT(ref.size(), 3 * 1000u);
  EXPECT_TRUE(same_bits(ref, map_with("opencl")));
}

}  // namespace
}  // namespace esoc::test
