#include "opencl/program_cache.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "opencl/cl_device.hpp"
#include "opencl/program_file.hpp"

namespace esoc {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

std::string ProgramCache::directory() {
  const std::string set = env("ESOC_PROGRAM_CACHE");
  if (set == "off") return "";
  if (!set.empty()) return set;
  if (!env("XDG_CACHE_HOME").empty()) return env("XDG_CACHE_HOME") + "/esoc-lam";
  if (!env("HOME").empty()) return env("HOME") + "/.cache/esoc-lam";
  return "";
}

ProgramCache::ProgramCache(const cl::Device& device, const std::string& source, const std::string& options) {
  const std::string dir = directory();
  if (dir.empty()) return;
  const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
  const std::string key = source + '\0' + options + '\0' + platform.getInfo<CL_PLATFORM_NAME>() + '\0' +
                          platform.getInfo<CL_PLATFORM_VERSION>() + '\0' + device.getInfo<CL_DEVICE_NAME>() + '\0' +
                          device.getInfo<CL_DEVICE_VERSION>() + '\0' + device.getInfo<CL_DRIVER_VERSION>();
  char name[32];
  std::snprintf(name, sizeof(name), "%016llx.bin",
                static_cast<unsigned long long>(fnv1a(reinterpret_cast<const unsigned char*>(key.data()), key.size())));
  path_ = (std::filesystem::path(dir) / name).string();
}

cl::Program ProgramCache::load(const cl::Context& context, const cl::Device& device) const {
  std::error_code ec;
  if (path_.empty() || !std::filesystem::is_regular_file(path_, ec)) return {};
  try {
    const cl::Program::Binaries binaries{read_program_file(path_)};
    cl::Program program(context, {device}, binaries);
    program.build({device});
    return program;
  } catch (const std::exception&) {  // cl::Error too: truncated, corrupt or from another build
    return {};
  }
}

void ProgramCache::store(const cl::Program& program) const {
  if (path_.empty()) return;
  try {
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
    write_program_file(path_, program_binary(program));
  } catch (const std::exception&) {
  }
}

}  // namespace esoc
