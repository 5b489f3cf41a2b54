#include "io/sequence.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/kitti_bin.hpp"
#include "io/pcd.hpp"
#include "io/pose_pairing.hpp"
#include "io/text.hpp"

namespace esoc {
namespace fs = std::filesystem;
namespace {

// The last run of digits in the file's stem: full127 -> 127, 000042 -> 42;
// `at` gets where it starts.
bool stem_number(const fs::path& p, unsigned long long* n, std::size_t* at = nullptr, std::size_t* digits_out = nullptr) {
  const std::string stem = p.stem().string();
  const auto last = stem.find_last_of("0123456789");
  if (last == std::string::npos) return false;
  auto first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(stem[first - 1]))) --first;
  const std::string digits = stem.substr(first, last - first + 1);
  errno = 0;
  *n = std::strtoull(digits.c_str(), nullptr, 10);
  if (errno == ERANGE)
    throw std::runtime_error(p.string() + ": the number " + digits + " in the file name does not fit in 64 bits");
  if (at) *at = first;
  if (digits_out) *digits_out = digits.size();
  return last + 1 == stem.size();
}

std::string padded(std::uint64_t n, std::size_t width) {
  std::string d = std::to_string(n);
  return d.size() < width ? std::string(width - d.size(), '0') + d : d;
}

// The scans of `dir`: their numbers when every name follows the first one's
// pattern, else their names; sorted by number, checked for duplicates.
struct Listing {
  bool patterned = true;
  std::string prefix;
  std::size_t width = 0;
  std::vector<std::uint64_t> numbers;
  std::vector<std::pair<std::uint64_t, std::string>> named;
};

Listing list_scans(const fs::path& dir, const std::string& ext) {
  Listing out;
  bool first = true;
  const std::string other = ext == ".bin" ? ".pcd" : ".bin";
  for (const auto& e : fs::directory_iterator(dir)) {
    // A scan of the other format would be skipped, leaving a gap.
    if (e.path().extension() == other)
      throw std::runtime_error(e.path().string() + ": a " + other + " scan among the " + ext + " scans of " +
                               dir.string() + "; expected one format in a folder (convert it, or move it out)");
    if (e.path().extension() != ext) continue;
    // A scan's name on anything but a readable file is an error, not a gap.
    if (!e.is_regular_file())
      throw std::runtime_error(e.path().string() + ": named like a scan but " +
                               (e.is_directory() ? "a directory" : !fs::exists(e.path()) ? "a dangling link"
                                                                                         : "not a regular file"));
    unsigned long long number = 0;
    std::size_t at = 0, digits = 0;
    const bool ends_in_number = stem_number(e.path(), &number, &at, &digits);
    if (digits == 0) throw std::runtime_error(e.path().string() + ": no number in the file name to pair it with a pose");
    const std::string name = e.path().filename().string();
    if (first) {
      out.prefix = name.substr(0, at);
      out.width = digits;
      first = false;
    }
    if (out.patterned && !(ends_in_number && name == out.prefix + padded(number, out.width) + ext)) {
      out.patterned = false;  // keep names from here on
      for (const std::uint64_t n : out.numbers) out.named.emplace_back(n, out.prefix + padded(n, out.width) + ext);
      out.numbers = {};
    }
    if (out.patterned) out.numbers.push_back(number);
    else out.named.emplace_back(number, name);
  }
  if (out.numbers.empty() && out.named.empty()) throw std::runtime_error(dir.string() + ": no *" + ext + " scans");
  if (out.patterned) {
    std::sort(out.numbers.begin(), out.numbers.end());  // one name a number: no duplicates
  } else {
    std::sort(out.named.begin(), out.named.end());
    for (std::size_t i = 1; i < out.named.size(); ++i)
      if (out.named[i].first == out.named[i - 1].first)
        throw std::runtime_error((dir / out.named[i].second).string() + ": same number as " +
                                 (dir / out.named[i - 1].second).string());
  }
  return out;
}

// The pose file in `dir`; empty when there is none and `optional`.
std::string discover_poses(const fs::path& dir, bool optional) {
  for (const char* name : {"poses.txt", "poses.csv"})
    if (fs::exists(dir / name)) return (dir / name).string();
  std::vector<fs::path> csv;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") csv.push_back(e.path());
  if (csv.size() == 1) return csv.front().string();
  if (optional) return "";
  throw std::runtime_error(dir.string() + ": no pose file (looked for poses.txt, poses.csv and a single *.csv); "
                                          "name one with --poses FILE, or map with registration alone "
                                          "(--engine hash)");
}

// times.txt: a time per scan, in file order.
std::vector<double> listed_times(const fs::path& listed, std::size_t scans) {
  std::vector<double> times;
  std::ifstream in(listed);
  if (!in) throw std::runtime_error(listed.string() + ": cannot open");
  std::size_t line = 0;
  for (std::string text; read_line(in, text, listed.string(), line + 1);) {
    ++line;
    const auto tokens = split_whitespace(text);
    if (tokens.empty()) continue;
    double t;
    if (!parse_number(tokens[0], &t) || !std::isfinite(t))
      throw std::runtime_error(listed.string() + ":" + std::to_string(line) + ": expected a time in seconds");
    if (times.size() < scans) times.push_back(t);  // later lines are checked, not kept
  }
  if (times.size() < scans)
    throw std::runtime_error(listed.string() + ": " + std::to_string(times.size()) + " times for " +
                             std::to_string(scans) + " scans");
  return times;
}

}  // namespace

Sequence Sequence::open(const std::string& dir_name, const SequenceOptions& options) {
  const fs::path dir(dir_name);
  if (!fs::is_directory(dir)) throw std::runtime_error(dir_name + ": not a directory");
  Sequence seq;
  const bool kitti = fs::is_directory(dir / "velodyne");
  const fs::path scans = kitti ? dir / "velodyne" : fs::is_directory(dir / "scans") ? dir / "scans" : dir;
  seq.ext_ = kitti ? ".bin" : ".pcd";
  seq.dir_ = scans.string();
  Listing listing = list_scans(scans, seq.ext_);
  seq.patterned_ = listing.patterned;
  seq.prefix_ = listing.prefix;
  seq.width_ = listing.width;
  seq.numbers_ = std::move(listing.numbers);
  for (auto& [n, name] : listing.named) {
    seq.numbers_.push_back(n);
    seq.names_.push_back(std::move(name));
  }
  seq.tolerance_s_ = options.time_tolerance_s;
  seq.max_points_ = options.max_points;
  if (fs::exists(dir / "times.txt")) seq.listed_ = listed_times(dir / "times.txt", seq.size());

  const std::string pose_path = options.poses.empty() ? discover_poses(dir, options.poses_optional) : options.poses;
  if (pose_path.empty()) return seq;
  seq.poses_ = PoseIndex::open(pose_path, options.format);
  for (std::size_t i = 0; i < seq.size(); ++i) seq.pose_of(i);  // every scan has its pose, or the error is now
  return seq;
}

std::string Sequence::name(std::size_t i) const { return patterned_ ? prefix_ + padded(numbers_[i], width_) + ext_ : names_[i]; }

std::uint64_t Sequence::number(std::size_t i) const { return numbers_[i]; }

double Sequence::name_time(std::size_t i) const {
  const std::string file = name(i), stem = fs::path(file).stem().string();
  double t;
  if (!parse_number(stem, &t))
    throw std::runtime_error(path(i) + ": a TUM pose file pairs by time, but the file name is not a time and there is no times.txt");
  const bool nanoseconds = stem.size() >= 16 && stem.find_first_not_of("0123456789") == std::string::npos;
  return nanoseconds ? static_cast<double>(number(i)) * 1e-9 : t;
}

std::size_t Sequence::pose_of(std::size_t i) const {
  if (poses_->format() == PoseFormat::Tum)
    return pose_by_time(*poses_, listed_.empty() ? name_time(i) : listed_[i], tolerance_s_, path(i));
  return pose_by_index(*poses_, number(i), path(i));
}

const std::string& Sequence::pose_path() const {
  static const std::string none;
  return poses_ ? poses_->path() : none;
}

std::string Sequence::path(std::size_t i) const { return (fs::path(dir_) / name(i)).string(); }

ScanEntry Sequence::scan(std::size_t i) const {
  ScanEntry e{path(i), Pose3::Identity(), static_cast<double>(i), false};
  if (!listed_.empty()) e.time = listed_.at(i), e.has_time = true;
  if (!poses_) return e;
  const PoseEntry p = poses_->at(pose_of(i));
  e.pose = p.pose;
  if (poses_->format() == PoseFormat::Tum) {
    if (listed_.empty()) e.time = name_time(i);
    e.has_time = true;
  } else if (listed_.empty() && p.has_time) {
    e.time = p.time, e.has_time = true;
  }
  return e;
}

std::vector<Pose3> Sequence::poses() const {
  std::vector<Pose3> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(scan(i).pose);
  return out;
}

std::vector<float> Sequence::load(std::size_t i) const {
  std::vector<float> xyz;
  read_scan(scan(i).path, xyz, max_points_);
  return xyz;
}

void Sequence::load(std::size_t i, std::vector<float>& xyz) const { read_scan(path(i), xyz, max_points_); }

std::vector<float> read_scan(const std::string& path) {
  std::vector<float> xyz;
  read_scan(path, xyz);
  return xyz;
}

void read_scan(const std::string& path, std::vector<float>& xyz, std::size_t max_points) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".bin") read_kitti_bin(path, xyz, max_points);
  else if (ext == ".pcd") xyz = read_pcd(path, max_points);
  else throw std::runtime_error(path + ": unknown scan format (expected .bin or .pcd)");
}

}  // namespace esoc
