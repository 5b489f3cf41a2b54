// esoc-lam: the eSoC-SLAM mapping pipeline on OpenCL (PoCL or an FPGA) or the
// CPU reference.
#include <sys/resource.h>

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "io/interrupt.hpp"

int main(int argc, char** argv) {
  using namespace esoc::cli;
  const std::vector<std::string> args(argv + (argc > 1 ? 2 : 1), argv + argc);
  const std::string command = argc > 1 ? argv[1] : "";
  esoc::handle_interrupts();
  // Each output's temporary is held open (its lock) until the commit: a run
  // staging thousands of snapshots needs as many descriptors.
  if (rlimit files{}; ::getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
    files.rlim_cur = files.rlim_max;
    ::setrlimit(RLIMIT_NOFILE, &files);
  }
  try {
    if (command == "map") return run_map(args);
    if (command == "simulate") return run_simulate(args);
    if (command == "devices") return run_devices(args);
    if (command == "compile") return run_compile(args);
    if (command == "evaluate") return run_evaluate(args);
    if (command == "render") return run_render(args);
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(usage().c_str(), stdout);
      return 0;
    }
    std::fprintf(stderr, "esoc-lam: %s\n%s", command.empty() ? "no command given" : ("unknown command '" + command + "'").c_str(),
                 usage().c_str());
    return 2;
  } catch (const esoc::Interrupted& e) {
    std::fprintf(stderr, "esoc-lam %s: %s\n", command.c_str(), e.what());
    return 128 + e.signal;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "esoc-lam %s: %s (see esoc-lam --help)\n", command.c_str(), e.what());
    return 2;
  } catch (const std::bad_alloc&) {  // where no reader named what it was reading
    std::fprintf(stderr, "esoc-lam %s: error: out of memory (a capacity flag, --raw-capacity or --map-capacity, "
                 "bounds what a run holds)\n", command.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "esoc-lam %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
