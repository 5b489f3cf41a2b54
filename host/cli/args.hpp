// A small command-line parser: "--name value", "--name=value" and boolean
// switches; every option must be consumed, so a typo is an error, not ignored.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/usage_error.hpp"

namespace esoc::cli {

using app::UsageError;

class Args {
 public:
  Args(const std::vector<std::string>& tokens, const std::set<std::string>& switches);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback);
  std::string required(const std::string& name);
  double number(const std::string& name, double fallback);
  std::uint64_t count(const std::string& name, std::uint64_t fallback);
  bool enabled(const std::string& name);
  const std::vector<std::string>& positional() const { return positional_; }

  // Throws UsageError for options given but never asked for, and for more
  // than `positional` arguments that are not options.
  void finish(std::size_t positional = 0) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> used_;
  std::vector<std::string> positional_;
};

}  // namespace esoc::cli
