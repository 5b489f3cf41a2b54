// PointCloud2 layouts decoded without ROS: every coordinate type, offset,
// byte order and padding gives the same points; each malformed layout is
// refused with the field or size named.
#include <cmath>
#include <cstring>
#include <random>

#include "io/cloud_layout.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

struct Built {
  CloudLayout layout;
  std::vector<std::uint8_t> data;
};

// `xyz` laid out with x, y, z of `bytes` (4 or 8) at `offset` + k * bytes,
// `pad` bytes after each point and `row_pad` after each of `height` rows.
Built build(const std::vector<float>& xyz, std::uint32_t bytes, std::uint32_t offset, std::uint32_t pad,
            std::uint32_t height, std::uint32_t row_pad, bool big_endian) {
  Built b;
  const std::uint32_t n = static_cast<std::uint32_t>(xyz.size() / 3);
  b.layout.height = height;
  b.layout.width = n / height;
  b.layout.point_step = offset + 3 * bytes + pad;
  b.layout.row_step = b.layout.width * b.layout.point_step + row_pad;
  b.layout.is_bigendian = big_endian;
  const std::uint8_t type = bytes == 4 ? 7 : 8;
  b.layout.fields = {{"z", offset + 2 * bytes, type, 1}, {"x", offset, type, 1}, {"y", offset + bytes, type, 1}};
  b.data.assign(std::size_t(b.layout.row_step) * height, 0x5A);
  for (std::uint32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      std::uint8_t* p = &b.data[(i / b.layout.width) * b.layout.row_step + (i % b.layout.width) * b.layout.point_step +
                                offset + k * bytes];
      const double d = xyz[3 * i + k];
      const float f = xyz[3 * i + k];
      std::memcpy(p, bytes == 4 ? static_cast<const void*>(&f) : static_cast<const void*>(&d), bytes);
      if (big_endian) std::reverse(p, p + bytes);
    }
  return b;
}

std::string error_of(const Built& b) {
  std::vector<float> out;
  try {
    decode_xyz(b.layout, b.data.data(), b.data.size(), out);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CloudLayout, EveryTypeOffsetOrderAndPaddingDecodesToTheSamePoints) {
  std::vector<float> xyz = random_cloud(11, 64, 20);
  xyz[5] = std::nanf("");  // is_dense false: kept for the pipeline to count
  for (const std::uint32_t bytes : {4u, 8u})
    for (const std::uint32_t offset : {0u, 3u, 16u})
      for (const std::uint32_t pad : {0u, 5u})
        for (const std::uint32_t height : {1u, 4u})
          for (const bool big : {false, true}) {
            const Built b = build(xyz, bytes, offset, pad, height, height > 1 ? 7 : 0, big);
            std::vector<float> out = {1, 2, 3};  // reused memory is overwritten
            decode_xyz(b.layout, b.data.data(), b.data.size(), out);
            EXPECT_TRUE(same_bits(out, xyz)) << bytes << " " << offset << " " << pad << " " << height << " " << big;
          }
}

TEST(CloudLayout, AnEmptyCloudDecodesToNoPoints) {
  const Built b = build({}, 4, 0, 0, 1, 0, false);
  std::vector<float> out = {1, 2, 3};
  decode_xyz(b.layout, b.data.data(), b.data.size(), out);
  EXPECT_TRUE(out.empty());
}

// A billion rows of no points (row_step 0 needs no data): no points, at
// once, not a loop over every empty row (found by fuzz_ros_message; and for
// the points' times, by fuzz_cdr_message).
TEST(CloudLayout, ABillionEmptyRowsDecodeToNoPoints) {
  Built b = build({}, 4, 0, 0, 1, 0, false);
  b.layout.height = 0xFFFFFFFFu;
  b.layout.row_step = 0;
  b.layout.fields.push_back({"time", 0, static_cast<std::uint8_t>(FieldType::Float32), 1});
  std::vector<float> out = {1, 2, 3}, times = {4};
  decode_xyz(b.layout, b.data.data(), b.data.size(), out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(decode_point_times(b.layout, b.data.data(), 0, times));
  EXPECT_TRUE(times.empty());
}

TEST(CloudLayout, DataShorterThanRowsTimesHeightIsRefused) {
  Built b = build(random_cloud(1, 10, 5), 4, 0, 0, 2, 0, false);
  b.data.pop_back();
  EXPECT_EQ(error_of(b), "data is 119 bytes, expected row_step 60 x height 2 = 120");
}

TEST(CloudLayout, RowsShorterThanWidthTimesPointStepAreRefused) {
  Built b = build(random_cloud(1, 10, 5), 4, 0, 0, 1, 0, false);
  b.layout.row_step -= 1;
  EXPECT_EQ(error_of(b), "row_step 119 is shorter than width 10 x point_step 12");
}

TEST(CloudLayout, AMissingCoordinateIsRefusedListingTheFields) {
  Built b = build(random_cloud(1, 4, 5), 4, 0, 0, 1, 0, false);
  b.layout.fields[2].name = "intensity";
  EXPECT_EQ(error_of(b), "no field y (fields: z, x, intensity), expected x, y and z");
}

TEST(CloudLayout, ACoordinateThatIsNotFloat32OrFloat64IsRefused) {
  Built b = build(random_cloud(1, 4, 5), 4, 0, 0, 1, 0, false);
  b.layout.fields[0].datatype = 4;  // a half float packed as uint16
  EXPECT_EQ(error_of(b), "field z: datatype 4 (uint16), expected float32 (7) or float64 (8)");
  b.layout.fields[0].datatype = 0;
  EXPECT_EQ(error_of(b), "field z: datatype 0 (unknown), expected float32 (7) or float64 (8)");
}

TEST(CloudLayout, AFieldPastThePointsEndIsRefused) {
  Built b = build(random_cloud(1, 4, 5), 8, 0, 0, 1, 0, false);
  b.layout.fields[0].offset = 20;
  EXPECT_EQ(error_of(b), "field z: offset 20 + 8 bytes is past point_step 24");
  b.layout.fields[0].offset = 0xFFFFFFFFu;  // no wrap-around
  EXPECT_EQ(error_of(b), "field z: offset 4294967295 + 8 bytes is past point_step 24");
}

TEST(CloudLayout, HugeDimensionsWithLittleDataAreRefusedBeforeAllocating) {
  Built b = build(random_cloud(1, 4, 5), 4, 0, 0, 1, 0, false);
  b.layout.width = 0xFFFFFFFFu;
  b.layout.height = 0xFFFFFFFFu;
  b.layout.row_step = 0xFFFFFFFFu;
  EXPECT_NE(error_of(b).find("is shorter than width 4294967295"), std::string::npos);
  b.layout.width = 1;
  EXPECT_NE(error_of(b).find("data is 48 bytes, expected row_step 4294967295 x height 4294967295"), std::string::npos);
}

// `xyz` as float32 with a time field `name` of `type` after z, holding
// `times` (seconds; nanoseconds for integer types) in either byte order.
Built with_times(const std::vector<float>& xyz, const std::string& name, std::uint8_t type,
                 const std::vector<double>& times, bool big_endian) {
  Built b = build(xyz, 4, 0, 8, 1, 0, big_endian);
  b.layout.fields.push_back({name, 12, type, 1});
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::uint8_t* p = &b.data[i * b.layout.point_step + 12];
    std::uint8_t bytes[8];
    std::size_t n = 4;
    if (type == 7) {
      const float f = static_cast<float>(times[i]);
      std::memcpy(bytes, &f, 4);
    } else if (type == 8) {
      std::memcpy(bytes, &times[i], 8);
      n = 8;
    } else {  // uint32 nanoseconds
      const auto ns = static_cast<std::uint32_t>(std::llround(times[i] * 1e9));
      std::memcpy(bytes, &ns, 4);
    }
    if (big_endian) std::reverse(bytes, bytes + n);
    std::memcpy(p, bytes, n);
  }
  return b;
}

TEST(CloudLayout, PointTimesAreReadFromTheDriversFieldsAsSecondsFromTheStamp) {
  const std::vector<float> xyz = random_cloud(12, 8, 10);
  const std::vector<double> rel = {0, 0.0125, 0.025, 0.0375, 0.05, 0.0625, 0.075, 0.0999};
  const double stamp = 1700000000.25;
  std::vector<double> absolute;
  for (const double t : rel) absolute.push_back(stamp + t);
  struct Case {
    const char* name;
    std::uint8_t type;
    const std::vector<double>& values;
    double tolerance;
  };
  for (const bool big : {false, true})
    for (const Case& c : {Case{"time", 7, rel, 1e-7}, Case{"t", 6, rel, 1e-8}, Case{"offset_time", 6, rel, 1e-8},
                          Case{"timestamp", 8, absolute, 1e-6}, Case{"time_offset", 7, rel, 1e-7}}) {
      SCOPED_TRACE(std::string(c.name) + (big ? ", big-endian" : ""));
      const Built b = with_times(xyz, c.name, c.type, c.values, big);
      std::vector<float> out, times;
      decode_xyz(b.layout, b.data.data(), b.data.size(), out);
      ASSERT_TRUE(decode_point_times(b.layout, b.data.data(), stamp, times));
      ASSERT_EQ(times.size(), rel.size());
      for (std::size_t i = 0; i < rel.size(); ++i) EXPECT_NEAR(times[i], rel[i], c.tolerance) << i;
    }
}

TEST(CloudLayout, ACloudWithoutATimeFieldHasNoPointTimes) {
  const Built b = build(random_cloud(13, 8, 10), 4, 0, 0, 1, 0, false);
  std::vector<float> times = {1, 2};
  EXPECT_FALSE(decode_point_times(b.layout, b.data.data(), 0, times));
  EXPECT_TRUE(times.empty());
}

TEST(CloudLayout, ATimeFarFromTheStampOrPastThePointIsRefusedNamingTheField) {
  const std::vector<float> xyz = random_cloud(14, 4, 10);
  std::vector<float> times;
  const Built late = with_times(xyz, "time", 7, {0, 0.05, 2.5, 0.09}, false);
  try {
    decode_point_times(late.layout, late.data.data(), 100, times);
    ADD_FAILURE() << "a time 2.5 s from the stamp was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field time: point 2"), std::string::npos) << e.what();
  }
  Built past = with_times(xyz, "t", 6, {0, 0, 0, 0}, false);
  past.layout.fields.back().offset = past.layout.point_step - 2;
  try {
    decode_point_times(past.layout, past.data.data(), 0, times);
    ADD_FAILURE() << "a field past the point's end was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field t: offset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace esoc::test
