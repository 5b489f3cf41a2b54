#include "opencl/cl_device.hpp"

#include <cstring>
#include <stdexcept>

#include "opencl/cl_runtime.hpp"
#include "opencl/program_cache.hpp"
#include "opencl/program_file.hpp"

namespace esoc {
namespace {

// hash_points' run of points per work-item on a CPU device, whose loop over
// them is vectorised (kernels/hash/hash_points.cl); it divides kLocalSize.
// Other devices take a point per work-item.
constexpr cl_uint kCpuPointsPerItem = 16;

std::string build_options(const Params& p, bool onchip, bool cpu) {
  return std::string(onchip ? "-DESOC_ONCHIP=1 " : "") +
         (cpu ? "-DESOC_POINTS_PER_ITEM=" + std::to_string(kCpuPointsPerItem) + "u " : std::string()) +
         "-cl-std=CL1.2 -DESOC_INPUT_CAP=" +
         std::to_string(p.scan.input_capacity) + "u -DESOC_QUAD_CAP=" + std::to_string(p.paper.quadrant_capacity) +
         "u -DESOC_VOXEL_CAP=" + std::to_string(p.paper.voxel_capacity) + "u -DESOC_MAP_CAP=" +
         std::to_string(p.scan.map_capacity) + "u";
}

cl::Program load_binary(const cl::Context& context, const cl::Device& device, const std::string& path) {
  const cl::Program::Binaries binaries{read_program_file(path)};
  std::vector<cl_int> status;
  try {
    cl::Program program(context, {device}, binaries, &status);
    program.build({device});
    return program;
  } catch (const cl::Error& e) {
    throw cl_runtime::error(path + ": loading the program binary (built for another device or SDK version?)", e);
  }
}

}  // namespace

OpenClDevice::OpenClDevice(const OpenClOptions& options) : options_(options) {
  const auto entry = cl_runtime::choose_device(options.device);
  device_ = entry.device;
  device_name_ = entry.device_name;
  try {
    context_ = cl::Context(device_);
    const auto supported = device_.getInfo<CL_DEVICE_QUEUE_PROPERTIES>();
    cl_command_queue_properties props = CL_QUEUE_PROFILING_ENABLE;
    const bool out_of_order = !options.in_order && (supported & CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE);
    if (out_of_order) props |= CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE;
    queue_ = cl::CommandQueue(context_, device_, props);
    description_ = "opencl: " + entry.platform_name + " / " + entry.device_name +
                   (out_of_order ? " (out-of-order queue" : " (in-order queue") +
                   (options.buffers == BufferMode::ZeroCopy ? ", zero-copy buffers" : "") +
                   (options.onchip ? ", on-chip variant)" : ")");
  } catch (const cl::Error& e) {
    throw cl_runtime::error("setting up " + entry.device_name, e);
  }
  if (!options.binary.empty()) description_ += ", program " + options.binary;
}

cl::Program OpenClDevice::program(const char* source, const Params& params, bool paper_capacities) {
  program_source_ = options_.binary.empty() ? "the embedded program" : options_.binary;
  const cl::Program program = options_.binary.empty() ? build_or_load_cached(source, params)
                                                       : load_binary(context_, device_, options_.binary);
  cl_uint caps[5] = {0, 0, 0, 0, 0};
  try {
    cl::Kernel info(program, "build_info");
    cl::Buffer out(context_, CL_MEM_WRITE_ONLY, sizeof(caps));
    info.setArg(0, out);
    cl::Event done;
    queue_.enqueueNDRangeKernel(info, cl::NullRange, cl::NDRange(1), cl::NDRange(1), nullptr, &done);
    const std::vector<cl::Event> deps{done};  // the queue may be out of order
    queue_.enqueueReadBuffer(out, CL_TRUE, 0, sizeof(caps), caps, &deps);
  } catch (const cl::Error& e) {
    throw cl_runtime::error(program_source_ + ": reading the program's build info", e);
  }
  const struct {
    const char *define, *flag;
    cl_uint wanted;
    bool paper_only;
  } expected[4] = {{"ESOC_INPUT_CAP", "--input-capacity", params.scan.input_capacity, false},
                   {"ESOC_QUAD_CAP", "--quadrant-capacity", params.paper.quadrant_capacity, true},
                   {"ESOC_VOXEL_CAP", "--voxel-capacity", params.paper.voxel_capacity, true},
                   {"ESOC_MAP_CAP", "--map-capacity", params.scan.map_capacity, false}};
  for (int k = 0; k < 4; ++k)
    if ((paper_capacities || !expected[k].paper_only) && caps[k] != expected[k].wanted)
      throw std::runtime_error(program_source_ + " was built with " + expected[k].define + "=" +
                               std::to_string(caps[k]) + " but " + expected[k].flag + " is " +
                               std::to_string(expected[k].wanted) + "; rebuild it or pass " + expected[k].flag + " " +
                               std::to_string(caps[k]));
  if (caps[4] == 0 || kLocalSize % caps[4] != 0)
    throw std::runtime_error(program_source_ + " was built with ESOC_POINTS_PER_ITEM=" + std::to_string(caps[4]) +
                             "; it must divide the work-group size " + std::to_string(kLocalSize));
  points_per_item_ = caps[4];
  return program;
}

cl::Program OpenClDevice::build_or_load_cached(const char* source, const Params& params) {
  const std::string options = build_options(params, options_.onchip, is_cpu());
  const ProgramCache cache(device_, source, options);
  cl::Program program = cache.load(context_, device_);
  if (program()) return program;
  program = cl_runtime::build_program(context_, device_, source, options);
  cache.store(program);
  return program;
}

cl::Kernel OpenClDevice::kernel(const cl::Program& program, const char* name) {
  try {
    return cl::Kernel(program, name);
  } catch (const cl::Error& e) {
    throw cl_runtime::error(program_source_ + ": kernel " + name, e);
  }
}

cl::Buffer OpenClDevice::buffer(std::size_t bytes, bool host_visible) {
  const cl_mem_flags shared = host_visible && options_.buffers == BufferMode::ZeroCopy ? CL_MEM_ALLOC_HOST_PTR : 0;
  try {
    return cl::Buffer(context_, CL_MEM_READ_WRITE | shared, bytes);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("allocating " + std::to_string(bytes) + " bytes on " + device_name_, e);
  }
}

cl::Buffer OpenClDevice::buffer_over(void* host, std::size_t bytes) {
  try {
    return cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_USE_HOST_PTR, bytes, host);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("making a buffer of " + std::to_string(bytes) + " bytes over host memory on " + device_name_,
                            e);
  }
}

cl::Buffer OpenClDevice::counters() {
  cl::Buffer block = buffer(sizeof(cl_uint) * ESOC_C_COUNT, true);
  const Counters zero{};
  try {
    upload(block, sizeof(zero), zero.data(), {}, nullptr);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("clearing the counters", e);
  }
  return block;
}

void OpenClDevice::upload(const cl::Buffer& buffer, std::size_t bytes, const void* data,
                          const std::vector<cl::Event>& deps, cl::Event* done) {
  if (options_.buffers == BufferMode::Device) {
    // Without an event to wait on, the caller's data may go at once: block.
    queue_.enqueueWriteBuffer(buffer, done ? CL_FALSE : CL_TRUE, 0, bytes, data, &deps, done);
    return;
  }
  // Zero copy: the host writes into the buffer's own memory between map and unmap.
  void* p = queue_.enqueueMapBuffer(buffer, CL_TRUE, CL_MAP_WRITE_INVALIDATE_REGION, 0, bytes, &deps);
  std::memcpy(p, data, bytes);
  queue_.enqueueUnmapMemObject(buffer, p, nullptr, done);
}

void OpenClDevice::download(const cl::Buffer& buffer, std::size_t bytes, void* data,
                            const std::vector<cl::Event>& deps) {
  if (options_.buffers == BufferMode::Device) {
    queue_.enqueueReadBuffer(buffer, CL_TRUE, 0, bytes, data, &deps);
    return;
  }
  void* p = queue_.enqueueMapBuffer(buffer, CL_TRUE, CL_MAP_READ, 0, bytes, &deps);
  std::memcpy(data, p, bytes);
  cl::Event unmapped;
  queue_.enqueueUnmapMemObject(buffer, p, nullptr, &unmapped);
  unmapped.wait();
}

cl::Event OpenClDevice::upload_scan(const cl::Buffer& raw, const float* xyz, std::uint32_t n,
                                    const std::vector<cl::Event>& deps) {
  cl::Event written;
  try {
    if (n > 0) upload(raw, sizeof(float) * 3 * n, xyz, deps, &written);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("uploading a scan of " + std::to_string(n) + " points", e);
  }
  return written;
}

cl::Event OpenClDevice::task(cl::Kernel& kernel, Stage stage, const std::vector<cl::Event>& deps) {
  return ndrange(kernel, stage, 1, 1, deps);
}

cl::Event OpenClDevice::ndrange(cl::Kernel& kernel, Stage stage, std::size_t global, std::size_t local,
                                const std::vector<cl::Event>& deps) {
  cl::Event done;
  try {
    queue_.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(local), &deps, &done);
  } catch (const cl::Error& e) {
    throw cl_runtime::error(std::string("launching a ") + stage_name(stage) + " kernel", e);
  }
  launched_.emplace_back(stage, done);
  return done;
}

Counters OpenClDevice::finish(const cl::Buffer& counters, StageTimes* times) {
  Counters c{};
  try {
    cl::Event all;
    queue_.enqueueBarrierWithWaitList(nullptr, &all);
    download(counters, sizeof(c), c.data(), {all});
    if (times) {
      times->fill(-1.0);
      for (auto& [stage, ev] : launched_) {
        const auto start = ev.getProfilingInfo<CL_PROFILING_COMMAND_START>();
        const auto end = ev.getProfilingInfo<CL_PROFILING_COMMAND_END>();
        double& t = (*times)[static_cast<int>(stage)];
        t = (t < 0 ? 0 : t) + static_cast<double>(end - start) * 1e-6;
      }
    }
  } catch (const cl::Error& e) {
    throw cl_runtime::error("waiting for the pipeline", e);
  }
  launched_.clear();
  return c;
}

bool OpenClDevice::is_cpu() const {
  try {
    return (device_.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the device type", e);
  }
}

std::vector<std::size_t> ndrange_sizes(std::size_t capacity) {
  std::vector<std::size_t> sizes{kMinGlobal};
  while (sizes.back() < capacity) sizes.push_back(2 * sizes.back());
  return sizes;
}

std::size_t ndrange_size(std::size_t n, std::size_t capacity) {
  if (n > capacity) throw std::logic_error("a launch over more work-items than the capacity");
  std::size_t size = kMinGlobal;
  while (size < n) size *= 2;
  return size;
}

void set_rigid_args(cl::Kernel& kernel, cl_uint first, const esoc_rigid& m) {
  kernel.setArg(first, cl_float4{{m.r00, m.r01, m.r02, m.tx}});
  kernel.setArg(first + 1, cl_float4{{m.r10, m.r11, m.r12, m.ty}});
  kernel.setArg(first + 2, cl_float4{{m.r20, m.r21, m.r22, m.tz}});
}

std::vector<unsigned char> program_binary(const cl::Program& program) {
  try {
    const auto binaries = program.getInfo<CL_PROGRAM_BINARIES>();
    if (binaries.empty() || binaries.front().empty()) throw std::runtime_error("the device returned no program binary");
    return binaries.front();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the program binary", e);
  }
}

}  // namespace esoc
