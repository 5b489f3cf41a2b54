// SIGTERM, SIGINT and SIGHUP end a run cleanly: the handler only notes the
// signal, and the run stops at its next scan by throwing Interrupted, so
// that every output's temporary is removed as the stack unwinds and the
// outputs last committed stay as they were. A second signal ends the
// process at once (a run stuck in a long step is still stoppable).
#pragma once

#include <stdexcept>

namespace esoc {

struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal);
  int signal;
};

// Installs the handlers (once, from main).
void handle_interrupts();
// Throws Interrupted when a signal came.
void throw_if_interrupted();

}  // namespace esoc
