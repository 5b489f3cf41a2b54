// The esoc-lam benchmarks, registered by name (see esoc_bench.cpp), and the
// peers' (peers_bench.cpp, registration_bench.cpp; each peer only when its
// library was found).
#pragma once

#include "core/params.hpp"

namespace esoc::bench {

void register_pipeline_benchmarks();
void register_peer_benchmarks();  // PCL, OctoMap, the naive baseline
// Scan-to-map registration and its peers (PCL GICP and NDT, Open3D ICP)
void register_registration_benchmarks();
// A car's scans alone on the simulated street (street_bench.cpp)
void register_street_benchmarks();
// A cache line's round trip between CPUs 0 and 1 (machine_bench.cpp)
void register_machine_benchmarks();
// esoc-lam's registration runs twice: with the default bound on weakly seen
// directions (a ground robot's odometry), and (this suffix to its name) with
// the bound for priors off in all six directions, as the benchmark's are
// (--odometry-drift 6dof's), the drift left planar: the weakly seen tilt
// below the bound is still weighed against the prior's.
inline constexpr double kLowDegeneracy = default_registration_degeneracy(OdometryDrift::SixDof);
inline constexpr const char* kLowDegeneracyName = "/degeneracy_0.005";
// The points sweep's scans, each run once a repetition on an empty map (its
// runs are named points/hash/BACKEND/N/iterations:8).
inline constexpr int kPointsSweepScans = 8;

}  // namespace esoc::bench
