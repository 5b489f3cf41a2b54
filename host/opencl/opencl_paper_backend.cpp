#include "opencl/opencl_paper_backend.hpp"

#include "opencl/cl_runtime.hpp"

extern const char esoc_paper_cl_source[];

namespace esoc {

OpenClPaperBackend::OpenClPaperBackend(const Params& params, const OpenClOptions& options)
    : params_(params), device_(options) {
  params_.validate();
  program_ = device_.program(esoc_paper_cl_source, params_, true);
  make_kernels();
  allocate();
  try {
    set_fixed_args();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("setting the paper kernels' arguments", e);
  }
  warm_up();
}

void OpenClPaperBackend::make_kernels() {
  scope_ = device_.kernel(program_, "scope_limit");
  scatter_ = device_.kernel(program_, "quadrant_scatter");
  voxel_ = device_.kernel(program_, "voxel_filter");
  init_ = device_.kernel(program_, "map_init");
  transform_ = device_.kernel(program_, "map_transform");
  rigid_ = device_.kernel(program_, "map_transform_rigid");
  update_ = device_.kernel(program_, "map_update");
}

void OpenClPaperBackend::allocate() {
  // The buffers the host touches (scan in, map and counters out) are
  // host-visible in zero-copy mode; the stage-to-stage ones stay on the device.
  const auto f = sizeof(float), i = sizeof(cl_int);
  raw_ = device_.buffer(f * 3 * params_.scan.raw_capacity, true);
  kept_ = device_.buffer(f * 3 * params_.scan.input_capacity);
  quadrants_ = device_.buffer(i * 12 * params_.paper.quadrant_capacity);
  voxels_ = device_.buffer(i * 12 * params_.paper.voxel_capacity);
  map_ = device_.buffer(f * 3 * params_.scan.map_capacity, true);
  counters_ = device_.counters();
}

void OpenClPaperBackend::set_fixed_args() {
  scope_.setArg(0, raw_);
  scope_.setArg(2, params_.scan.max_range_sq());
  scope_.setArg(3, kept_);
  scope_.setArg(4, counters_);
  scatter_.setArg(0, kept_);
  scatter_.setArg(1, params_.scan.scale_f());
  scatter_.setArg(2, static_cast<cl_int>(params_.scan.floor_fixed()));
  scatter_.setArg(3, quadrants_);
  scatter_.setArg(4, counters_);
  voxel_.setArg(0, quadrants_);
  voxel_.setArg(2, static_cast<cl_int>(params_.paper.neighbour_fixed(params_.scan)));
  voxel_.setArg(3, voxels_);
  voxel_.setArg(4, counters_);
  init_.setArg(0, voxels_);
  init_.setArg(1, params_.scan.inv_scale());
  init_.setArg(2, map_);
  init_.setArg(3, counters_);
  transform_.setArg(0, map_);
  transform_.setArg(5, counters_);
  rigid_.setArg(0, map_);
  rigid_.setArg(4, counters_);
  update_.setArg(0, voxels_);
  update_.setArg(1, params_.scan.inv_scale());
  update_.setArg(2, params_.paper.match_tolerance());
  update_.setArg(3, map_);
  update_.setArg(4, counters_);
}

// Every stage once on an empty scan: PoCL compiles a kernel for the device at
// its first launch (hundreds of ms), which belongs to start-up, not to the
// first scan's latency. The map is left empty.
void OpenClPaperBackend::warm_up() {
  scope_limit(nullptr, 0);
  quadrant_scatter();
  voxel_filter();
  map_init();
  map_transform({0.0f, 0.0f, 0.0f, 1.0f});
  map_transform_rigid({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});
  map_update();
  finish(nullptr);
}

void OpenClPaperBackend::scope_limit(const float* xyz, std::uint32_t n) {
  require_raw_fits(params_, n);
  const cl::Event written = device_.upload_scan(raw_, xyz, n, cl_runtime::present({&scan_done_}));
  scope_.setArg(1, static_cast<cl_uint>(n));
  scan_done_ = device_.task(scope_, Stage::ScopeLimit, cl_runtime::present({&written, &scan_done_}));
}

void OpenClPaperBackend::quadrant_scatter() {
  scan_done_ = device_.task(scatter_, Stage::QuadrantScatter, cl_runtime::present({&scan_done_}));
}

void OpenClPaperBackend::voxel_filter() {
  const auto deps = cl_runtime::present({&scan_done_});
  voxels_done_.clear();
  for (cl_uint q = 0; q < 4; ++q) {
    voxel_.setArg(1, q);  // captured at enqueue time
    voxels_done_.push_back(device_.task(voxel_, static_cast<Stage>(static_cast<int>(Stage::VoxelQ1) + q), deps));
  }
}

void OpenClPaperBackend::map_init() {
  auto deps = voxels_done_;
  if (map_done_()) deps.push_back(map_done_);
  map_done_ = scan_done_ = device_.task(init_, Stage::MapInit, deps);
}

void OpenClPaperBackend::map_transform(const esoc_motion& m) {
  transform_.setArg(1, m.diff_x);
  transform_.setArg(2, m.diff_y);
  transform_.setArg(3, m.sin_theta);
  transform_.setArg(4, m.cos_theta);
  map_done_ = device_.task(transform_, Stage::MapTransform, cl_runtime::present({&map_done_}));
}

void OpenClPaperBackend::map_transform_rigid(const esoc_rigid& m) {
  set_rigid_args(rigid_, 1, m);
  map_done_ = device_.task(rigid_, Stage::MapTransform, cl_runtime::present({&map_done_}));
}

void OpenClPaperBackend::map_update() {
  auto deps = voxels_done_;
  if (map_done_()) deps.push_back(map_done_);
  map_done_ = scan_done_ = device_.task(update_, Stage::MapUpdate, deps);
}

void OpenClPaperBackend::load_map(const std::vector<float>& xyz) {
  require_map_fits(params_, xyz);
  const auto size = static_cast<cl_uint>(xyz.size() / 3);
  try {
    device_.queue().finish();
    if (size > 0) device_.upload(map_, sizeof(float) * xyz.size(), xyz.data(), {}, nullptr);
    device_.queue().enqueueWriteBuffer(counters_, CL_TRUE, sizeof(cl_uint) * ESOC_C_MAP_SIZE, sizeof(cl_uint), &size);
    device_.queue().finish();
  } catch (const cl::Error& e) {
    throw cl_runtime::error("loading a map of " + std::to_string(size) + " points", e);
  }
}

Counters OpenClPaperBackend::finish(StageTimes* times) {
  const Counters c = device_.finish(counters_, times);
  voxels_done_.clear();
  scan_done_ = map_done_ = cl::Event();
  return c;
}

std::vector<float> OpenClPaperBackend::read_map() {
  const Counters c = finish(nullptr);
  std::vector<float> xyz(3 * std::size_t{c[ESOC_C_MAP_SIZE]});
  try {
    if (!xyz.empty()) device_.download(map_, sizeof(float) * xyz.size(), xyz.data());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the map back", e);
  }
  return xyz;
}

StageBuffers OpenClPaperBackend::read_buffers() {
  StageBuffers b = allocate_buffers(params_);
  b.counters = finish(nullptr);
  try {
    auto& q = device_.queue();
    q.enqueueReadBuffer(kept_, CL_TRUE, 0, sizeof(float) * b.kept.size(), b.kept.data());
    q.enqueueReadBuffer(quadrants_, CL_TRUE, 0, sizeof(cl_int) * b.quadrants.size(), b.quadrants.data());
    q.enqueueReadBuffer(voxels_, CL_TRUE, 0, sizeof(cl_int) * b.voxels.size(), b.voxels.data());
    q.enqueueReadBuffer(map_, CL_TRUE, 0, sizeof(float) * b.map.size(), b.map.data());
  } catch (const cl::Error& e) {
    throw cl_runtime::error("reading the buffers back", e);
  }
  return b;
}

}  // namespace esoc
