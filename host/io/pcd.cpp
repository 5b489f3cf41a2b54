#include "io/pcd.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/checked_size.hpp"
#include "io/lzf.hpp"
#include "io/text.hpp"

namespace esoc {
namespace {

std::runtime_error bad(const std::string& path, std::size_t line, const std::string& what) {
  return std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

std::size_t parse_count(const std::string& token, const std::string& path, std::size_t line, const char* key) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(token.c_str(), &end, 10);
  if (token.empty() || *end != '\0' || token[0] == '-' || errno == ERANGE || v > SIZE_MAX)
    throw bad(path, line, std::string(key) + ": expected a non-negative integer that fits in " +
                              std::to_string(sizeof(std::size_t) * 8) + " bits, found '" + printable(token) + "'");
  return static_cast<std::size_t>(v);
}

// Byte offset of each field inside one point record, and the record size.
std::vector<std::size_t> field_offsets(const PcdHeader& h, std::size_t* record, const std::string& path) {
  std::vector<std::size_t> offsets;
  std::size_t at = 0, bytes = 0;
  for (const auto& f : h.fields) {
    offsets.push_back(at);
    if (!checked_mul(f.size, f.count, &bytes) || !checked_add(at, bytes, &at))
      throw bad(path, h.data_line, "COUNT of field '" + printable(f.name) + "': " + std::to_string(f.count) +
                                       " elements make a point record too large to address");
  }
  *record = at;
  return offsets;
}

// Fails unless `points` records of `record` bytes need exactly `available` bytes.
void expect_bytes(const PcdHeader& h, std::size_t record, std::size_t available, const char* what,
                  const std::string& path) {
  std::size_t needed = 0;
  const bool fits = checked_mul(record, h.points, &needed);
  if (!fits || needed != available)
    throw bad(path, h.data_line, std::string(what) + ": POINTS " + std::to_string(h.points) + " of " +
                                     std::to_string(record) + " bytes need " +
                                     (fits ? std::to_string(needed) : std::string("more than SIZE_MAX")) +
                                     " bytes, found " + std::to_string(available));
}

int field_index(const PcdHeader& h, const char* name) {
  for (std::size_t i = 0; i < h.fields.size(); ++i)
    if (h.fields[i].name == name) return static_cast<int>(i);
  return -1;
}

float read_float(const std::uint8_t* p, std::size_t size) {
  if (size == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  double d;
  std::memcpy(&d, p, 8);
  return static_cast<float>(d);
}

}  // namespace

PcdHeader parse_pcd_header(const std::string& text, const std::string& path) {
  PcdHeader h;
  std::vector<std::string> names, sizes, types, counts;
  bool have_points = false;
  std::size_t width = 0, height = 0, pos = 0, line_no = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) throw bad(path, line_no + 1, "header ends without a DATA line");
    std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto tokens = split_whitespace(line);
    if (!tokens.empty() && tokens[0][0] == '#') {
      const auto text = line.find_first_not_of("# ");
      h.comments.push_back(text == std::string::npos ? "" : line.substr(text));
      continue;
    }
    if (tokens.empty()) continue;
    const std::string key = tokens[0];
    tokens.erase(tokens.begin());
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") names = tokens;
    else if (key == "SIZE") sizes = tokens;
    else if (key == "TYPE") types = tokens;
    else if (key == "COUNT") counts = tokens;
    else if (key == "WIDTH" && tokens.size() == 1) width = parse_count(tokens[0], path, line_no, "WIDTH");
    else if (key == "HEIGHT" && tokens.size() == 1) height = parse_count(tokens[0], path, line_no, "HEIGHT");
    else if (key == "POINTS" && tokens.size() == 1) {
      h.points = parse_count(tokens[0], path, line_no, "POINTS");
      have_points = true;
    } else if (key == "DATA" && tokens.size() == 1) {
      h.data = tokens[0];
      h.data_offset = pos;
      h.data_line = line_no;
      break;
    } else {
      throw bad(path, line_no, "unexpected header line '" + printable(line) + "'");
    }
  }
  const std::size_t at = h.data_line ? h.data_line : line_no;
  if (h.data.empty()) throw bad(path, at, "header ends without a DATA line");
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
    throw bad(path, at, "DATA: expected ascii, binary or binary_compressed, found '" + printable(h.data) + "'");
  if (names.empty()) throw bad(path, at, "header has no FIELDS line");
  if (sizes.size() != names.size() || types.size() != names.size())
    throw bad(path, at, "FIELDS, SIZE and TYPE must list the same number of fields (" + std::to_string(names.size()) +
                            ", " + std::to_string(sizes.size()) + ", " + std::to_string(types.size()) + ")");
  if (!counts.empty() && counts.size() != names.size())
    throw bad(path, at, "COUNT must list one count per field");
  for (std::size_t i = 0; i < names.size(); ++i) {
    PcdField f;
    f.name = names[i];
    f.size = parse_count(sizes[i], path, at, "SIZE");
    f.count = counts.empty() ? 1 : parse_count(counts[i], path, at, "COUNT");
    if (types[i].size() != 1 || std::string("FUI").find(types[i][0]) == std::string::npos)
      throw bad(path, at, "TYPE of field '" + printable(f.name) + "': expected F, U or I, found '" + printable(types[i]) + "'");
    f.type = types[i][0];
    const bool ok = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                  : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    if (!ok)
      throw bad(path, at, "SIZE of field '" + printable(f.name) + "': " + std::to_string(f.size) + " bytes is not valid for TYPE " +
                              f.type);
    if (f.count < 1) throw bad(path, at, "COUNT of field '" + printable(f.name) + "' must be at least 1");
    h.fields.push_back(f);
  }
  for (const char* axis : {"x", "y", "z"}) {
    const int i = field_index(h, axis);
    if (i < 0) throw bad(path, at, std::string("no field '") + axis + "' in FIELDS");
    const auto& f = h.fields[i];
    if (f.type != 'F' || f.count != 1)
      throw bad(path, at, std::string("field '") + axis + "': expected TYPE F with COUNT 1, found TYPE " + f.type +
                              " COUNT " + std::to_string(f.count));
  }
  if (!have_points && !checked_mul(width, height, &h.points))
    throw bad(path, at, "WIDTH " + std::to_string(width) + " x HEIGHT " + std::to_string(height) +
                            " points overflow; give POINTS");
  return h;
}

namespace {

// The three axes' field indices (parse_pcd_header checked they exist).
std::array<int, 3> axis_fields(const PcdHeader& h) {
  return {field_index(h, "x"), field_index(h, "y"), field_index(h, "z")};
}

void read_binary(const PcdHeader& h, const std::uint8_t* data, std::size_t available, const std::string& path,
                 std::vector<float>* xyz) {
  std::size_t record = 0;
  const auto offsets = field_offsets(h, &record, path);
  // PCL writes binary files through mmap and pads them with zeros to a
  // whole page: zeros past the records are no data (other bytes are).
  std::size_t needed = 0;
  if (checked_mul(record, h.points, &needed) && available > needed &&
      std::all_of(data + needed, data + available, [](std::uint8_t b) { return b == 0; }))
    available = needed;
  expect_bytes(h, record, available, "binary data", path);
  const auto ix = axis_fields(h);
  xyz->resize(3 * h.points);  // 12 bytes per record of 12 or more: bounded by the file's size
  for (std::size_t i = 0; i < h.points; ++i)
    for (int a = 0; a < 3; ++a)
      (*xyz)[3 * i + a] = read_float(data + i * record + offsets[ix[a]], h.fields[ix[a]].size);
}

// liblzf's densest code, a 3-byte back reference, yields 264 bytes: a larger
// declared size cannot come from `compressed` bytes, so it is refused before
// anything is allocated.
constexpr std::size_t kLzfMaxExpansion = 88;

void read_compressed(const PcdHeader& h, const std::uint8_t* data, std::size_t available, const std::string& path,
                     std::vector<float>* xyz) {
  std::size_t record = 0;
  const auto offsets = field_offsets(h, &record, path);
  if (available < 8) throw bad(path, h.data_line, "binary_compressed data: missing the two size words");
  std::uint32_t sizes[2];
  std::memcpy(sizes, data, 8);
  expect_bytes(h, record, sizes[1], "binary_compressed data (uncompressed size)", path);
  if (available - 8 < sizes[0])
    throw bad(path, h.data_line, "binary_compressed data: expected " + std::to_string(sizes[0]) +
                                     " compressed bytes, found " + std::to_string(available - 8));
  if (sizes[1] / kLzfMaxExpansion > sizes[0])
    throw bad(path, h.data_line, "binary_compressed data: " + std::to_string(sizes[0]) +
                                     " compressed bytes cannot hold the declared " + std::to_string(sizes[1]));
  std::vector<std::uint8_t> raw;
  try {
    raw = lzf_decompress(data + 8, sizes[0], sizes[1]);
  } catch (const std::exception& e) {
    throw bad(path, h.data_line, std::string("binary_compressed data: ") + e.what());
  }
  // Decompressed data is field-major: all points' first field, then the next
  // (offset * points <= record * points, checked above).
  const auto ix = axis_fields(h);
  xyz->resize(3 * h.points);
  for (int a = 0; a < 3; ++a) {
    const std::size_t base = offsets[ix[a]] * h.points, size = h.fields[ix[a]].size;
    for (std::size_t i = 0; i < h.points; ++i) (*xyz)[3 * i + a] = read_float(raw.data() + base + i * size, size);
  }
}

void read_ascii(const PcdHeader& h, const std::string& text, const std::string& path, std::vector<float>* xyz) {
  std::size_t record = 0;
  field_offsets(h, &record, path);  // rejects element counts that overflow
  std::size_t tokens_per_point = 0;
  for (const auto& f : h.fields) tokens_per_point += f.count;  // <= record: cannot overflow
  const auto ix = axis_fields(h);
  std::size_t token_of[3];
  for (int a = 0; a < 3; ++a) {
    token_of[a] = 0;
    for (int f = 0; f < ix[a]; ++f) token_of[a] += h.fields[f].count;
  }
  // Reserved no further than the data could hold (a value takes at least one
  // character and a separator), so a header's count cannot size an allocation.
  const std::size_t available = text.size() - h.data_offset;
  xyz->reserve(3 * std::min(h.points, available / (2 * tokens_per_point) + 1));
  std::size_t n = 0, line_no = h.data_line, pos = h.data_offset;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const auto tokens = split_whitespace(text.substr(pos, eol - pos));
    pos = eol + 1;
    ++line_no;
    if (tokens.empty()) continue;
    if (n == h.points) throw bad(path, line_no, "more data lines than POINTS " + std::to_string(h.points));
    if (tokens.size() != tokens_per_point)
      throw bad(path, line_no, "expected " + std::to_string(tokens_per_point) + " values, found " +
                                   std::to_string(tokens.size()));
    for (int a = 0; a < 3; ++a) {
      double v;
      if (!parse_number(tokens[token_of[a]], &v))
        throw bad(path, line_no, "field '" + h.fields[ix[a]].name + "': '" + printable(tokens[token_of[a]]) + "' is not a number");
      xyz->push_back(static_cast<float>(v));
    }
    ++n;
  }
  if (n != h.points)
    throw bad(path, line_no, "ascii data: expected " + std::to_string(h.points) + " points (POINTS), found " +
                                 std::to_string(n));
}

}  // namespace

PcdHeader read_pcd_header(const std::string& path) {
  const std::string prefix = read_prefix(path, kMaxPcdHeaderBytes);
  try {
    return parse_pcd_header(prefix, path);
  } catch (const std::runtime_error&) {  // a header cut by the bound reads as one without its DATA line
    if (prefix.size() < kMaxPcdHeaderBytes || prefix.find("\nDATA") != std::string::npos) throw;
    throw bad(path, 1, "no DATA line in the first " + std::to_string(kMaxPcdHeaderBytes) +
                           " bytes; expected a PCD header shorter than that");
  }
}

std::vector<float> read_pcd(const std::string& path, std::size_t max_points) {
  const PcdHeader head = read_pcd_header(path);
  if (head.points > max_points)
    throw bad(path, head.data_line, "POINTS " + std::to_string(head.points) + " exceed the raw capacity of " +
                                        std::to_string(max_points) + " (--raw-capacity); not read");
  // The most bytes its POINTS can fill: binary records (PCL pads a page of
  // zeros), LZF's worst case of 1 byte in 32 more, or ascii lines.
  std::size_t record = 0;
  field_offsets(head, &record, path);
  std::size_t records = 0;
  if (!checked_mul(std::max<std::size_t>(record, 1), head.points, &records)) records = SIZE_MAX;
  if (head.data == "ascii" && !checked_mul(kMaxLineBytes, head.points + 1, &records)) records = SIZE_MAX;
  std::size_t most = 0;
  if (!checked_add(records, records / 32 + 4096 + 16, &most) || !checked_add(most, head.data_offset, &most))
    most = SIZE_MAX;
  const std::string text = read_file(path, most);
  const PcdHeader h = parse_pcd_header(text, path);
  const auto* data = reinterpret_cast<const std::uint8_t*>(text.data()) + h.data_offset;
  const std::size_t available = text.size() - h.data_offset;
  std::vector<float> xyz;
  if (h.data == "binary") read_binary(h, data, available, path, &xyz);
  else if (h.data == "binary_compressed") read_compressed(h, data, available, path, &xyz);
  else read_ascii(h, text, path, &xyz);
  return xyz;
}

namespace {

void check_comments(const std::vector<std::string>& comments, const std::string& path) {
  for (const auto& c : comments)
    if (c.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument(path + ": a header comment may not hold a line break: '" + c + "'");
}

}  // namespace

void write_pcd(std::ostream& out, const std::vector<float>& xyz, const std::vector<std::string>& comments) {
  check_comments(comments, "PCD");
  const std::size_t n = xyz.size() / 3;
  out << "# .PCD v0.7 - Point Cloud Data file format\n";
  for (const auto& c : comments) out << "# " << c << "\n";
  out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
         "COUNT 1 1 1\nWIDTH "
      << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA binary\n";
  out.write(reinterpret_cast<const char*>(xyz.data()), static_cast<std::streamsize>(sizeof(float) * 3 * n));
}

void write_pcd(const std::string& path, const std::vector<float>& xyz, const std::vector<std::string>& comments) {
  check_comments(comments, path);
  write_atomically(path, [&](std::ostream& out) { write_pcd(out, xyz, comments); });
}

}  // namespace esoc
