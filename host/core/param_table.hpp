// The one table of the pipeline's parameters: name (the CLI flag without
// "--"), group, help, and exact text conversions. Parsing, --help, the
// report's parameter section and the map's record of how it was made are all
// generated from it, so they cannot disagree.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace esoc {

enum class ParamGroup {
  Engine,  // which engine (chooses the others' defaults)
  Gate,    // the odometry gate, both engines
  Scan,    // scope limiter, fixed point, floor, capacities: both engines
  Paper,   // the paper engine's stages only
  Hash,    // the hash engine only
  Registration,  // the hash engine's scan-to-map registration
};

struct ParamField {
  const char* name;     // "range"
  ParamGroup group;
  const char* metavar;  // "M"
  const char* help;
  bool numeric;         // a JSON number (else a string)
  std::string (*get)(const Params&);
  // Throws std::invalid_argument("expected ...") when `text` is not valid.
  void (*set)(Params&, const std::string& text);
};

// Every parameter, engine first, in the order --help lists them.
const std::vector<ParamField>& param_fields();

// The parameter named `name` (the flag without "--"), or nullptr.
const ParamField* find_param(const std::string& name);

const char* group_name(ParamGroup g);

// Whether `engine` reads the parameters of `group`.
bool engine_uses(Engine engine, ParamGroup group);

// Defaults of an engine: the paper's, or the hash engine's capacities.
Params engine_defaults(Engine engine);

// A parameter given by name (the flag without "--") as text.
struct ParamSetting {
  std::string name, text;
};

// The parameters of a run, the one place every default is worked out: the
// engine's defaults (the engine first: it sets the others'), each setting
// through the table, then the defaults that follow from other parameters
// for those not given (the hash engine's voxel side from its range, the
// bound on weakly seen directions from the odometry's drift); validated.
// Throws ParamError naming the flag ("--range: ...") for an unknown name, a
// bad value, a parameter the engine does not use, or a failed check.
struct ParamError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
//
// With the hash engine and a first scan (packed xyz, LiDAR frame, as the
// sensor reports it), the platform is guessed from it unless given
// (`guess`, when asked, says what was seen), and what is not given follows
// the platform: the range the scan's returns span; a floor cut 2 cm above
// the ground for a ground robot, none otherwise; the odometry drift of a
// hand-held sensor in all six directions, planar otherwise.
Params resolve_params(const std::vector<ParamSetting>& settings, const std::vector<float>* first_scan = nullptr,
                      PlatformGuess* guess = nullptr);

// A double as the shortest text that reads back to the same value.
std::string exact_text(double v);

}  // namespace esoc
