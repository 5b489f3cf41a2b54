#include "cli/args.hpp"

#include <cmath>

#include "io/text.hpp"

namespace esoc::cli {

Args::Args(const std::vector<std::string>& tokens, const std::set<std::string>& switches) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t.rfind("--", 0) != 0) {
      if (t.size() > 1 && t[0] == '-') throw UsageError("unknown option " + t + " (options are spelt --name)");
      positional_.push_back(t);
      continue;
    }
    std::string name = t.substr(2), value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    } else if (switches.count(name)) {
      value = "1";
    } else {
      if (i + 1 == tokens.size()) throw UsageError("--" + name + " needs a value");
      value = tokens[++i];
    }
    if (values_.count(name)) throw UsageError("--" + name + " given twice");
    values_[name] = value;
  }
}

std::string Args::text(const std::string& name, const std::string& fallback) {
  used_.insert(name);
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::required(const std::string& name) {
  if (!has(name)) throw UsageError("--" + name + " is required");
  return text(name, "");
}

double Args::number(const std::string& name, double fallback) {
  used_.insert(name);
  if (!has(name)) return fallback;
  const std::string v = values_.at(name);
  double d;
  if (!parse_number(v, &d) || !std::isfinite(d)) throw UsageError("--" + name + ": expected a number, found '" + v + "'");
  return d;
}

std::uint64_t Args::count(const std::string& name, std::uint64_t fallback) {
  used_.insert(name);
  if (!has(name)) return fallback;
  const std::string v = values_.at(name);
  double d;
  if (!parse_number(v, &d) || d < 0 || d != std::floor(d) || d > 9.0e15)
    throw UsageError("--" + name + ": expected a whole non-negative number, found '" + v + "'");
  return static_cast<std::uint64_t>(d);
}

bool Args::enabled(const std::string& name) { return has(name) && text(name, "") != "0"; }

void Args::finish(std::size_t positional) const {
  for (const auto& [name, value] : values_)
    if (!used_.count(name)) throw UsageError("unknown option --" + name);
  if (positional_.size() > positional) throw UsageError("unexpected argument '" + positional_[positional] + "'");
}

}  // namespace esoc::cli
