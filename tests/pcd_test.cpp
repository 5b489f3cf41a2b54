// PCD reading (ascii, binary, binary_compressed, any extra fields) and
// writing, with clear errors for malformed files.
#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <lzf.h>

#include "io/lzf.hpp"
#include "io/pcd.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

template <class T>
void append(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

// A greedy LZF compressor, enough to produce literal runs, short and long
// back-references for the decoder under test.
std::vector<std::uint8_t> lzf_compress(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out, literals;
  auto flush = [&] {
    for (std::size_t i = 0; i < literals.size(); i += 32) {
      const std::size_t n = std::min<std::size_t>(32, literals.size() - i);
      out.push_back(static_cast<std::uint8_t>(n - 1));
      out.insert(out.end(), literals.begin() + i, literals.begin() + i + n);
    }
    literals.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best = 0, best_d = 0;
    for (std::size_t d = 1; d <= std::min<std::size_t>(i, 8192); ++d) {
      std::size_t len = 0;
      while (i + len < in.size() && len < 264 && in[i + len] == in[i + len - d]) ++len;
      if (len > best) best = len, best_d = d;
    }
    if (best < 3) {
      literals.push_back(in[i++]);
      continue;
    }
    flush();
    const std::size_t len = best - 2, off = best_d - 1;
    if (len < 7) {
      out.push_back(static_cast<std::uint8_t>((len << 5) | (off >> 8)));
    } else {
      out.push_back(static_cast<std::uint8_t>((7 << 5) | (off >> 8)));
      out.push_back(static_cast<std::uint8_t>(len - 7));
    }
    out.push_back(static_cast<std::uint8_t>(off & 0xff));
    i += best;
  }
  flush();
  return out;
}

// Fields of the VLP-16 files in shared/data: x y z intensity ring azimuth
// distance return_type time_stamp, sizes 4 4 4 4 2 4 4 1 8.
const char* kMixedFields =
    "FIELDS x y z intensity ring azimuth distance return_type time_stamp\n"
    "SIZE 4 4 4 4 2 4 4 1 8\nTYPE F F F F U F F U F\nCOUNT 1 1 1 1 1 1 1 1 1\n";
constexpr std::size_t kMixedRecord = 35;

std::string mixed_record(float x, float y, float z) {
  std::string r;
  append(r, x), append(r, y), append(r, z), append(r, 7.0f), append<std::uint16_t>(r, 3);
  append(r, 1.5f), append(r, 2.5f), append<std::uint8_t>(r, 1), append(r, 12345.0);
  return r;
}

TEST(Pcd, ReadsBinaryWithMixedFieldsAndWidthZero) {
  const std::string path = temp_dir("pcd") + "/mixed.pcd";
  std::string s = std::string("# .PCD v0.7\nVERSION 0.7\n") + kMixedFields +
                  "WIDTH 0\nHEIGHT 0\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  s += mixed_record(1, 2, 3) + mixed_record(-4, 5.5f, -6);
  write_bytes(path, s);
  EXPECT_EQ(read_pcd(path), (std::vector<float>{1, 2, 3, -4, 5.5f, -6}));
}

// PCL writes binary files through mmap, padded with zeros to a whole page
// (MulRan's scans as SC-A-LOAM ships them end in 3,908 such bytes): the
// zeros are read past; any other byte after the records is refused.
TEST(Pcd, ZerosPaddingBinaryDataToAPageAreNoDataOtherBytesAreRefused) {
  const std::string path = temp_dir("pcd") + "/padded.pcd";
  const std::string header = std::string("# .PCD v0.7\nVERSION 0.7\n") + kMixedFields +
                             "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  const std::string records = mixed_record(1, 2, 3) + mixed_record(-4, 5.5f, -6);
  write_bytes(path, header + records + std::string(4096 - (header.size() + records.size()) % 4096, '\0'));
  EXPECT_EQ(read_pcd(path), (std::vector<float>{1, 2, 3, -4, 5.5f, -6}));
  write_bytes(path, header + records + std::string(100, '\0') + "x");
  try {
    read_pcd(path);
    ADD_FAILURE() << "trailing data accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("binary data: POINTS 2"), std::string::npos) << e.what();
  }
}

TEST(Pcd, ReadsAsciiWithCountsAndNan) {
  const std::string path = temp_dir("pcd") + "/ascii.pcd";
  write_bytes(path,
              "VERSION 0.7\nFIELDS rgb x normal y z\nSIZE 4 4 4 4 8\nTYPE U F F F F\nCOUNT 1 1 3 1 1\n"
              "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n"
              "1 0.5 0 0 0 1.25 -2\n\n2 nan 0 0 0 1 1\r\n3 1e-3 0 0 0 -1 2\n");
  const auto xyz = read_pcd(path);
  ASSERT_EQ(xyz.size(), 9u);
  EXPECT_EQ(xyz[0], 0.5f);
  EXPECT_EQ(xyz[1], 1.25f);
  EXPECT_EQ(xyz[2], -2.0f);
  EXPECT_TRUE(std::isnan(xyz[3]));
  EXPECT_EQ(xyz[6], 1e-3f);
  EXPECT_EQ(xyz[8], 2.0f);
}

TEST(Pcd, ReadsBinaryCompressedFieldMajor) {
  const std::string path = temp_dir("pcd") + "/compressed.pcd";
  const std::size_t n = 500;
  std::vector<float> expected;
  std::vector<std::uint8_t> soa(n * kMixedRecord);
  // Field-major: every point's x, then every y, ... (PCL's layout).
  std::size_t at = 0;
  const std::size_t sizes[] = {4, 4, 4, 4, 2, 4, 4, 1, 8};
  for (int f = 0; f < 9; ++f) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::string rec = mixed_record(0.01f * i, -0.02f * (i % 7), 1.0f + (i % 3));
      std::size_t off = 0;
      for (int g = 0; g < f; ++g) off += sizes[g];
      std::memcpy(&soa[at], rec.data() + off, sizes[f]);
      at += sizes[f];
    }
  }
  for (std::size_t i = 0; i < n; ++i) expected.insert(expected.end(), {0.01f * i, -0.02f * (i % 7), 1.0f + (i % 3)});
  const auto packed = lzf_compress(soa);
  ASSERT_LT(packed.size(), soa.size());  // the back-reference paths were used
  std::string s = std::string("VERSION 0.7\n") + kMixedFields + "WIDTH 500\nHEIGHT 1\nPOINTS 500\nDATA binary_compressed\n";
  append<std::uint32_t>(s, static_cast<std::uint32_t>(packed.size()));
  append<std::uint32_t>(s, static_cast<std::uint32_t>(soa.size()));
  s.append(packed.begin(), packed.end());
  write_bytes(path, s);
  EXPECT_EQ(read_pcd(path), expected);
}

// A real scan turned into binary_compressed the way PCL writes it
// (field-major records, liblzf's compressor) reads back to the same points.
TEST(Pcd, APclStyleCompressedRealScanReadsAsItsBinaryOriginal) {
  const std::string original = test_data("nebula_16beam/vlp16/1673400472138016708.pcd");
  const std::string bytes = read_file(original);
  const PcdHeader h = parse_pcd_header(bytes, original);
  std::vector<std::size_t> sizes;
  std::size_t record = 0;
  for (const auto& f : h.fields) sizes.push_back(f.size * f.count), record += f.size * f.count;
  std::vector<std::uint8_t> soa(record * h.points);
  std::size_t at = 0, field_offset = 0;
  for (const std::size_t size : sizes) {
    for (std::size_t i = 0; i < h.points; ++i, at += size)
      std::memcpy(&soa[at], bytes.data() + h.data_offset + i * record + field_offset, size);
    field_offset += size;
  }
  std::vector<std::uint8_t> packed(soa.size() + soa.size() / 16 + 64);
  const unsigned int n = ::lzf_compress(soa.data(), static_cast<unsigned int>(soa.size()), packed.data(),
                                        static_cast<unsigned int>(packed.size()));
  ASSERT_GT(n, 0u);
  std::string s = bytes.substr(0, h.data_offset);
  s.replace(s.find("DATA binary"), std::string("DATA binary").size(), "DATA binary_compressed");
  append<std::uint32_t>(s, n);
  append<std::uint32_t>(s, static_cast<std::uint32_t>(soa.size()));
  s.append(packed.begin(), packed.begin() + n);
  const std::string path = temp_dir("pcd") + "/vlp16_compressed.pcd";
  write_bytes(path, s);
  const auto expected = read_pcd(original);
  EXPECT_EQ(expected.size(), 3 * h.points);
  EXPECT_TRUE(same_bits(read_pcd(path), expected));
}

TEST(Pcd, ReadsDoublePrecisionCoordinates) {
  const std::string path = temp_dir("pcd") + "/double.pcd";
  std::string s = "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA binary\n";  // no POINTS
  append(s, 0.25), append(s, -1.5), append(s, 3.0);
  write_bytes(path, s);
  EXPECT_EQ(read_pcd(path), (std::vector<float>{0.25f, -1.5f, 3.0f}));
}

TEST(Pcd, WrittenMapReadsBackBitForBit) {
  const std::string path = temp_dir("pcd") + "/map.pcd";
  const auto xyz = random_cloud(3, 1000, 5.0f);
  write_pcd(path, xyz);
  EXPECT_TRUE(same_bits(read_pcd(path), xyz));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Pcd, WriteToAMissingDirectoryFailsAndLeavesNothing) {
  const std::string dir = temp_dir("pcd");
  EXPECT_THROW(write_pcd(dir + "/missing/map.pcd", {1, 2, 3}), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

// Each malformed file fails with a message naming the file, the line and
// what was expected.
struct Malformed {
  const char* name;
  std::string bytes;
  const char* message;
};

class PcdMalformed : public ::testing::TestWithParam<Malformed> {};

// Writes the case's bytes and reads them: the error must name the file and
// hold the case's message.
void expect_read_fails(const Malformed& m) {
  const std::string path = temp_dir("pcd") + "/" + m.name + ".pcd";
  write_bytes(path, m.bytes);
  try {
    read_pcd(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(m.message), std::string::npos) << e.what();
  }
}

TEST_P(PcdMalformed, FailsNamingFileLineAndField) { expect_read_fails(GetParam()); }

const std::string kHeader = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, PcdMalformed,
    ::testing::Values(
        Malformed{"no_data", kHeader, "without a DATA line"},
        Malformed{"bad_data", kHeader + "DATA binary_lz4\n", "DATA: expected ascii, binary or binary_compressed"},
        Malformed{"no_z", "FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n1 2\n", "no field 'z'"},
        Malformed{"size_mismatch", "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n", "same number of fields"},
        Malformed{"float_of_two_bytes", "FIELDS x y z\nSIZE 2 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n",
                  "SIZE of field 'x': 2 bytes is not valid for TYPE F"},
        Malformed{"integer_x", "FIELDS x y z\nSIZE 4 4 4\nTYPE I F F\nPOINTS 1\nDATA ascii\n",
                  "field 'x': expected TYPE F with COUNT 1"},
        Malformed{"bad_points", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS many\nDATA ascii\n",
                  "POINTS: expected a non-negative integer"},
        Malformed{"truncated_binary", kHeader + "DATA binary\n" + std::string(20, '\0'),
                  "binary data: POINTS 2 of 12 bytes need 24 bytes, found 20"},
        Malformed{"ascii_short_line", kHeader + "DATA ascii\n1 2 3\n4 5\n", ":9: expected 3 values, found 2"},
        Malformed{"ascii_not_a_number", kHeader + "DATA ascii\n1 2 3\n4 five 6\n", ":9: field 'y': 'five' is not a number"},
        Malformed{"ascii_too_few", kHeader + "DATA ascii\n1 2 3\n", "expected 2 points (POINTS), found 1"},
        Malformed{"compressed_sizes", kHeader + "DATA binary_compressed\n" + std::string(8, '\0'),
                  "(uncompressed size): POINTS 2 of 12 bytes need 24 bytes, found 0"}),
    [](const auto& info) { return std::string(info.param.name); });

// Headers crafted to make size arithmetic wrap or to make the reader
// allocate from the header before it checks the body: each fails naming the
// field, and the process's peak memory stays small (ru_maxrss).
class PcdCrafted : public ::testing::TestWithParam<Malformed> {};

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

TEST_P(PcdCrafted, FailsNamingTheFieldInBoundedMemory) {
  const long before = peak_rss_kb();
  expect_read_fails(GetParam());
  EXPECT_LT(peak_rss_kb() - before, 64 * 1024) << "kB of peak memory grew reading a " << GetParam().bytes.size()
                                               << "-byte file";
}

std::string header(const std::string& fields, const std::string& sizes, const std::string& counts,
                   const std::string& points, const std::string& data) {
  std::string types;
  for (std::size_t i = 0; i < fields.size(); i += 2) types += i ? " F" : "F";
  return "FIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nPOINTS " + points +
         "\nDATA " + data + "\n";
}

std::string size_words(std::uint32_t compressed, std::uint32_t uncompressed) {
  std::string s;
  append(s, compressed);
  append(s, uncompressed);
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PcdCrafted,
    ::testing::Values(
        Malformed{"binary_points_wrap", header("x y z", "4 4 4", "1 1 1", "6148914691236517206", "binary") + "12345678",
                  "binary data: POINTS 6148914691236517206 of 12 bytes need more than SIZE_MAX bytes, found 8"},
        Malformed{"ascii_points_wrap", header("x y z", "4 4 4", "1 1 1", "6148914691236517206", "ascii") + "1 2 3\n",
                  ":7: ascii data: expected 6148914691236517206 points (POINTS), found 1"},
        Malformed{"count_wraps_record", header("x y z w", "4 4 4 4", "1 1 1 18446744073709551604", "1", "binary") +
                                            std::string(12, 'a'),
                  "COUNT of field 'w': 18446744073709551604 elements make a point record too large"},
        Malformed{"ascii_count_wraps", header("x y z w", "4 4 4 4", "1 1 1 18446744073709551615", "1", "ascii") +
                                           "1 2 3 4\n",
                  "COUNT of field 'w': 18446744073709551615 elements"},
        Malformed{"compressed_count_before_x",
                  header("w x y z", "4 4 4 4", "4611686018427387895 1 1 1", "1", "binary_compressed") +
                      size_words(4, 12) + "abcd",
                  "(uncompressed size): POINTS 1 of 18446744073709551592 bytes need 18446744073709551592 bytes, found 12"},
        Malformed{"width_height_wrap", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT 4294967296\nDATA binary\n",
                  ":6: WIDTH 4294967296 x HEIGHT 4294967296 points overflow"},
        Malformed{"header_only_128m_points", header("x y z", "4 4 4", "1 1 1", "134217728", "binary"),
                  "binary data: POINTS 134217728 of 12 bytes need 1610612736 bytes, found 0"},
        Malformed{"points_2_31", header("x y z", "4 4 4", "1 1 1", "2147483648", "binary") + "1234",
                  "binary data: POINTS 2147483648 of 12 bytes need 25769803776 bytes, found 4"},
        Malformed{"compressed_declares_1gib", header("x y z", "4 4 4", "1 1 1", "89478485", "binary_compressed") +
                                                  size_words(16, 1073741820) + std::string(16, 'a'),
                  "binary_compressed data: 16 compressed bytes cannot hold the declared 1073741820"},
        Malformed{"points_past_64_bits", header("x y z", "4 4 4", "1 1 1", "18446744073709551616", "binary"),
                  "POINTS: expected a non-negative integer that fits in 64 bits"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Lzf, RejectsAReferenceBeforeTheStart) {
  const std::uint8_t bad[] = {0x20, 0x05};  // a match 6 bytes back at output position 0
  EXPECT_THROW(lzf_decompress(bad, sizeof(bad), 3), std::runtime_error);
}

}  // namespace
}  // namespace esoc::test
