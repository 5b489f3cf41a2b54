#include <cstdio>

#include "cli/args.hpp"
#include "opencl/cl_runtime.hpp"
#include "cli/commands.hpp"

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

}  // namespace esoc::cli
