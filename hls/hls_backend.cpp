#include "hls_backend.hpp"

#include <stdexcept>

namespace esoc::hls {
namespace {

bool g_instance = false;

void check_capacity(const char* name, std::uint32_t param, std::uint32_t built) {
  if (param != built)
    throw std::invalid_argument(std::string("the HLS components were built with ") + name + "=" + std::to_string(built) +
                                ", the parameters ask for " + std::to_string(param));
}

}  // namespace

HlsBackend::HlsBackend(const Params& params) : params_(params), taps_(allocate_buffers(params)) {
  check_capacity("ESOC_INPUT_CAP", params.scan.input_capacity, ESOC_INPUT_CAP);
  check_capacity("ESOC_QUAD_CAP", params.paper.quadrant_capacity, ESOC_QUAD_CAP);
  check_capacity("ESOC_VOXEL_CAP", params.paper.voxel_capacity, ESOC_VOXEL_CAP);
  check_capacity("ESOC_MAP_CAP", params.scan.map_capacity, ESOC_MAP_CAP);
  if (params.engine != Engine::Paper) throw std::invalid_argument("the HLS components implement the paper's engine only");
  if (g_instance) throw std::logic_error("one HlsBackend at a time: the map handler's memory is static");
  g_instance = true;
  load_map({});
}

HlsBackend::~HlsBackend() { g_instance = false; }

void HlsBackend::scope_limit(const float* xyz, std::uint32_t n) {
  require_raw_fits(params_, n);
  static float none = 0;
  EsocRawMaster raw(n ? const_cast<float*>(xyz) : &none, static_cast<int>(sizeof(float) * (n ? 3 * n : 1)));
  EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
  esoc_scope_limit(raw, n, params_.scan.max_range_sq(), kept_, counters);
}

void HlsBackend::quadrant_scatter() {
  ihc::stream_in<esoc_p3f> in;
  const std::uint32_t n = taps_.counters[ESOC_C_KEPT];
  for (std::uint32_t i = 0; i < n; ++i) {
    const esoc_p3f p = kept_.read();
    taps_.kept[3 * i] = p.x, taps_.kept[3 * i + 1] = p.y, taps_.kept[3 * i + 2] = p.z;
    in.write(p);
  }
  EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
  esoc_quadrant_scatter(in, n, params_.scan.scale_f(), params_.scan.floor_fixed(), quadrants_[0], quadrants_[1], quadrants_[2],
                        quadrants_[3], counters);
}

void HlsBackend::voxel_filter() {
  for (std::uint32_t q = 0; q < 4; ++q) {
    ihc::stream_in<esoc_p3i> in;
    const std::uint32_t n = taps_.counters[ESOC_C_QUAD_COUNT + q];
    for (std::uint32_t i = 0; i < n; ++i) {
      const esoc_p3i p = quadrants_[q].read();
      const std::size_t at = 3 * (std::size_t{params_.paper.quadrant_capacity} * q + i);
      taps_.quadrants[at] = p.x, taps_.quadrants[at + 1] = p.y, taps_.quadrants[at + 2] = p.z;
      in.write(p);
    }
    EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
    ihc::stream_out<esoc_p3i> voxels;
    esoc_voxel_filter(in, n, q, params_.paper.neighbour_fixed(params_.scan), voxels, counters);
    for (std::uint32_t v = 0; v < taps_.counters[ESOC_C_VOXEL_COUNT + q]; ++v) {
      const esoc_p3i p = voxels.read();
      const std::size_t at = 3 * (std::size_t{params_.paper.voxel_capacity} * q + v);
      taps_.voxels[at] = p.x, taps_.voxels[at + 1] = p.y, taps_.voxels[at + 2] = p.z;
    }
  }
}

void HlsBackend::run_map_handler(std::uint32_t command, const esoc_motion& motion, const esoc_rigid& rigid) {
  ihc::stream_in<esoc_p3i> in;
  std::uint32_t count = 0;
  if (command == kEsocMapInit || command == kEsocMapUpdate) {
    for (std::uint32_t q = 0; q < 4; ++q) {
      for (std::uint32_t v = 0; v < taps_.counters[ESOC_C_VOXEL_COUNT + q]; ++v, ++count) {
        const std::size_t at = 3 * (std::size_t{params_.paper.voxel_capacity} * q + v);
        in.write({taps_.voxels[at], taps_.voxels[at + 1], taps_.voxels[at + 2]});
      }
    }
  }
  ihc::stream_in<esoc_p3f> no_points;
  ihc::stream_out<esoc_p3f> unused;
  EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
  esoc_map_handler(command, in, count, params_.scan.inv_scale(), params_.paper.match_tolerance(), motion, rigid, no_points, unused,
                   counters);
}

void HlsBackend::map_init() { run_map_handler(kEsocMapInit, {}, {}); }
void HlsBackend::map_update() { run_map_handler(kEsocMapUpdate, {}, {}); }
void HlsBackend::map_transform(const esoc_motion& motion) { run_map_handler(kEsocMapTransform, motion, {}); }
void HlsBackend::map_transform_rigid(const esoc_rigid& rigid) { run_map_handler(kEsocMapTransformRigid, {}, rigid); }


void HlsBackend::load_map(const std::vector<float>& xyz) {
  require_map_fits(params_, xyz);
  ihc::stream_in<esoc_p3i> none;
  ihc::stream_in<esoc_p3f> in;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) in.write({xyz[i], xyz[i + 1], xyz[i + 2]});
  ihc::stream_out<esoc_p3f> unused;
  EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
  esoc_map_handler(kEsocMapLoad, none, static_cast<std::uint32_t>(xyz.size() / 3), 0, 0, {}, {}, in, unused, counters);
}

Counters HlsBackend::finish(StageTimes* times) {
  if (times) times->fill(-1.0);
  return taps_.counters;
}

std::vector<float> HlsBackend::read_map() {
  ihc::stream_in<esoc_p3i> none;
  ihc::stream_in<esoc_p3f> no_points;
  ihc::stream_out<esoc_p3f> out;
  EsocCounterMaster counters(taps_.counters.data(), sizeof(taps_.counters));
  esoc_map_handler(kEsocMapRead, none, 0, 0, 0, {}, {}, no_points, out, counters);
  std::vector<float> xyz;
  while (out.size() > 0) {
    const esoc_p3f p = out.read();
    xyz.insert(xyz.end(), {p.x, p.y, p.z});
  }
  return xyz;
}

StageBuffers HlsBackend::read_buffers() {
  StageBuffers b = taps_;
  const std::vector<float> map = read_map();
  std::copy(map.begin(), map.end(), b.map.begin());
  return b;
}

}  // namespace esoc::hls
