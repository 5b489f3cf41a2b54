#include "sequence.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "kitti_bin.hpp"
#include "pcd.hpp"
#include "pose_pairing.hpp"
#include "text.hpp"

namespace esoc {
namespace fs = std::filesystem;
namespace {

struct Found {
  fs::path path;
  unsigned long long number = 0;
};

// The last run of digits in the file's stem: full127 -> 127, 000042 -> 42.
bool stem_number(const fs::path& p, unsigned long long* n) {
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
  return true;
}

std::vector<Found> list_scans(const fs::path& dir, const std::string& ext) {
  std::vector<Found> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ext) continue;
    // A scan's name on anything but a readable file is an error, not a gap.
    if (!e.is_regular_file())
      throw std::runtime_error(e.path().string() + ": named like a scan but " +
                               (e.is_directory() ? "a directory" : !fs::exists(e.path()) ? "a dangling link"
                                                                                         : "not a regular file"));
    Found f{e.path(), 0};
    if (!stem_number(f.path, &f.number))
      throw std::runtime_error(f.path.string() + ": no number in the file name to pair it with a pose");
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const Found& a, const Found& b) {
    return a.number != b.number ? a.number < b.number : a.path < b.path;
  });
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i].number == out[i - 1].number)
      throw std::runtime_error(out[i].path.string() + ": same number as " + out[i - 1].path.string());
  if (out.empty()) throw std::runtime_error(dir.string() + ": no *" + ext + " scans");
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

std::vector<double> scan_times(const fs::path& dir, const std::vector<Found>& scans) {
  std::vector<double> times;
  const fs::path listed = dir / "times.txt";
  if (fs::exists(listed)) {
    std::istringstream in(read_file(listed.string()));
    std::size_t line = 0;
    for (std::string text; std::getline(in, text);) {
      ++line;
      if (split_whitespace(text).empty()) continue;
      double t;
      if (!parse_number(split_whitespace(text)[0], &t) || !std::isfinite(t))
        throw std::runtime_error(listed.string() + ":" + std::to_string(line) + ": expected a time in seconds");
      times.push_back(t);
    }
    if (times.size() < scans.size())
      throw std::runtime_error(listed.string() + ": " + std::to_string(times.size()) + " times for " +
                               std::to_string(scans.size()) + " scans");
    return times;
  }
  for (const auto& s : scans) {
    const std::string stem = s.path.stem().string();
    double t;
    if (!parse_number(stem, &t))
      throw std::runtime_error(s.path.string() + ": a TUM pose file pairs by time, but the file name is not a "
                                                 "time and there is no times.txt");
    const bool nanoseconds = stem.size() >= 16 && stem.find_first_not_of("0123456789") == std::string::npos;
    times.push_back(nanoseconds ? static_cast<double>(s.number) * 1e-9 : t);
  }
  return times;
}

}  // namespace

Sequence Sequence::open(const std::string& dir_name, const SequenceOptions& options) {
  const fs::path dir(dir_name);
  if (!fs::is_directory(dir)) throw std::runtime_error(dir_name + ": not a directory");
  std::vector<Found> scans;
  if (fs::is_directory(dir / "velodyne")) scans = list_scans(dir / "velodyne", ".bin");
  else scans = list_scans(fs::is_directory(dir / "scans") ? dir / "scans" : dir, ".pcd");

  Sequence seq;
  seq.pose_path_ = options.poses.empty() ? discover_poses(dir, options.poses_optional) : options.poses;
  if (seq.pose_path_.empty()) {
    const std::vector<double> listed = fs::exists(dir / "times.txt") ? scan_times(dir, scans) : std::vector<double>{};
    for (std::size_t i = 0; i < scans.size(); ++i)
      seq.scans_.push_back({scans[i].path.string(), Pose3::Identity(), listed.empty() ? static_cast<double>(i) : listed[i],
                            !listed.empty()});
    return seq;
  }
  const PoseFile poses = read_poses(seq.pose_path_, options.format);
  seq.format_ = poses.format;
  if (poses.format == PoseFormat::Tum) {
    const auto times = scan_times(dir, scans);
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const PoseEntry& p = pose_by_time(poses, times[i], options.time_tolerance_s, scans[i].path.string());
      seq.scans_.push_back({scans[i].path.string(), p.pose, times[i], true});
    }
  } else {
    const std::vector<double> listed = fs::exists(dir / "times.txt") ? scan_times(dir, scans) : std::vector<double>{};
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const Found& s = scans[i];
      const PoseEntry& p = pose_by_index(poses, s.number, s.path.string());
      ScanEntry e{s.path.string(), p.pose, static_cast<double>(i), false};
      if (!listed.empty()) e.time = listed[i], e.has_time = true;
      else if (p.has_time) e.time = p.time, e.has_time = true;
      seq.scans_.push_back(e);
    }
  }
  return seq;
}

std::vector<Pose3> Sequence::poses() const {
  std::vector<Pose3> out;
  out.reserve(scans_.size());
  for (const auto& s : scans_) out.push_back(s.pose);
  return out;
}

std::vector<float> Sequence::load(std::size_t i) const { return read_scan(scans_.at(i).path); }

void Sequence::load(std::size_t i, std::vector<float>& xyz) const { read_scan(scans_.at(i).path, xyz); }

std::vector<float> read_scan(const std::string& path) {
  std::vector<float> xyz;
  read_scan(path, xyz);
  return xyz;
}

void read_scan(const std::string& path, std::vector<float>& xyz) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".bin") read_kitti_bin(path, xyz);
  else if (ext == ".pcd") xyz = read_pcd(path);
  else throw std::runtime_error(path + ": unknown scan format (expected .bin or .pcd)");
}

}  // namespace esoc
