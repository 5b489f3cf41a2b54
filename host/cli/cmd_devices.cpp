#include <cstdio>

#include "args.hpp"
#include "cl_runtime.hpp"
#include "commands.hpp"
#include "opencl_backend.hpp"
#include "params_flags.hpp"
#include "program_file.hpp"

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
  const OpenClBackend backend(params, options);
  const auto binary = backend.program_binary();
  write_program_file(out, binary);
  std::printf("%s: %zu bytes for %s\n", out.c_str(), binary.size(), backend.describe().c_str());
  return 0;
}

}  // namespace esoc::cli
