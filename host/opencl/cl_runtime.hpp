// Platform and device discovery, program builds, and readable errors.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "opencl/cl.hpp"

namespace esoc::cl_runtime {

// "CL_OUT_OF_RESOURCES" for -5, and so on.
const char* error_name(cl_int code);

// An OpenCL failure as "what: CL_NAME (code)".
std::runtime_error error(const std::string& what, const cl::Error& e);

struct DeviceEntry {
  cl::Platform platform;
  cl::Device device;
  std::string platform_name, device_name;
};

std::vector<DeviceEntry> list_devices();

// The first device whose platform or device name contains `match`
// (case-insensitive); the first device of all when `match` is empty.
// Throws naming what was asked for and what exists.
DeviceEntry choose_device(const std::string& match);

// The events among these that exist (a dependency list; empty handles are
// stages that did not run).
std::vector<cl::Event> present(std::initializer_list<const cl::Event*> events);

// Builds `source` for `device`; on failure the message carries the build log.
cl::Program build_program(const cl::Context& context, const cl::Device& device, const std::string& source,
                          const std::string& options);

}  // namespace esoc::cl_runtime
