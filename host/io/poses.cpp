#include "io/poses.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace esoc {
namespace {

struct Line {
  std::size_t number;
  std::string text;
};

std::runtime_error bad(const std::string& path, std::size_t line, const std::string& what) {
  return std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

std::vector<double> numbers(const std::vector<std::string>& tokens, const std::string& path, std::size_t line) {
  std::vector<double> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    double v;
    if (!parse_number(tokens[i], &v) || !std::isfinite(v))
      throw bad(path, line, "field " + std::to_string(i + 1) + ": '" + tokens[i] + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

void expect(std::size_t found, std::size_t wanted, const std::string& path, std::size_t line, const char* what) {
  if (found != wanted)
    throw bad(path, line, "expected " + std::to_string(wanted) + " numbers (" + what + "), found " +
                              std::to_string(found));
}

// Beyond 100 km from the origin a float32 map coordinate steps by 8 mm or
// more, and the voxel keys leave their range long before: such a pose is a
// corrupt file, not a place.
constexpr double kMaxTranslationM = 1e5;
// Six-decimal pose files (BALM's) are orthonormal to about 1e-6.
constexpr double kRotationTolerance = 1e-3;

// Rejects a translation out of range (naming its field) or a rotation block
// that is not a proper rotation.
void check_pose(const Pose3& p, const std::string& path, std::size_t line, const int translation_fields[3],
                const char* rotation_fields) {
  for (int a = 0; a < 3; ++a)
    if (!(std::fabs(p.translation()[a]) <= kMaxTranslationM))
      throw bad(path, line, "field " + std::to_string(translation_fields[a]) + ": translation " +
                                std::to_string(p.translation()[a]) + " m is beyond +-100 km");
  const Eigen::Matrix3d r = p.linear();
  const double off = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > kRotationTolerance || r.determinant() < 0)
    throw bad(path, line, std::string(rotation_fields) + ": not a rotation matrix (max |R^T R - I| = " +
                              std::to_string(off) + ", det = " + std::to_string(r.determinant()) + ")");
}

Pose3 from_rows(const std::vector<double>& v) {  // 12 values, 3x4 row-major
  Pose3 p = Pose3::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) p.matrix()(r, c) = v[4 * r + c];
  return p;
}

}  // namespace

PoseFormat parse_pose_format(const std::string& name) {
  if (name == "auto") return PoseFormat::Auto;
  if (name == "kitti") return PoseFormat::Kitti;
  if (name == "tum") return PoseFormat::Tum;
  if (name == "csv") return PoseFormat::Csv4x4;
  throw std::invalid_argument("--pose-format: expected auto, kitti, tum or csv, found '" + name + "'");
}

const char* pose_format_name(PoseFormat f) {
  switch (f) {
    case PoseFormat::Auto: return "auto";
    case PoseFormat::Kitti: return "kitti";
    case PoseFormat::Tum: return "tum";
    case PoseFormat::Csv4x4: return "csv";
  }
  return "?";
}

namespace {

// The data lines of a pose file (neither blank nor a # comment), each with
// its line number and the byte offset where it starts.
class DataLines {
 public:
  DataLines(std::istream& in, std::string path, std::size_t line, std::uint64_t offset)
      : in_(in), path_(std::move(path)), line_(line), offset_(offset) {}
  // The next data line into `l`; false at the end of the file.
  bool next(Line& l, std::uint64_t* offset = nullptr) {
    for (std::string text; read_line(in_, text, path_, line_ + 1);) {
      const std::uint64_t at = offset_;
      offset_ += text.size() + 1;
      ++line_;
      const auto first = text.find_first_not_of(" \t\r");
      if (first == std::string::npos || text[first] == '#') continue;
      l = {line_, std::move(text)};
      if (offset) *offset = at;
      return true;
    }
    return false;
  }
  std::size_t line() const { return line_; }

 private:
  std::istream& in_;
  std::string path_;
  std::size_t line_;       // of the last line read
  std::uint64_t offset_;  // of the next line
};

PoseFormat detect(const Line& l, const std::string& path) {
  const std::size_t n = split_whitespace(l.text).size();
  if (l.text.find(',') != std::string::npos) return PoseFormat::Csv4x4;
  if (n == 12) return PoseFormat::Kitti;
  if (n == 8) return PoseFormat::Tum;
  throw bad(path, l.number, "cannot tell the pose format: expected 12 numbers (KITTI), 8 (TUM) or "
                            "comma-separated 4x4 rows (CSV), found " + std::to_string(n) + " fields");
}

// The pose that starts at data line `first` (the CSV's takes four lines).
PoseEntry parse_pose(const Line& first, DataLines& rest, PoseFormat format, const std::string& path) {
  if (format == PoseFormat::Kitti) {
    const auto v = numbers(split_whitespace(first.text), path, first.number);
    expect(v.size(), 12, path, first.number, "a 3x4 row-major pose");
    const int t[3] = {4, 8, 12};
    const Pose3 pose = from_rows(v);
    check_pose(pose, path, first.number, t, "fields 1-3, 5-7, 9-11");
    return {pose, 0, false, first.number};
  }
  if (format == PoseFormat::Tum) {
    const auto v = numbers(split_whitespace(first.text), path, first.number);
    expect(v.size(), 8, path, first.number, "t x y z qx qy qz qw");
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-6) throw bad(path, first.number, "quaternion qx qy qz qw has zero length");
    Pose3 p = Pose3::Identity();
    p.linear() = q.normalized().toRotationMatrix();
    p.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    const int t[3] = {2, 3, 4};
    check_pose(p, path, first.number, t, "fields 5-8");
    return {p, v[0], true, first.number};
  }
  std::vector<double> rows;
  Line l = first, last = first;
  for (std::size_t r = 0; r < 4; ++r) {
    if (r > 0 && !rest.next(l))
      throw bad(path, last.number, "expected 4 lines per pose (a 4x4 matrix), the file ends after " +
                                       std::to_string(r) + " of pose " + std::to_string(first.number));
    const auto v = numbers(split_on(l.text, ','), path, l.number);
    expect(v.size(), 4, path, l.number, "one row of a 4x4 pose, comma-separated");
    rows.insert(rows.end(), v.begin(), v.end());
    last = l;
  }
  if (rows[12] != 0 || rows[13] != 0 || rows[14] != 0)
    throw bad(path, last.number, "the last row of a pose must be 0,0,0,timestamp");
  const int t[3] = {4, 8, 12};  // the fourth value of rows 1-3
  const Pose3 pose = from_rows(rows);
  check_pose(pose, path, first.number, t, "rows 1-3, values 1-3");
  return {pose, rows[15], true, first.number};
}

// `what` names the file in the error: "pose file", "calibration file".
std::ifstream open_text(const std::string& path, const char* what = "pose file") {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the " + what);
  return in;
}

}  // namespace

PoseIndex PoseIndex::open(const std::string& path, PoseFormat format, const std::function<void(const PoseEntry&)>& each) {
  std::ifstream in = open_text(path);
  DataLines lines(in, path, 0, 0);
  PoseIndex index;
  index.path_ = path;
  Line l;
  std::uint64_t offset = 0;
  while (lines.next(l, &offset)) {
    if (index.places_.empty()) index.format_ = format == PoseFormat::Auto ? detect(l, path) : format;
    const PoseEntry e = parse_pose(l, lines, index.format_, path);
    if (!index.places_.empty() && !(e.time >= index.places_.back().time)) index.ascending_ = false;
    index.places_.push_back({offset, l.number - 1, e.time});
    if (each) each(e);
  }
  if (in.bad()) throw std::runtime_error(path + ": reading the pose file failed");
  if (index.places_.empty()) throw std::runtime_error(path + ": no poses in the file");
  return index;
}

PoseEntry PoseIndex::at(std::size_t i) const {
  const Place& p = places_.at(i);
  if (!in_) in_ = std::make_shared<std::ifstream>(open_text(path_));
  in_->clear();
  in_->seekg(static_cast<std::streamoff>(p.offset));
  DataLines lines(*in_, path_, p.line, p.offset);
  Line l;
  if (!lines.next(l)) throw std::runtime_error(path_ + ": changed while it was read (pose " + std::to_string(i) + ")");
  return parse_pose(l, lines, format_, path_);
}

PoseFile read_poses(const std::string& path, PoseFormat format) {
  PoseFile file{path, format, {}};
  file.format = PoseIndex::open(path, format, [&](const PoseEntry& e) { file.poses.push_back(e); }).format();
  return file;
}

Pose3 read_kitti_calibration(const std::string& path) {
  std::ifstream in = open_text(path, "calibration file");
  DataLines lines(in, path, 0, 0);
  for (Line l; lines.next(l);) {
    std::vector<std::string> tokens = split_whitespace(l.text);
    if (tokens.front() != "Tr:") continue;
    tokens.erase(tokens.begin());
    const std::vector<double> v = numbers(tokens, path, l.number);
    expect(v.size(), 12, path, l.number, "Tr: a 3x4 row-major transform");
    const Pose3 tr = from_rows(v);
    const int t[3] = {4, 8, 12};
    check_pose(tr, path, l.number, t, "fields 1-3, 5-7, 9-11");
    return tr;
  }
  if (in.bad()) throw std::runtime_error(path + ": reading the calibration file failed");
  throw std::runtime_error(path + ": no 'Tr:' line (the LiDAR-to-camera transform of a KITTI calib.txt)");
}

PoseWriter::PoseWriter(std::ostream& out, PoseFormat format) : out_(out), tum_(format == PoseFormat::Tum) {
  if (format != PoseFormat::Kitti && format != PoseFormat::Tum)
    throw std::invalid_argument("poses are written as KITTI or TUM lines");
  if (tum_) out_ << "# timestamp tx ty tz qx qy qz qw\n";
}

void PoseWriter::add(double time, const Pose3& pose) {
  char buf[256];
  if (tum_) {
    const Eigen::Quaterniond q(pose.linear());
    const Eigen::Vector3d& t = pose.translation();
    std::snprintf(buf, sizeof(buf), "%.9f %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", time, t.x(), t.y(), t.z(),
                  q.x(), q.y(), q.z(), q.w());
    out_ << buf;
    return;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof(buf), "%.17g", pose.matrix()(r, c));
      out_ << buf << (r == 2 && c == 3 ? "\n" : " ");
    }
}

void write_kitti_poses(const std::string& path, const std::vector<Pose3>& poses) {
  write_atomically(path, [&](std::ostream& out) {
    PoseWriter w(out, PoseFormat::Kitti);
    for (const auto& p : poses) w.add(0, p);
  });
}

void write_tum_poses(const std::string& path, const std::vector<double>& times, const std::vector<Pose3>& poses) {
  write_atomically(path, [&](std::ostream& out) {
    PoseWriter w(out, PoseFormat::Tum);
    for (std::size_t i = 0; i < poses.size(); ++i) w.add(times.at(i), poses[i]);
  });
}

std::vector<Pose3> poses_of(const PoseFile& file) {
  std::vector<Pose3> out;
  out.reserve(file.poses.size());
  for (const PoseEntry& e : file.poses) out.push_back(e.pose);
  return out;
}

Pose3 parse_mount(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    char* end = nullptr;
    const double d = std::strtod(part.c_str(), &end);
    if (part.empty() || *end || !std::isfinite(d))
      throw std::invalid_argument("'" + part + "' is not a number; expected x,y,z,roll,pitch,yaw (m, degrees)");
    v.push_back(d);
  }
  if (v.size() != 6) throw std::invalid_argument("expected six numbers x,y,z,roll,pitch,yaw (m, degrees)");
  const double r = M_PI / 180;
  return pose_xyz_rpy(v[0], v[1], v[2], v[3] * r, v[4] * r, v[5] * r);
}

}  // namespace esoc
