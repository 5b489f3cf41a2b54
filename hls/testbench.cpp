// The HLS testbench: every component against the CPU reference, bit for bit,
// stage by stage and over a whole simulated drive. Built twice, with the
// paper's capacities and with small ones that overflow.
#include <cmath>
#include <limits>

#include "hls_backend.hpp"
#include "core/paper_engine.hpp"
#include "core/pipeline.hpp"
#include "core/pose.hpp"
#include "sim/lidar.hpp"
#include "support/support.hpp"
#include "sim/trajectory.hpp"

namespace esoc::test {
namespace {

// The parameters the components were compiled for.
Params built() {
  Params p;
  p.scan.input_capacity = ESOC_INPUT_CAP;
  p.paper.quadrant_capacity = ESOC_QUAD_CAP;
  p.paper.voxel_capacity = ESOC_VOXEL_CAP;
  p.scan.map_capacity = ESOC_MAP_CAP;
  return p;
}

void expect_scan_components_match(const std::vector<float>& cloud) {
  const Params p = built();
  auto ref = make_backend("reference", p);
  hls::HlsBackend hls(p);
  const StageBuffers a = run_scan_stages(*ref, cloud);
  EXPECT_TRUE(same_buffers(p, a, run_scan_stages(hls, cloud)));
}

TEST(HlsComponents, ScanComponentsMatchReferenceOnSeededClouds) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_scan_components_match(random_cloud(seed, 4000 * seed, 2.5f));
  }
}

TEST(HlsComponents, ScanComponentsMatchReferenceOnEdgeCases) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  expect_scan_components_match({});
  expect_scan_components_match({nan, 0, 0, inf, 1, 1, 0.5f, 0.5f, 0.1f, 2.0f, 0, 0, 0, -2.0001f, 0});
  expect_scan_components_match({0.0f, 0.0f, 0.1f, -0.0004f, 0.5f, 0.1f, -0.0006f, 0.5f, 0.1f, 0.0625f, -0.1875f,
                                0.3125f, 0.5f, 0.5f, -0.380f, 0.5f, 0.5f, -0.381f});
  expect_scan_components_match({0.5f, 0.5f, 0.2f, 0.6f, 0.6f, 0.3f, 0.5f, -0.5f, 0.2f, 0.601f, -0.5f, 0.2f});
  std::vector<float> one_voxel;
  for (int i = 0; i < 3000; ++i) one_voxel.insert(one_voxel.end(), {0.5f + 1e-5f * (i % 50), 0.5f, 0.1f});
  expect_scan_components_match(one_voxel);
}

TEST(HlsComponents, MapHandlerMatchesReferenceOnSeededMaps) {
  const Params p = built();
  for (std::uint64_t seed = 21; seed <= 23; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f), a(-3.2f, 3.2f);
    const float theta = a(rng);
    const esoc_motion m{u(rng), u(rng), std::sin(theta), std::cos(theta)};
    Pose3 k = Pose3::Identity();
    k.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d(0.1, -0.2, 1).normalized()).toRotationMatrix();
    const esoc_rigid r = relative_rigid(Pose3::Identity(), k);
    const auto map = random_cloud(seed, std::min<std::size_t>(5000, p.scan.map_capacity - 10), 2.0f);
    const auto scan = random_cloud(seed + 100, 6000, 2.0f);
    auto ref = make_backend("reference", p);
    hls::HlsBackend hls(p);
    for (PaperBackend* b : {ref.get(), static_cast<PaperBackend*>(&hls)}) {
      b->load_map(map);
      b->map_transform(m);
      b->map_transform_rigid(r);
      run_scan_stages(*b, scan);
      b->map_update();
    }
    EXPECT_TRUE(same_buffers(p, ref->read_buffers(), hls.read_buffers()));
  }
}

TEST(HlsComponents, WholeDriveMapsEqualTheReference) {
  const Params p = built();
  const sim::World world = sim::furnished_room(2);
  std::vector<Pose3> poses = sim::loop_around_table(sim::Drive{});
  poses.resize(200);
  std::mt19937_64 rng(2);
  sim::Lidar sensor;
  sensor.range_noise_m = 0.01;
  std::vector<std::vector<float>> scans;
  for (const auto& pose : poses) scans.push_back(sim::scan(world, pose, sensor, rng));
  Pipeline ref = pipeline_on("reference", p);
  std::vector<Counters> expected;
  for (std::size_t i = 0; i < scans.size(); ++i) expected.push_back(ref.process(i, scans[i], poses[i]).counters);
  Pipeline hls(p, std::make_unique<PaperEngine>(p, std::make_unique<hls::HlsBackend>(p)));
  for (std::size_t i = 0; i < scans.size(); ++i) EXPECT_EQ(hls.process(i, scans[i], poses[i]).counters, expected[i]);
  EXPECT_TRUE(same_bits(ref.map(Frame::World), hls.map(Frame::World)));
}

TEST(HlsComponents, EveryCapacityOverflowIsCountedLikeTheReference) {
  const Params p = built();
  // 90000 points of a slab above the floor cut, all in scope: every stage overflows.
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<float> xy(-1.4f, 1.4f), z(0.0f, 0.5f);
  std::vector<float> scan;
  for (int i = 0; i < 90000; ++i) scan.insert(scan.end(), {xy(rng), xy(rng), z(rng)});
  std::vector<float> full_map;  // far from every voxel: no match, no room
  for (std::uint32_t i = 0; i + 5 < p.scan.map_capacity; ++i) full_map.insert(full_map.end(), {50.0f + i, 50.0f, 0.0f});
  auto ref = make_backend("reference", p);
  hls::HlsBackend hls(p);
  for (PaperBackend* b : {ref.get(), static_cast<PaperBackend*>(&hls)}) {
    b->load_map(full_map);
    run_scan_stages(*b, scan);
    b->map_update();
  }
  const StageBuffers a = ref->read_buffers();
  EXPECT_TRUE(same_buffers(p, a, hls.read_buffers()));
  const Counters& c = a.counters;
  EXPECT_GT(c[ESOC_C_INPUT_CAP], 0u);
  EXPECT_GT(c[ESOC_C_QUAD_DROP] + c[ESOC_C_QUAD_DROP + 1] + c[ESOC_C_QUAD_DROP + 2] + c[ESOC_C_QUAD_DROP + 3], 0u);
  EXPECT_GT(c[ESOC_C_VOXEL_DROP] + c[ESOC_C_VOXEL_DROP + 1] + c[ESOC_C_VOXEL_DROP + 2] + c[ESOC_C_VOXEL_DROP + 3], 0u);
  EXPECT_GT(c[ESOC_C_MAP_DROP], 0u);
}

TEST(HlsComponents, RefuseParametersTheyWereNotBuiltFor) {
  Params p = built();
  p.scan.map_capacity += 1;
  EXPECT_THROW(hls::HlsBackend{p}, std::invalid_argument);
}

}  // namespace
}  // namespace esoc::test
