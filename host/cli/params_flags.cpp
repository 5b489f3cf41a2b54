#include "cli/params_flags.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/param_table.hpp"

namespace esoc::cli {

Params read_params(Args& args, std::vector<ParamSetting>* given) {
  std::vector<ParamSetting> settings;
  for (const ParamField& f : param_fields())
    if (args.has(f.name)) settings.push_back({f.name, args.text(f.name, "")});
  if (given) *given = settings;
  try {
    return resolve_params(settings);
  } catch (const ParamError& e) {
    throw UsageError(e.what());
  }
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
