// The blind zone and the platform's body (--min-range, --self-box): which
// returns they drop, what they keep, how they are counted and refused.
#include <cmath>
#include <string>

#include "core/param_table.hpp"
#include "core/pipeline.hpp"
#include "core/sensor_crop.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

ScanParams cropping(double min_range, bool box) {
  ScanParams s;
  s.max_range_m = 30;
  s.min_range_m = min_range;
  s.has_self_box = box;
  s.self_box = {-1, -0.5, -2, 2, 0.5, -0.3};
  return s;
}

TEST(SensorCrop, PointsCloserThanTheMinimumRangeAreDroppedAndCounted) {
  std::vector<float> xyz = {0.5f, 0, 0, 3, 0, 0, 0, 1.9f, 0, 0, 0, -2.1f};
  const CropCounts c = crop_sensor_returns(xyz, cropping(2.0, false));
  EXPECT_EQ(c.blind_zone, 2u);
  EXPECT_EQ(c.self_box, 0u);
  EXPECT_EQ(xyz, (std::vector<float>{3, 0, 0, 0, 0, -2.1f}));  // the rest, in order
}

TEST(SensorCrop, PointsInsideTheBoxAreDroppedItsFacesIncluded) {
  std::vector<float> xyz = {1.5f, 0.2f, -1.0f, 2, 0.5f, -0.3f, 2.01f, 0, -1, 0, 0, -0.29f, -5, 0, -1};
  const CropCounts c = crop_sensor_returns(xyz, cropping(0, true));
  EXPECT_EQ(c.self_box, 2u);
  EXPECT_EQ(xyz, (std::vector<float>{2.01f, 0, -1, 0, 0, -0.29f, -5, 0, -1}));
}

TEST(SensorCrop, APointInBothCountsOnceForTheBlindZone) {
  std::vector<float> xyz = {0.5f, 0, -0.5f};
  const CropCounts c = crop_sensor_returns(xyz, cropping(1.0, true));
  EXPECT_EQ(c.blind_zone, 1u);
  EXPECT_EQ(c.self_box, 0u);
  EXPECT_TRUE(xyz.empty());
}

TEST(SensorCrop, NonFinitePointsAreLeftForTheScopeLimiterToCount) {
  const float nan = std::nanf("");
  std::vector<float> xyz = {nan, 0, 0, 0, INFINITY, 0, 0.1f, 0.1f, 0.1f};
  const CropCounts c = crop_sensor_returns(xyz, cropping(1.0, true));
  EXPECT_EQ(c.blind_zone, 1u);
  ASSERT_EQ(xyz.size(), 6u);
  EXPECT_TRUE(std::isnan(xyz[0]));
  EXPECT_TRUE(std::isinf(xyz[4]));
}

TEST(SensorCrop, SeededScansKeepExactlyThePointsOutsideBoth) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::vector<float> xyz = random_cloud(seed, 5000, 3.0f);
    const std::vector<float> before = xyz;
    const ScanParams s = cropping(1.2, true);
    const CropCounts c = crop_sensor_returns(xyz, s);
    std::vector<float> expected;
    std::uint32_t blind = 0, box = 0;
    for (std::size_t i = 0; i < before.size(); i += 3) {
      const double x = before[i], y = before[i + 1], z = before[i + 2];
      if (x * x + y * y + z * z < 1.44) {
        ++blind;
      } else if (x >= -1 && x <= 2 && y >= -0.5 && y <= 0.5 && z >= -2 && z <= -0.3) {
        ++box;
      } else {
        expected.insert(expected.end(), {before[i], before[i + 1], before[i + 2]});
      }
    }
    EXPECT_EQ(c.blind_zone, blind) << seed;
    EXPECT_EQ(c.self_box, box) << seed;
    EXPECT_GT(box, 0u) << seed;
    EXPECT_TRUE(same_bits(xyz, expected)) << seed;
  }
}

TEST(SensorCrop, TheFlagsRoundTripAndBadValuesAreRefusedNamingThem) {
  const Params p = resolve_params({{"engine", "hash"}, {"range", "30"}, {"min-range", "2.5"},
                                   {"self-box", "-1.3,-0.9,-2,2.4,0.9,-0.3"}});
  EXPECT_EQ(p.scan.min_range_m, 2.5);
  EXPECT_TRUE(p.scan.has_self_box);
  EXPECT_EQ(find_param("self-box")->get(p), "-1.3,-0.9,-2,2.4,0.9,-0.3");
  EXPECT_EQ(find_param("self-box")->get(Params{}), "none");
  auto refused = [](const std::string& name, const std::string& text) {
    try {
      resolve_params({{"engine", "hash"}, {"range", "30"}, {name, text}});
    } catch (const ParamError& e) {
      return std::string(e.what()).find(name) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("min-range", "-1"));
  EXPECT_TRUE(refused("min-range", "30"));  // not below the range
  EXPECT_TRUE(refused("self-box", "1,2,3"));
  EXPECT_TRUE(refused("self-box", "0,0,0,1,1,x"));
  EXPECT_TRUE(refused("self-box", "1,0,0,0,1,1"));  // x0 above x1
  EXPECT_TRUE(refused("self-box", "0,0,0,1,1,1,2"));
}

// The drops land in the scan's counters and so in the report and summary,
// on both engines; a scan with nothing to crop is the same bits as before.
TEST(SensorCrop, ThePipelineCountsTheDropsOnBothEngines) {
  for (const char* engine : {"paper", "hash"}) {
    Params p = resolve_params({{"engine", engine}, {"range", "3"}, {"min-range", "0.5"}, {"floor", "-5"}});
    Pipeline pipeline = pipeline_on("reference", p);
    const std::vector<float> cloud = random_cloud(3, 4000, 2.0f);
    const ScanRecord r = pipeline.process(0, cloud, Pose3::Identity());
    std::uint32_t closer = 0;
    for (std::size_t i = 0; i < cloud.size(); i += 3) {
      const double x = cloud[i], y = cloud[i + 1], z = cloud[i + 2];
      closer += x * x + y * y + z * z < 0.25;
    }
    EXPECT_GT(closer, 0u);
    EXPECT_EQ(r.counters[ESOC_C_BLIND_ZONE], closer) << engine;
    EXPECT_EQ(r.counters[ESOC_C_POINTS_IN], 4000 - closer) << engine;
    EXPECT_EQ(r.points_in, 4000u);
  }
}

}  // namespace
}  // namespace esoc::test
