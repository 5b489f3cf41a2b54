// The pipeline's parameters from the command line (map and evaluate share them).
#pragma once

#include "args.hpp"
#include "params.hpp"

namespace esoc::cli {

Params read_params(Args& args);

}  // namespace esoc::cli
