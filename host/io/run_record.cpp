#include "io/run_record.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <stdexcept>

#include "core/param_table.hpp"

namespace esoc {
namespace {

constexpr const char* kPrefix = "esoc-lam ";
constexpr const char* kVersion = "run-record 1";

// A letter per outcome and a count per run of them keeps the record of a
// long run one short line.
char outcome_letter(Outcome o) {
  switch (o) {
    case Outcome::Init: return 'i';
    case Outcome::Integrated: return 'm';
    case Outcome::Revisit: return 'r';
    case Outcome::Skipped: return 's';
    case Outcome::Unconverged: return 'u';
  }
  return '?';
}

// Calls `each` with every run of a log's text ("ims3m"); throws
// std::invalid_argument at a letter or count that is not one.
void for_each_run(const std::string& text, const std::function<void(Outcome, std::size_t)>& each) {
  const std::string letters = "imrsu";
  const Outcome all[] = {Outcome::Init, Outcome::Integrated, Outcome::Revisit, Outcome::Skipped, Outcome::Unconverged};
  for (std::size_t i = 0; i < text.size();) {
    const char l = text[i];
    if (letters.find(l) == std::string::npos)
      throw std::invalid_argument(std::string("expected the letters i, m, r, s and u, each with an optional count, found '") +
                                  l + "'");
    std::size_t j = i + 1;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    std::size_t n = 1;
    if (j > i + 1) {
      const unsigned long long most = std::min<unsigned long long>(1000000000000ULL, SIZE_MAX);
      const unsigned long long c = j - i - 1 > 13 ? most + 1 : std::stoull(text.substr(i + 1, j - i - 1));
      if (text[i + 1] == '0' || c > most)
        throw std::invalid_argument("count '" + text.substr(i + 1, j - i - 1) + "' after '" + l + "' is not 1 to " +
                                    std::to_string(most));
      n = static_cast<std::size_t>(c);
    }
    each(all[letters.find(l)], n);
    i = j;
  }
}

std::runtime_error bad(const std::string& path, const std::string& key, const std::string& what) {
  return std::runtime_error(path + ": header comment 'esoc-lam " + key + "': " + what);
}

}  // namespace

OutcomeLog::OutcomeLog(std::initializer_list<Outcome> outcomes) {
  for (const Outcome o : outcomes) add(o);
}

void OutcomeLog::add(Outcome o, std::size_t n) {
  if (n == 0) return;
  if (size_ > 0 && o == last_) {
    count_ += n;
  } else {
    flush();
    last_ = o;
    count_ = n;
  }
  size_ += n;
}

void OutcomeLog::flush() {
  if (count_ == 0) return;
  done_ += outcome_letter(last_);
  if (count_ > 1) done_ += std::to_string(count_);
  count_ = 0;
}

std::string OutcomeLog::text() const {
  OutcomeLog copy = *this;
  copy.flush();
  return copy.done_;
}

std::vector<Outcome> OutcomeLog::expand() const {
  std::vector<Outcome> out;
  out.reserve(size_);
  for_each_run(text(), [&](Outcome o, std::size_t n) { out.insert(out.end(), n, o); });
  return out;
}

OutcomeLog OutcomeLog::parse(const std::string& text) {
  OutcomeLog log;
  for_each_run(text, [&](Outcome o, std::size_t n) { log.add(o, n); });
  return log;
}

std::vector<std::pair<std::string, std::string>> record_params(const Params& p) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ParamField& f : param_fields())
    if (engine_uses(p.engine, f.group)) out.emplace_back(f.name, f.get(p));
  return out;
}

std::vector<std::string> record_comments(const RunRecord& r) {
  std::vector<std::string> lines = {std::string(kPrefix) + kVersion};
  auto add = [&](const std::string& key, const std::string& value) {
    if (value.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument(key + " '" + value + "' holds a line break: it cannot be recorded in the map");
    lines.push_back(kPrefix + key + " " + value);
  };
  add("input", r.input);
  if (r.bag) {
    add("bag-cloud-topic", r.cloud_topic);
    add("bag-odom-topic", r.odom_topic);
    add("bag-imu-topic", r.imu_topic);
    add("bag-lidar-mount", r.lidar_mount);
  }
  add("poses", r.poses);
  add("pose-format", r.pose_format);
  add("time-tolerance", exact_text(r.time_tolerance_s));
  add("frame", r.frame);
  for (const auto& [name, value] : r.params) add("param", name + " " + value);
  add("outcomes", r.outcomes.text());
  if (!r.trajectory.empty()) {
    add("trajectory", r.trajectory);
    add("trajectory-format", r.trajectory_format);
  }
  return lines;
}

std::optional<RunRecord> parse_record(const std::vector<std::string>& comments, const std::string& path) {
  RunRecord r;
  bool found = false, have_outcomes = false, have_poses = false;
  for (const std::string& c : comments) {
    if (c.rfind(kPrefix, 0) != 0) continue;
    const std::string rest = c.substr(std::string(kPrefix).size());
    const auto space = rest.find(' ');
    const std::string key = rest.substr(0, space), value = space == std::string::npos ? "" : rest.substr(space + 1);
    if (rest == kVersion) {
      found = true;
    } else if (key == "run-record") {
      throw bad(path, key, "version " + value + " is not one this esoc-lam reads (1)");
    } else if (key == "input") {
      r.input = value;
    } else if (key == "bag-cloud-topic") {
      r.bag = true;
      r.cloud_topic = value;
    } else if (key == "bag-odom-topic") {
      r.odom_topic = value;
    } else if (key == "bag-imu-topic") {
      r.imu_topic = value;
    } else if (key == "bag-lidar-mount") {
      r.lidar_mount = value;
    } else if (key == "poses") {
      have_poses = true;  // empty: the run had none (registration alone)
      r.poses = value;
    } else if (key == "pose-format") {
      r.pose_format = value;
    } else if (key == "time-tolerance") {
      char* end = nullptr;
      r.time_tolerance_s = std::strtod(value.c_str(), &end);
      if (value.empty() || *end || !(r.time_tolerance_s >= 0)) throw bad(path, key, "expected seconds, found '" + value + "'");
    } else if (key == "frame") {
      r.frame = value;
    } else if (key == "param") {
      const auto sep = value.find(' ');
      if (sep == std::string::npos) throw bad(path, key, "expected NAME VALUE, found '" + value + "'");
      if (!find_param(value.substr(0, sep)))
        throw bad(path, key, "'" + value.substr(0, sep) + "' is not a parameter of this esoc-lam");
      r.params.emplace_back(value.substr(0, sep), value.substr(sep + 1));
    } else if (key == "outcomes") {
      have_outcomes = true;
      try {
        r.outcomes = OutcomeLog::parse(value);
      } catch (const std::invalid_argument& e) {
        throw bad(path, key, e.what());
      }
    } else if (key == "trajectory") {
      r.trajectory = value;
    } else if (key == "trajectory-format") {
      r.trajectory_format = value;
    }
  }
  if (!found) return std::nullopt;
  if (r.input.empty() || !have_poses || !have_outcomes)
    throw std::runtime_error(path + ": the run record lacks its input, poses or outcomes");
  return r;
}

std::vector<std::size_t> mapped_indices(const OutcomeLog& log) {
  const std::vector<Outcome> outcomes = log.expand();
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    if (outcomes[i] == Outcome::Init || outcomes[i] == Outcome::Integrated) out.push_back(i);
  return out;
}

}  // namespace esoc
