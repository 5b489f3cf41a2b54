// The input flags every command that reads a sequence takes (--input,
// --poses, --pose-format, --time-tolerance, or --bag and its topics), and
// the map's run record as their defaults for the commands that read a map
// (evaluate, render).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "app/input.hpp"
#include "io/run_record.hpp"

namespace esoc::cli {

using app::Input;
using app::InputSpec;


// --input and the pose pairing flags, or --bag and its topic flags; the
// record's values where a flag is not given.
InputSpec read_input_flags(Args& args, const RunRecord* record = nullptr);

// A map's points and, when it has one, its run record.
struct RecordedMap {
  std::string path;
  std::vector<float> xyz;
  std::optional<RunRecord> record;
  const RunRecord* run() const { return record ? &*record : nullptr; }
};
RecordedMap read_recorded_map(const std::string& path);

// The one map a command (evaluate, render) takes as its argument, read with
// its record; `usage` is the command's synopsis for the error.
RecordedMap read_map_argument(const std::vector<std::string>& tokens, const char* usage);

// `tokens` plus "--name value" for each recorded parameter they do not give
// (and that the engine in force uses), so that an explicit flag overrides
// the record and the rest reproduce the run.
std::vector<std::string> with_recorded_params(const std::vector<std::string>& tokens, const RunRecord& record);

// Whether `tokens` give a gate parameter (then the record's outcomes no
// longer describe the run asked for).
bool gives_gate_flag(const std::vector<std::string>& tokens);

}  // namespace esoc::cli
