#include "params_flags.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "param_table.hpp"

namespace esoc::cli {
namespace {

void set(Params& p, const ParamField& f, const std::string& text) {
  try {
    f.set(p, text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + f.name + ": " + e.what());
  }
}

}  // namespace

Params read_params(Args& args) {
  const auto& fields = param_fields();
  Params p;
  set(p, fields.front(), args.text("engine", "paper"));  // the engine first: it sets the others' defaults
  for (const ParamField& f : fields) {
    if (f.group == ParamGroup::Engine || !args.has(f.name)) continue;
    if (!engine_uses(p.engine, f.group))
      throw UsageError(std::string("--") + f.name + " is a " + group_name(f.group) + " parameter; --engine " +
                       fields.front().get(p) + " does not use it");
    set(p, f, args.text(f.name, ""));
  }
  if (p.engine == Engine::Hash && !args.has("leaf")) p.hash_leaf_m = default_hash_leaf_m(p.max_range_m);
  if (p.engine == Engine::Hash && !args.has("registration-degeneracy"))
    p.registration_degeneracy = default_registration_degeneracy(p.odometry_drift);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return p;
}

std::string params_usage() {
  std::string out;
  ParamGroup group = ParamGroup::Engine;
  const Params paper = engine_defaults(Engine::Paper), hash = engine_defaults(Engine::Hash);
  for (const ParamField& f : param_fields()) {
    if (f.group != group || out.empty()) out += std::string("  ") + group_name(f.group) + " parameters:\n";
    group = f.group;
    std::string defaults = f.get(engine_uses(Engine::Paper, f.group) ? paper : hash);
    if (f.group == ParamGroup::Scan && f.get(hash) != f.get(paper)) defaults += "; hash engine " + f.get(hash);
    std::string flag = std::string("--") + f.name + " " + f.metavar;
    char line[512];
    std::snprintf(line, sizeof(line), "  %-30s %s [%s]\n", flag.c_str(), f.help, defaults.c_str());
    out += line;
  }
  return out;
}

}  // namespace esoc::cli
