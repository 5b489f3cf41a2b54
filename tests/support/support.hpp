// Shared test helpers: seeded clouds, both backends, buffer comparisons.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/gate.hpp"
#include "core/hash_backend.hpp"
#include "core/paper_backend.hpp"
#include "core/params.hpp"
#include "core/pipeline.hpp"

namespace esoc {
inline void PrintTo(Outcome o, std::ostream* os) { *os << outcome_name(o); }
}  // namespace esoc

namespace esoc::test {

// Seeded uniform points in a cube of half-width `extent` metres (packed xyz).
std::vector<float> random_cloud(std::uint64_t seed, std::size_t n, float extent);

// A level pose: at (x, y, z), turned by `yaw` radians.
Pose3 planar_pose(double x, double y, double yaw, double z = 0);

// The paper engine's backend "reference", "opencl" (PoCL in CI) or
// "opencl-onchip" (the FPGA variant of the kernels, built for PoCL).
std::unique_ptr<PaperBackend> make_backend(const std::string& name, const Params& params);
// The hash engine's backend "reference" or "opencl".
std::unique_ptr<HashBackend> make_hash(const std::string& name, const Params& params);
// A pipeline of the engine in params on the named backend.
Pipeline pipeline_on(const std::string& name, const Params& params);

// Runs the scan stages (scope limiter, scatter, voxel filter) on `cloud`.
StageBuffers run_scan_stages(PaperBackend& backend, const std::vector<float>& cloud);

// Equal counters and equal valid prefixes of every buffer, bit for bit.
::testing::AssertionResult same_buffers(const Params& p, const StageBuffers& a, const StageBuffers& b);

// Bitwise equality of packed float arrays.
::testing::AssertionResult same_bits(const std::vector<float>& a, const std::vector<float>& b);
// The same map to the rounding of the poses: a recording's poses pass
// through quaternions and the mount (base_link * base_T_lidar), a folder's
// do not, so a pose may differ in its last bit and a map point by a few ulp
// (within 2e-6 m of each other, in the same order).
::testing::AssertionResult same_map_to_rounding(const std::vector<float>& a, const std::vector<float>& b);

// esoc-lam run with `args` (a shell command line), as a user runs it.
struct CliResult {
  int exit_code;
  std::string output;  // stdout and stderr
};
// `env`: a shell prefix for the command ("env -u VAR NAME=VALUE", "ulimit -v N;").
CliResult run_cli(const std::string& args, const std::string& env = "");
// The same with stdout and stderr apart (an output on stdout).
struct CliStreams {
  int exit_code;
  std::string out, err;
};
CliStreams run_cli_streams(const std::string& args);

// A short simulated room sequence (seed 4) of `scans` scans, in a fresh
// folder named for the test.
std::string simulated(const std::string& name, int scans);

// The tests' scratch root: in the build tree, so that two builds' suites
// running at once (CI's clone beside a working tree) never share files.
std::string scratch_root();

// A fresh empty directory under the scratch root, named for the test; removed
// with the rest of the test's scratch when the test ends without failing.
std::string temp_dir(const std::string& name);

// ESOC_TEST_DATA/relative (tests/data); fails the test (does not skip) when missing.
std::string test_data(const std::string& relative);

// Paper-default parameters with the capacities small enough to overflow in tests.
Params small_capacities();

}  // namespace esoc::test
