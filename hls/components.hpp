// The eSoC-SLAM stages as Intel HLS Compiler components, in the shape of the
// paper's VHDL modules (4.3): points flow between stages on streams, control
// values sit in Avalon slave registers, DDR is reached through Avalon masters,
// the map lives in the map handler's on-chip memory. The per-point work is
// kernels/common/esoc_point.h, the same code the OpenCL kernels and the CPU
// reference run.
#pragma once

#include <cstdint>

#include "HLS/hls.h"
#include "common/esoc_counters.h"
#include "common/esoc_point.h"
#include "generated/esoc_capacities.h"

// Capacities are compile-time constants, as the on-chip memories they size.
#ifndef ESOC_INPUT_CAP
#define ESOC_INPUT_CAP ESOC_DEFAULT_INPUT_CAP
#endif
#ifndef ESOC_QUAD_CAP
#define ESOC_QUAD_CAP ESOC_DEFAULT_QUAD_CAP
#endif
#ifndef ESOC_VOXEL_CAP
#define ESOC_VOXEL_CAP ESOC_DEFAULT_VOXEL_CAP
#endif
#ifndef ESOC_MAP_CAP
#define ESOC_MAP_CAP ESOC_DEFAULT_MAP_CAP
#endif


// The raw scan in DDR, and the counter block the host reads (same layout as
// the OpenCL backend's, kernels/common/esoc_counters.h).
using EsocRawMaster = ihc::mm_master<float, ihc::aspace<1>, ihc::awidth<32>, ihc::dwidth<32>>;
using EsocCounterMaster = ihc::mm_master<std::uint32_t, ihc::aspace<2>, ihc::awidth<32>, ihc::dwidth<32>>;

// Map handler commands (the paper's Map_handler_fsm).
enum EsocMapCommand : std::uint32_t {
  kEsocMapInit = 0,
  kEsocMapTransform = 1,
  kEsocMapTransformRigid = 2,
  kEsocMapUpdate = 3,
  kEsocMapRead = 4,
  kEsocMapLoad = 5  // the host writes a map in (resuming a map, tests)
};

// Scope limiter (4.2.1): two passes over DDR; kept points stream out.
void esoc_scope_limit(EsocRawMaster& raw, std::uint32_t n, float max_range_sq, ihc::stream_out<esoc_p3f>& kept,
                 EsocCounterMaster& counters);

// Quadrant scatter (4.3.2): kept points in, one stream per quadrant out.
void esoc_quadrant_scatter(ihc::stream_in<esoc_p3f>& kept, std::uint32_t n, float scale, std::int32_t floor_fixed,
                      ihc::stream_out<esoc_p3i>& q1, ihc::stream_out<esoc_p3i>& q2, ihc::stream_out<esoc_p3i>& q3,
                      ihc::stream_out<esoc_p3i>& q4, EsocCounterMaster& counters);

// Voxel filter (4.3.3) for quadrant q: n points in, voxels out.
void esoc_voxel_filter(ihc::stream_in<esoc_p3i>& points, std::uint32_t n, std::uint32_t q, std::int32_t radius,
                  ihc::stream_out<esoc_p3i>& voxels, EsocCounterMaster& counters);

// Map handler (4.3.4): init or update from `count` voxels (Q1..Q4 in
// order), transform (planar or rigid), read the map out, or load `count`
// points in.
void esoc_map_handler(std::uint32_t command, ihc::stream_in<esoc_p3i>& voxels, std::uint32_t count, float inv_scale,
                      float tolerance, esoc_motion motion, esoc_rigid rigid, ihc::stream_in<esoc_p3f>& map_in,
                      ihc::stream_out<esoc_p3f>& map_out, EsocCounterMaster& counters);

