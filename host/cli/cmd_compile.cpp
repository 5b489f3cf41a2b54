#include <cstdio>

#include "app/outputs.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/params_flags.hpp"
#include "opencl/opencl_hash_backend.hpp"
#include "opencl/opencl_paper_backend.hpp"
#include "opencl/program_file.hpp"

namespace esoc::cli {

int run_compile(const std::vector<std::string>& tokens) {
  Args args(tokens, {});
  const std::string out = app::output_path("out", args.required("out"));
  OpenClOptions options;
  options.device = args.text("device", "");
  const Params params = read_params(args);
  args.finish();
  // The chosen engine's program (--engine): each engine has its own.
  std::vector<unsigned char> binary;
  std::string device;
  if (params.engine == Engine::Hash) {
    const OpenClHashBackend backend(params, options);
    binary = backend.binary(), device = backend.describe();
  } else {
    const OpenClPaperBackend backend(params, options);
    binary = backend.binary(), device = backend.describe();
  }
  write_program_file(out, binary);
  std::printf("%s: %zu bytes of the %s engine's program for %s\n", out.c_str(), binary.size(),
              params.engine == Engine::Hash ? "hash" : "paper", device.c_str());
  return 0;
}

}  // namespace esoc::cli
