#include "opencl_backend.hpp"

#include <cstring>
#include <stdexcept>

#include "cl_runtime.hpp"
#include "program_file.hpp"

extern const char esoc_lam_cl_source[];

namespace esoc {
namespace {

std::string build_options(const Params& p, bool onchip) {
  return std::string(onchip ? "-DESOC_ONCHIP=1 " : "") + "-cl-std=CL1.2 -DESOC_INPUT_CAP=" + std::to_string(p.input_capacity) +
         "u -DESOC_QUAD_CAP=" + std::to_string(p.quadrant_capacity) +
         "u -DESOC_VOXEL_CAP=" + std::to_string(p.voxel_capacity) +
         "u -DESOC_MAP_CAP=" + std::to_string(p.map_capacity) + "u";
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

OpenClBackend::OpenClBackend(const Params& params, const OpenClOptions& options)
    : params_(params), buffers_(options.buffers) {
  params_.validate();
  const auto entry = cl_runtime::choose_device(options.device);
  device_ = entry.device;
  try {
    context_ = cl::Context(device_);
    const auto supported = device_.getInfo<CL_DEVICE_QUEUE_PROPERTIES>();
    cl_command_queue_properties props = CL_QUEUE_PROFILING_ENABLE;
    const bool out_of_order = !options.in_order && (supported & CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE);
    if (out_of_order) props |= CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE;
    queue_ = cl::CommandQueue(context_, device_, props);
    description_ = "opencl: " + entry.platform_name + " / " + entry.device_name +
                   (out_of_order ? " (out-of-order queue" : " (in-order queue") +
                   (buffers_ == BufferMode::ZeroCopy ? ", zero-copy buffers" : "") +
                   (options.onchip ? ", on-chip variant)" : ")");
  } catch (const cl::Error& e) {
    throw cl_runtime::error("setting up " + entry.device_name, e);
  }
  if (options.binary.empty()) {
    program_ = cl_runtime::build_program(context_, device_, esoc_lam_cl_source, build_options(params_, options.onchip));
  } else {
    program_ = load_binary(context_, device_, options.binary);
    description_ += ", program " + options.binary;
  }
  check_build_info(options.binary.empty() ? "the embedded program" : options.binary);
  try {
    scope_ = cl::Kernel(program_, "scope_limit");
    scatter_ = cl::Kernel(program_, "quadrant_scatter");
    voxel_ = cl::Kernel(program_, "voxel_filter");
    init_ = cl::Kernel(program_, "map_init");
    transform_ = cl::Kernel(program_, "map_transform");
    rigid_ = cl::Kernel(program_, "map_transform_rigid");
    update_ = cl::Kernel(program_, "map_update");
    const auto f = sizeof(float), i = sizeof(cl_int);
    // The buffers the host touches (scan in, map and counters out) are
    // host-visible in zero-copy mode; the stage-to-stage ones stay on the device.
    const cl_mem_flags shared = buffers_ == BufferMode::ZeroCopy ? CL_MEM_ALLOC_HOST_PTR : 0;
    raw_ = cl::Buffer(context_, CL_MEM_READ_ONLY | shared, f * 3 * params_.raw_capacity);
    kept_ = cl::Buffer(context_, CL_MEM_READ_WRITE, f * 3 * params_.input_capacity);
    quadrants_ = cl::Buffer(context_, CL_MEM_READ_WRITE, i * 12 * params_.quadrant_capacity);
    voxels_ = cl::Buffer(context_, CL_MEM_READ_WRITE, i * 12 * params_.voxel_capacity);
    map_ = cl::Buffer(context_, CL_MEM_READ_WRITE | shared, f * 3 * params_.map_capacity);
    counters_ = cl::Buffer(context_, CL_MEM_READ_WRITE | shared, sizeof(cl_uint) * ESOC_C_COUNT);
    const Counters zero{};
    upload(counters_, sizeof(zero), zero.data(), {}, nullptr);

    // Arguments that never change are set once.
    scope_.setArg(0, raw_);
    scope_.setArg(2, params_.max_range_sq());
    scope_.setArg(3, kept_);
    scope_.setArg(4, counters_);
    scatter_.setArg(0, kept_);
    scatter_.setArg(1, params_.scale_f());
    scatter_.setArg(2, static_cast<cl_int>(params_.floor_fixed()));
    scatter_.setArg(3, quadrants_);
    scatter_.setArg(4, counters_);
    voxel_.setArg(0, quadrants_);
    voxel_.setArg(2, static_cast<cl_int>(params_.neighbour_fixed()));
    voxel_.setArg(3, voxels_);
    voxel_.setArg(4, counters_);
    init_.setArg(0, voxels_);
    init_.setArg(1, params_.inv_scale());
    init_.setArg(2, map_);
    init_.setArg(3, counters_);
    transform_.setArg(0, map_);
    transform_.setArg(5, counters_);
    rigid_.setArg(0, map_);
    rigid_.setArg(4, counters_);
    update_.setArg(0, voxels_);
    update_.setArg(1, params_.inv_scale());
    update_.setArg(2, params_.match_tolerance());
    update_.setArg(3, map_);
    update_.setArg(4, counters_);
    if (params_.engine == Engine::Hash) setup_hash_engine();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("allocating buffers and kernels on " + entry.device_name, e);
  }
  // Run every stage once on an empty scan: PoCL compiles a kernel for the
  // device at its first launch (hundreds of ms), which belongs to start-up,
  // not to the first scan's latency. The map is left empty.
  scope_limit(nullptr, 0);
  quadrant_scatter();
  voxel_filter();
  map_init();
  map_transform({0.0f, 0.0f, 0.0f, 1.0f});
  map_transform_rigid({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
  map_update();
  if (params_.engine == Engine::Hash) {
    hash_scan(nullptr, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
    hash_merge();
  }
  finish(nullptr);
}

void OpenClBackend::check_build_info(const std::string& source) {
  cl_uint caps[4] = {0, 0, 0, 0};
  try {
    cl::Kernel info(program_, "build_info");
    cl::Buffer out(context_, CL_MEM_WRITE_ONLY, sizeof(caps));
    info.setArg(0, out);
    cl::Event done;
    queue_.enqueueNDRangeKernel(info, cl::NullRange, cl::NDRange(1), cl::NDRange(1), nullptr, &done);
    const std::vector<cl::Event> deps{done};  // the queue may be out of order
    queue_.enqueueReadBuffer(out, CL_TRUE, 0, sizeof(caps), caps, &deps);
  } catch (const cl::Error& e) {
    throw cl_runtime::error(source + ": reading the program's build info", e);
  }
  const struct {
    const char *define, *flag;
    cl_uint wanted;
  } expected[4] = {{"ESOC_INPUT_CAP", "--input-capacity", params_.input_capacity},
                   {"ESOC_QUAD_CAP", "--quadrant-capacity", params_.quadrant_capacity},
                   {"ESOC_VOXEL_CAP", "--voxel-capacity", params_.voxel_capacity},
                   {"ESOC_MAP_CAP", "--map-capacity", params_.map_capacity}};
  for (int k = 0; k < 4; ++k)
    if (caps[k] != expected[k].wanted)
      throw std::runtime_error(source + " was built with " + expected[k].define + "=" + std::to_string(caps[k]) +
                               " but " + expected[k].flag + " is " + std::to_string(expected[k].wanted) +
                               "; rebuild it or pass " + expected[k].flag + " " + std::to_string(caps[k]));
}

void OpenClBackend::upload(const cl::Buffer& buffer, std::size_t bytes, const void* data,
                           const std::vector<cl::Event>& deps, cl::Event* done) {
  if (buffers_ == BufferMode::Device) {
    // Without an event to wait on, the caller's data may go at once: block.
    queue_.enqueueWriteBuffer(buffer, done ? CL_FALSE : CL_TRUE, 0, bytes, data, &deps, done);
    return;
  }
  // Zero copy: the host writes into the buffer's own memory between map and unmap.
  void* p = queue_.enqueueMapBuffer(buffer, CL_TRUE, CL_MAP_WRITE_INVALIDATE_REGION, 0, bytes, &deps);
  std::memcpy(p, data, bytes);
  queue_.enqueueUnmapMemObject(buffer, p, nullptr, done);
}

void OpenClBackend::download(const cl::Buffer& buffer, std::size_t bytes, void* data,
                             const std::vector<cl::Event>& deps) {
  if (buffers_ == BufferMode::Device) {
    queue_.enqueueReadBuffer(buffer, CL_TRUE, 0, bytes, data, &deps);
    return;
  }
  void* p = queue_.enqueueMapBuffer(buffer, CL_TRUE, CL_MAP_READ, 0, bytes, &deps);
  std::memcpy(data, p, bytes);
  cl::Event unmapped;
  queue_.enqueueUnmapMemObject(buffer, p, nullptr, &unmapped);
  unmapped.wait();
}

std::vector<unsigned char> OpenClBackend::program_binary() const {
  try {
    const auto binaries = program_.getInfo<CL_PROGRAM_BINARIES>();
    if (binaries.empty() || binaries.front().empty()) throw std::runtime_error("the device returned no program binary");
    return binaries.front();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the program binary", e);
  }
}

void OpenClBackend::set_rigid_args(cl::Kernel& kernel, cl_uint first, const esoc_rigid& m) {
  kernel.setArg(first, cl_float4{{m.r00, m.r01, m.r02, m.tx}});
  kernel.setArg(first + 1, cl_float4{{m.r10, m.r11, m.r12, m.ty}});
  kernel.setArg(first + 2, cl_float4{{m.r20, m.r21, m.r22, m.tz}});
}

cl::Event OpenClBackend::launch(cl::Kernel& kernel, Stage stage, const std::vector<cl::Event>& deps) {
  cl::Event done;
  try {
    // A single work-item launch: the kernels are written as tasks.
    queue_.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(1), cl::NDRange(1), &deps, &done);
  } catch (const cl::Error& e) {
    throw cl_runtime::error(std::string("launching ") + stage_name(stage), e);
  }
  launched_.emplace_back(stage, done);
  return done;
}

cl::Event OpenClBackend::upload_scan(const float* xyz, std::uint32_t n) {
  require_raw_fits(params_, n);
  cl::Event written;
  try {
    // Non-blocking: finish() waits for it before `xyz` may go.
    if (n > 0) upload(raw_, sizeof(float) * 3 * n, xyz, cl_runtime::present({&scan_done_}), &written);
  } catch (const cl::Error& e) {
    throw cl_runtime::error("uploading a scan of " + std::to_string(n) + " points", e);
  }
  return written;
}

void OpenClBackend::scope_limit(const float* xyz, std::uint32_t n) {
  const cl::Event written = upload_scan(xyz, n);
  scope_.setArg(1, static_cast<cl_uint>(n));
  scan_done_ = launch(scope_, Stage::ScopeLimit, cl_runtime::present({&written, &scan_done_}));
}

void OpenClBackend::quadrant_scatter() {
  scan_done_ = launch(scatter_, Stage::QuadrantScatter, cl_runtime::present({&scan_done_}));
}

void OpenClBackend::voxel_filter() {
  const auto deps = cl_runtime::present({&scan_done_});
  voxels_done_.clear();
  for (cl_uint q = 0; q < 4; ++q) {
    voxel_.setArg(1, q);  // captured at enqueue time
    voxels_done_.push_back(launch(voxel_, static_cast<Stage>(static_cast<int>(Stage::VoxelQ1) + q), deps));
  }
}

void OpenClBackend::map_init() {
  auto deps = voxels_done_;
  if (map_done_()) deps.push_back(map_done_);
  map_done_ = scan_done_ = launch(init_, Stage::MapInit, deps);
}

void OpenClBackend::map_transform(const esoc_motion& m) {
  transform_.setArg(1, m.diff_x);
  transform_.setArg(2, m.diff_y);
  transform_.setArg(3, m.sin_theta);
  transform_.setArg(4, m.cos_theta);
  map_done_ = launch(transform_, Stage::MapTransform, cl_runtime::present({&map_done_}));
}

void OpenClBackend::map_transform_rigid(const esoc_rigid& m) {
  set_rigid_args(rigid_, 1, m);
  map_done_ = launch(rigid_, Stage::MapTransform, cl_runtime::present({&map_done_}));
}

void OpenClBackend::map_update() {
  auto deps = voxels_done_;
  if (map_done_()) deps.push_back(map_done_);
  map_done_ = scan_done_ = launch(update_, Stage::MapUpdate, deps);
}

void OpenClBackend::load_map(const std::vector<float>& xyz) {
  require_map_fits(params_, xyz);
  const auto size = static_cast<cl_uint>(xyz.size() / 3);
  try {
    queue_.finish();
    if (size > 0) upload(map_, sizeof(float) * xyz.size(), xyz.data(), {}, nullptr);
    queue_.enqueueWriteBuffer(counters_, CL_TRUE, sizeof(cl_uint) * ESOC_C_MAP_SIZE, sizeof(cl_uint), &size);
    queue_.finish();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("loading a map of " + std::to_string(size) + " points", e);
  }
}

Counters OpenClBackend::finish(StageTimes* times) {
  Counters c{};
  try {
    // One wait, not two (a queue finish, then the read): the read follows a
    // barrier behind every command so far, whatever the queue's order.
    cl::Event all;
    queue_.enqueueBarrierWithWaitList(nullptr, &all);
    download(counters_, sizeof(c), c.data(), {all});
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
  voxels_done_.clear();
  scan_done_ = map_done_ = cl::Event();
  return c;
}

std::vector<float> OpenClBackend::read_map() {
  const Counters c = finish(nullptr);
  std::vector<float> xyz(3 * std::size_t{c[ESOC_C_MAP_SIZE]});
  try {
    if (!xyz.empty()) download(map_, sizeof(float) * xyz.size(), xyz.data());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the map back", e);
  }
  return xyz;
}

StageBuffers OpenClBackend::read_buffers() {
  StageBuffers b = allocate_buffers(params_);
  b.counters = finish(nullptr);
  try {
    queue_.enqueueReadBuffer(kept_, CL_TRUE, 0, sizeof(float) * b.kept.size(), b.kept.data());
    queue_.enqueueReadBuffer(quadrants_, CL_TRUE, 0, sizeof(cl_int) * b.quadrants.size(), b.quadrants.data());
    queue_.enqueueReadBuffer(voxels_, CL_TRUE, 0, sizeof(cl_int) * b.voxels.size(), b.voxels.data());
    queue_.enqueueReadBuffer(map_, CL_TRUE, 0, sizeof(float) * b.map.size(), b.map.data());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the buffers back", e);
  }
  return b;
}

}  // namespace esoc
