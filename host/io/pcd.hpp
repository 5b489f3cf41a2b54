// PCD v0.7 point clouds (PCL's format): read x, y, z from ascii, binary and
// binary_compressed files with any other fields; write binary x y z float32.
#pragma once

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace esoc {

struct PcdField {
  std::string name;
  std::size_t size = 0;   // bytes per element
  char type = 'F';        // F, U or I
  std::size_t count = 1;  // elements
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::size_t points = 0;  // authoritative (WIDTH/HEIGHT may be 0)
  std::string data;        // ascii, binary or binary_compressed
  std::size_t data_offset = 0;  // byte offset of the first data byte
  std::size_t data_line = 0;    // line number of the DATA line
  std::vector<std::string> comments;  // header comment lines, without the leading "# "
};

// Parses the header of `text` (the file's bytes); errors name `path` and the line.
PcdHeader parse_pcd_header(const std::string& text, const std::string& path);

// A header is this long at most: 2,000 fields take 40 kB.
constexpr std::size_t kMaxPcdHeaderBytes = std::size_t{1} << 20;

// Reads the points' x, y, z (packed) of a PCD file. Throws std::runtime_error
// naming the file and the line or field at fault. The header is read first
// (at most kMaxPcdHeaderBytes); a file of more than `max_points` POINTS, or
// larger than its POINTS can fill, is refused before its data is read.
std::vector<float> read_pcd(const std::string& path, std::size_t max_points = SIZE_MAX);
// The header alone (its comments hold a map's run record).
PcdHeader read_pcd_header(const std::string& path);

// Writes packed xyz as a binary PCD (fields x y z, float32), atomically,
// with `comments` as header comment lines (PCL skips them). A comment may
// not hold a newline.
void write_pcd(const std::string& path, const std::vector<float>& xyz, const std::vector<std::string>& comments = {});
// The same into a stream (an OutputSet's).
void write_pcd(std::ostream& out, const std::vector<float>& xyz, const std::vector<std::string>& comments = {});

}  // namespace esoc
