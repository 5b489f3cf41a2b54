// One OpenCL device as both engines' backends use it: a context, one
// profiled command queue (out of order where the device allows), programs
// built from the embedded source (or taken from the program cache) or loaded
// from a binary, buffers in device or zero-copy memory, launches with their
// events, and the wait at the end of a scan that reads the counters and the
// stages' device times.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/backend.hpp"
#include "opencl/cl.hpp"
#include "common/esoc_point.h"

namespace esoc {

enum class BufferMode {
  Device,    // buffers in device memory; explicit writes and reads
  ZeroCopy,  // host-visible buffers (CL_MEM_ALLOC_HOST_PTR), mapped and unmapped:
             // no copy on the SoC, where the FPGA and the ARM share DDR
};

struct OpenClOptions {
  std::string device;     // platform or device name to match; empty: first
  bool in_order = false;  // force an in-order queue
  std::string binary;     // a precompiled program (.aocx); empty: build the embedded source
  BufferMode buffers = BufferMode::Device;
  bool onchip = false;    // build the FPGA variant (-DESOC_ONCHIP=1) for this device
};

class OpenClDevice {
 public:
  explicit OpenClDevice(const OpenClOptions& options);

  // The embedded `source` built with the capacities of `params`, or the
  // binary of the options; its build_info must report those capacities
  // (only the input and map capacities for the hash program).
  cl::Program program(const char* source, const Params& params, bool paper_capacities);
  cl::Kernel kernel(const cl::Program& program, const char* name);

  // A buffer; `host_visible` ones are CL_MEM_ALLOC_HOST_PTR in zero-copy mode.
  cl::Buffer buffer(std::size_t bytes, bool host_visible = false);
  // A buffer whose memory is `host` (CL_MEM_USE_HOST_PTR), which must outlive
  // it and be reached only by mapping the buffer while it lives.
  cl::Buffer buffer_over(void* host, std::size_t bytes);
  // The counter block (esoc_counters.h), host-visible and zeroed.
  cl::Buffer counters();
  // Host to buffer; non-blocking only when `done` is given to wait on.
  void upload(const cl::Buffer& buffer, std::size_t bytes, const void* data, const std::vector<cl::Event>& deps,
              cl::Event* done);
  void download(const cl::Buffer& buffer, std::size_t bytes, void* data, const std::vector<cl::Event>& deps = {});
  // A raw scan of n points into `raw`, non-blocking (finish() waits for it
  // before `xyz` may go); an empty event for an empty scan.
  cl::Event upload_scan(const cl::Buffer& raw, const float* xyz, std::uint32_t n, const std::vector<cl::Event>& deps);

  // A single work-item launch (the kernels are written as tasks).
  cl::Event task(cl::Kernel& kernel, Stage stage, const std::vector<cl::Event>& deps);
  // A data-parallel launch of `global` work-items in groups of `local`.
  cl::Event ndrange(cl::Kernel& kernel, Stage stage, std::size_t global, std::size_t local,
                    const std::vector<cl::Event>& deps);

  // Waits for every command so far (one wait: the read follows a barrier),
  // reads `counters` and, if asked, the launched stages' device times.
  Counters finish(const cl::Buffer& counters, StageTimes* times);

  cl::CommandQueue& queue() { return queue_; }
  const std::string& description() const { return description_; }
  const std::string& device_name() const { return device_name_; }
  // The raw points a hash_points work-item decides, as the last program()
  // was built (ESOC_POINTS_PER_ITEM).
  std::uint32_t points_per_item() const { return points_per_item_; }
  const std::string& program_source_name() const { return program_source_; }

 private:
  // From the program cache (program_cache.hpp) when it holds this build.
  cl::Program build_or_load_cached(const char* source, const Params& params);
  bool is_cpu() const;  // CL_DEVICE_TYPE_CPU (PoCL), not an FPGA or GPU

  OpenClOptions options_;
  std::string description_, device_name_, program_source_;
  cl::Context context_;
  cl::Device device_;
  cl::CommandQueue queue_;
  std::vector<std::pair<Stage, cl::Event>> launched_;
  std::uint32_t points_per_item_ = 1;
};

// Data-parallel launches use one work-group size and a few global sizes
// (powers of two from kMinGlobal to the capacity, rounded up): PoCL compiles
// a kernel again for every new launch geometry, so a scan of a new size must
// not make one. Warm-up launches every size in ndrange_sizes().
constexpr std::size_t kLocalSize = 64;
constexpr std::size_t kMinGlobal = 4096;
std::vector<std::size_t> ndrange_sizes(std::size_t capacity);
// The global size a launch over n work-items uses (n <= capacity).
std::size_t ndrange_size(std::size_t n, std::size_t capacity);

// Sets arguments first..first+2 to the rows of [R | t] (esoc_rigid_from_rows).
void set_rigid_args(cl::Kernel& kernel, cl_uint first, const esoc_rigid& m);

// The program as the device built it (clGetProgramInfo), for --binary.
std::vector<unsigned char> program_binary(const cl::Program& program);

}  // namespace esoc
