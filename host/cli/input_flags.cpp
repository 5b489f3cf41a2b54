#include "cli/input_flags.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/output_set.hpp"
#include "core/param_table.hpp"
#include "io/pcd.hpp"
#include "io/text.hpp"

namespace esoc::cli {
namespace {

bool gives(const std::vector<std::string>& tokens, const std::string& name) {
  return std::any_of(tokens.begin(), tokens.end(), [&](const std::string& t) {
    return t == "--" + name || t.rfind("--" + name + "=", 0) == 0;
  });
}

}  // namespace

InputSpec read_input_flags(Args& args, const RunRecord* record) {
  InputSpec f;
  const bool recorded_bag = record && record->bag;
  const std::string folder = args.text("input", record && !recorded_bag ? record->input : "");
  const std::string bag = args.text("bag", recorded_bag ? record->input : "");
  if (args.has("input") && args.has("bag")) throw UsageError("--input and --bag: give one input");
  f.bag = args.has("bag") || (!args.has("input") && recorded_bag);
  f.input = f.bag ? bag : folder;
  if (f.input.find_first_of("\r\n") != std::string::npos)  // found now, not after the whole run
    throw UsageError(std::string(f.bag ? "--bag" : "--input") + " '" + f.input +
                     "': a path with a line break cannot be recorded in the map's header; rename it");
  f.cloud_topic = args.text("cloud-topic", recorded_bag ? record->cloud_topic : "");
  f.odom_topic = args.text("odom-topic", recorded_bag ? record->odom_topic : "");
  f.imu_topic = args.text("imu-topic", recorded_bag ? record->imu_topic : "");
  f.lidar_mount = args.text("lidar-mount", recorded_bag ? record->lidar_mount : "");
  if (!f.bag && (args.has("cloud-topic") || args.has("odom-topic") || args.has("imu-topic") || args.has("lidar-mount")))
    throw UsageError("--cloud-topic, --odom-topic, --imu-topic and --lidar-mount go with --bag");
  if (f.bag && (args.has("poses") || args.has("pose-format")))
    throw UsageError("--poses and --pose-format go with --input: a bag's poses are its odometry topic");
  f.sequence.poses = args.text("poses", record && !recorded_bag ? record->poses : "");
  try {
    f.sequence.format = parse_pose_format(args.text("pose-format", record && !recorded_bag ? record->pose_format : "auto"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  f.sequence.time_tolerance_s =
      args.number("time-tolerance", record ? record->time_tolerance_s : f.sequence.time_tolerance_s);
  if (f.sequence.time_tolerance_s < 0) throw UsageError("--time-tolerance: expected a non-negative number of seconds");
  return f;
}

RecordedMap read_recorded_map(const std::string& path) {
  recover_outputs(path);  // a run killed after its commit point: its set is finished first
  RecordedMap m;
  m.path = path;
  m.record = parse_record(read_pcd_header(path).comments, path);
  m.xyz = read_pcd(path);
  return m;
}

RecordedMap read_map_argument(const std::vector<std::string>& tokens, const char* usage) {
  const Args args(tokens, {});
  if (args.positional().size() != 1) throw UsageError(std::string("expected one map file: ") + usage);
  return read_recorded_map(args.positional()[0]);
}

std::vector<std::string> with_recorded_params(const std::vector<std::string>& tokens, const RunRecord& record) {
  std::string engine = "paper";
  for (const auto& [name, value] : record.params)
    if (name == "engine") engine = value;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] == "--engine" && i + 1 < tokens.size()) engine = tokens[i + 1];
    if (tokens[i].rfind("--engine=", 0) == 0) engine = tokens[i].substr(9);
  }
  const Engine in_force = engine == "hash" ? Engine::Hash : Engine::Paper;
  std::vector<std::string> out = tokens;
  for (const auto& [name, value] : record.params) {
    const ParamField* f = find_param(name);  // parse_record refused unknown names
    if (gives(tokens, name) || !engine_uses(in_force, f->group)) continue;
    out.push_back("--" + name);
    out.push_back(value);
  }
  return out;
}

bool gives_gate_flag(const std::vector<std::string>& tokens) {
  for (const ParamField& f : param_fields())
    if (f.group == ParamGroup::Gate && gives(tokens, f.name)) return true;
  return false;
}

}  // namespace esoc::cli
