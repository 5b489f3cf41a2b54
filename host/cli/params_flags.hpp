// The pipeline's parameters from the command line, through the parameter
// table (map, evaluate, render, compile and the FPGA model share them).
#pragma once

#include <string>

#include "cli/args.hpp"
#include "core/params.hpp"

namespace esoc::cli {

// The engine's defaults, then every parameter flag given; a flag the chosen
// engine does not use is a usage error naming it.
Params read_params(Args& args);

// The parameter section of --help: every flag, its help and its default.
std::string params_usage();

}  // namespace esoc::cli
