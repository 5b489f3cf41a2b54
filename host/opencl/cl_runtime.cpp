#include "opencl/cl_runtime.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace esoc::cl_runtime {

const char* error_name(cl_int code) {
  switch (code) {
#define ESOC_CL_ERROR(name) \
  case name:                \
    return #name;
    ESOC_CL_ERROR(CL_SUCCESS)
    ESOC_CL_ERROR(CL_DEVICE_NOT_FOUND)
    ESOC_CL_ERROR(CL_DEVICE_NOT_AVAILABLE)
    ESOC_CL_ERROR(CL_COMPILER_NOT_AVAILABLE)
    ESOC_CL_ERROR(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    ESOC_CL_ERROR(CL_OUT_OF_RESOURCES)
    ESOC_CL_ERROR(CL_OUT_OF_HOST_MEMORY)
    ESOC_CL_ERROR(CL_PROFILING_INFO_NOT_AVAILABLE)
    ESOC_CL_ERROR(CL_MEM_COPY_OVERLAP)
    ESOC_CL_ERROR(CL_IMAGE_FORMAT_MISMATCH)
    ESOC_CL_ERROR(CL_IMAGE_FORMAT_NOT_SUPPORTED)
    ESOC_CL_ERROR(CL_BUILD_PROGRAM_FAILURE)
    ESOC_CL_ERROR(CL_MAP_FAILURE)
    ESOC_CL_ERROR(CL_MISALIGNED_SUB_BUFFER_OFFSET)
    ESOC_CL_ERROR(CL_EXEC_STATUS_ERROR_FOR_EVENTS_IN_WAIT_LIST)
    ESOC_CL_ERROR(CL_COMPILE_PROGRAM_FAILURE)
    ESOC_CL_ERROR(CL_LINKER_NOT_AVAILABLE)
    ESOC_CL_ERROR(CL_LINK_PROGRAM_FAILURE)
    ESOC_CL_ERROR(CL_DEVICE_PARTITION_FAILED)
    ESOC_CL_ERROR(CL_KERNEL_ARG_INFO_NOT_AVAILABLE)
    ESOC_CL_ERROR(CL_INVALID_VALUE)
    ESOC_CL_ERROR(CL_INVALID_DEVICE_TYPE)
    ESOC_CL_ERROR(CL_INVALID_PLATFORM)
    ESOC_CL_ERROR(CL_INVALID_DEVICE)
    ESOC_CL_ERROR(CL_INVALID_CONTEXT)
    ESOC_CL_ERROR(CL_INVALID_QUEUE_PROPERTIES)
    ESOC_CL_ERROR(CL_INVALID_COMMAND_QUEUE)
    ESOC_CL_ERROR(CL_INVALID_HOST_PTR)
    ESOC_CL_ERROR(CL_INVALID_MEM_OBJECT)
    ESOC_CL_ERROR(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR)
    ESOC_CL_ERROR(CL_INVALID_IMAGE_SIZE)
    ESOC_CL_ERROR(CL_INVALID_SAMPLER)
    ESOC_CL_ERROR(CL_INVALID_BINARY)
    ESOC_CL_ERROR(CL_INVALID_BUILD_OPTIONS)
    ESOC_CL_ERROR(CL_INVALID_PROGRAM)
    ESOC_CL_ERROR(CL_INVALID_PROGRAM_EXECUTABLE)
    ESOC_CL_ERROR(CL_INVALID_KERNEL_NAME)
    ESOC_CL_ERROR(CL_INVALID_KERNEL_DEFINITION)
    ESOC_CL_ERROR(CL_INVALID_KERNEL)
    ESOC_CL_ERROR(CL_INVALID_ARG_INDEX)
    ESOC_CL_ERROR(CL_INVALID_ARG_VALUE)
    ESOC_CL_ERROR(CL_INVALID_ARG_SIZE)
    ESOC_CL_ERROR(CL_INVALID_KERNEL_ARGS)
    ESOC_CL_ERROR(CL_INVALID_WORK_DIMENSION)
    ESOC_CL_ERROR(CL_INVALID_WORK_GROUP_SIZE)
    ESOC_CL_ERROR(CL_INVALID_WORK_ITEM_SIZE)
    ESOC_CL_ERROR(CL_INVALID_GLOBAL_OFFSET)
    ESOC_CL_ERROR(CL_INVALID_EVENT_WAIT_LIST)
    ESOC_CL_ERROR(CL_INVALID_EVENT)
    ESOC_CL_ERROR(CL_INVALID_OPERATION)
    ESOC_CL_ERROR(CL_INVALID_GL_OBJECT)
    ESOC_CL_ERROR(CL_INVALID_BUFFER_SIZE)
    ESOC_CL_ERROR(CL_INVALID_MIP_LEVEL)
    ESOC_CL_ERROR(CL_INVALID_GLOBAL_WORK_SIZE)
    ESOC_CL_ERROR(CL_INVALID_PROPERTY)
    ESOC_CL_ERROR(CL_INVALID_IMAGE_DESCRIPTOR)
    ESOC_CL_ERROR(CL_INVALID_COMPILER_OPTIONS)
    ESOC_CL_ERROR(CL_INVALID_LINKER_OPTIONS)
    ESOC_CL_ERROR(CL_INVALID_DEVICE_PARTITION_COUNT)
#undef ESOC_CL_ERROR
    case -1001: return "CL_PLATFORM_NOT_FOUND_KHR (no OpenCL platform: is an ICD such as pocl-opencl-icd installed?)";
    default: return "unknown OpenCL error";
  }
}

std::runtime_error error(const std::string& what, const cl::Error& e) {
  return std::runtime_error(what + ": " + e.what() + " failed with " + error_name(e.err()) + " (" +
                            std::to_string(e.err()) + ")");
}

namespace {

// PoCL keeps compiled kernels in $POCL_CACHE_DIR, else $XDG_CACHE_HOME/pocl
// or $HOME/.cache/pocl, and reports no device at all when it cannot write
// there (a service account's read-only home). Where that folder cannot be
// made, the cache goes to a folder of this user's in $TMPDIR, said on stderr.
void ensure_pocl_cache() {
  static bool done = false;
  if (done || std::getenv("POCL_CACHE_DIR")) return;
  done = true;
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (!xdg && !home) return;
  const std::filesystem::path cache = xdg ? std::filesystem::path(xdg) / "pocl" : std::filesystem::path(home) / ".cache/pocl";
  std::error_code ec;  // made as PoCL would make it: whether it can be is the test (root passes access())
  std::filesystem::create_directories(cache, ec);
  if (!ec && ::access(cache.c_str(), W_OK | X_OK) == 0) return;
  const char* tmp = std::getenv("TMPDIR");
  const std::string own = std::string(tmp ? tmp : "/tmp") + "/esoc-lam-pocl-" + std::to_string(::getuid());
  struct stat st {};
  if (::mkdir(own.c_str(), 0700) != 0 && errno != EEXIST) return;
  if (::lstat(own.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid()) return;  // not ours
  ::setenv("POCL_CACHE_DIR", own.c_str(), 0);
  std::fprintf(stderr, "esoc-lam: warning: %s cannot be written; PoCL's kernel cache is in %s (set POCL_CACHE_DIR "
               "to choose)\n", cache.c_str(), own.c_str());
}

}  // namespace

std::vector<DeviceEntry> list_devices() {
  ensure_pocl_cache();
  std::vector<DeviceEntry> out;
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error& e) {
    if (e.err() == -1001) return out;  // no ICD installed: no devices
    throw error("listing OpenCL platforms", e);
  }
  for (const auto& p : platforms) {
    std::vector<cl::Device> devices;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;  // a platform without devices
    }
    for (const auto& d : devices)
      out.push_back({p, d, p.getInfo<CL_PLATFORM_NAME>(), d.getInfo<CL_DEVICE_NAME>()});
  }
  return out;
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

DeviceEntry choose_device(const std::string& match) {
  const auto devices = list_devices();
  const std::string m = lower(match);
  for (const auto& d : devices)
    if (m.empty() || lower(d.platform_name).find(m) != std::string::npos ||
        lower(d.device_name).find(m) != std::string::npos)
      return d;
  std::string msg = match.empty() ? "no OpenCL device found" : "no OpenCL device matches --device '" + match + "'";
  if (devices.empty()) msg += " (no platform reports a device; install pocl-opencl-icd for a CPU device)";
  else {
    msg += "; devices present:";
    for (const auto& d : devices) msg += "\n  " + d.platform_name + " / " + d.device_name;
  }
  throw std::runtime_error(msg);
}

std::vector<cl::Event> present(std::initializer_list<const cl::Event*> events) {
  std::vector<cl::Event> out;
  for (const cl::Event* e : events)
    if ((*e)()) out.push_back(*e);
  return out;
}

cl::Program build_program(const cl::Context& context, const cl::Device& device, const std::string& source,
                          const std::string& options) {
  cl::Program program(context, source);
  try {
    program.build({device}, options.c_str());
  } catch (const cl::Error& e) {
    std::string log;
    try {
      log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    } catch (const cl::Error&) {
      log = "(no build log)";
    }
    throw std::runtime_error(std::string("building the OpenCL program failed with ") + error_name(e.err()) +
                             " (options: " + options + "); build log:\n" + log);
  }
  return program;
}

}  // namespace esoc::cl_runtime
