#include "io/interrupt.hpp"

#include <signal.h>

#include <cstring>
#include <string>

namespace esoc {
namespace {

volatile sig_atomic_t received = 0;

void note(int signal) {
  if (received != 0) {  // the second: at once
    ::signal(signal, SIG_DFL);
    ::raise(signal);
    return;
  }
  received = signal;
}

}  // namespace

Interrupted::Interrupted(int s)
    : std::runtime_error(std::string("stopped by SIG") + sigabbrev_np(s) + "; nothing of this run was written"),
      signal(s) {}

void handle_interrupts() {
  struct sigaction action {};
  action.sa_handler = note;
  action.sa_flags = SA_RESTART;  // reads and writes go on; the run stops between scans
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &action, nullptr);
}

void throw_if_interrupted() {
  if (received != 0) throw Interrupted(received);
}

}  // namespace esoc
