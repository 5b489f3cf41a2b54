// A request that cannot be carried out as asked (a bad flag, an output that
// is an input): exit status 2, nothing written.
#pragma once

#include <stdexcept>

namespace esoc::app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace esoc::app
