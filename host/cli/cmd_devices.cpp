#include <cstdio>

#include "cli/args.hpp"
#include "opencl/cl_runtime.hpp"
#include "cli/commands.hpp"
#include "opencl/opencl_hash_backend.hpp"
#include "opencl/opencl_paper_backend.hpp"
#include "cli/params_flags.hpp"
#include "opencl/program_file.hpp"

namespace esoc::cli {

int run_devices(const std::vector<std::string>& tokens) {
  Args(tokens, {}).finish();
  const auto devices = cl_runtime::list_devices();
  if (devices.empty()) {
    std::fprintf(stderr, "no OpenCL device found (install pocl-opencl-icd for a CPU device)\n");
    return 1;
  }
  for (const auto& d : devices)
    std::printf("%s / %s (OpenCL %s)\n", d.platform_name.c_str(), d.device_name.c_str(),
                d.device.getInfo<CL_DEVICE_VERSION>().c_str());
  return 0;
}

int run_compile(const std::vector<std::string>& tokens) {
  Args args(tokens, {});
  const std::string out = args.required("out");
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
