// The esoc-lam subcommands; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace esoc::cli {

int run_map(const std::vector<std::string>& args);
int run_simulate(const std::vector<std::string>& args);
int run_devices(const std::vector<std::string>& args);
int run_compile(const std::vector<std::string>& args);
int run_evaluate(const std::vector<std::string>& args);
int run_render(const std::vector<std::string>& args);

std::string usage();

}  // namespace esoc::cli
