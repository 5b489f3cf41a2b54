// The pipeline's parameters from the command line, through the parameter
// table (map, evaluate, render, compile and the FPGA model share them).
#pragma once

#include <string>

#include "cli/args.hpp"
#include "core/param_table.hpp"
#include "core/params.hpp"

namespace esoc::cli {

// The engine's defaults, then every parameter flag given; a flag the chosen
// engine does not use is a usage error naming it.
// `settings`, when asked: the flags given, as the table names them, for a
// later resolve_params (the hash engine's with the first scan).
Params read_params(Args& args, std::vector<ParamSetting>* settings = nullptr);

// The parameter section of --help: every flag, its help and its default.
std::string params_usage();

}  // namespace esoc::cli
