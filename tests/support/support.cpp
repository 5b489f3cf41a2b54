#include "support/support.hpp"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "opencl/backend_factory.hpp"

namespace esoc::test {

std::vector<float> random_cloud(std::uint64_t seed, std::size_t n, float extent) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<float> xyz(3 * n);
  for (auto& v : xyz) v = u(rng);
  return xyz;
}

Pose3 planar_pose(double x, double y, double yaw, double z) {
  Pose3 p = Pose3::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

std::unique_ptr<PaperBackend> make_backend(const std::string& name, const Params& params) {
  OpenClOptions options;
  options.onchip = name == "opencl-onchip";
  return make_paper_backend(options.onchip ? "opencl" : name, params, options);
}

std::unique_ptr<HashBackend> make_hash(const std::string& name, const Params& params) {
  return make_hash_backend(name, params);
}

Pipeline pipeline_on(const std::string& name, const Params& params) {
  OpenClOptions options;
  options.onchip = name == "opencl-onchip";
  return esoc::make_pipeline(options.onchip ? "opencl" : name, params, options);
}

StageBuffers run_scan_stages(PaperBackend& backend, const std::vector<float>& cloud) {
  backend.scope_limit(cloud.data(), static_cast<std::uint32_t>(cloud.size() / 3));
  backend.quadrant_scatter();
  backend.voxel_filter();
  return backend.read_buffers();
}

namespace {

template <class T>
::testing::AssertionResult same_prefix(const char* what, const std::vector<T>& a, const std::vector<T>& b,
                                       std::size_t offset, std::size_t count) {
  // Empty vectors may hold no storage: memcmp takes no null pointer, even for 0 bytes.
  if (count == 0 || std::memcmp(a.data() + offset, b.data() + offset, count * sizeof(T)) == 0)
    return ::testing::AssertionSuccess();
  for (std::size_t i = offset; i < offset + count; ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0)
      return ::testing::AssertionFailure() << what << " differ at element " << i << ": " << a[i] << " vs " << b[i];
  return ::testing::AssertionFailure() << what << " differ";
}

}  // namespace

::testing::AssertionResult same_buffers(const Params& p, const StageBuffers& a, const StageBuffers& b) {
  for (int i = 0; i < ESOC_C_COUNT; ++i)
    if (a.counters[i] != b.counters[i])
      return ::testing::AssertionFailure() << "counter " << i << " differs: " << a.counters[i] << " vs "
                                           << b.counters[i];
  const Counters& c = a.counters;
  if (auto r = same_prefix("kept points", a.kept, b.kept, 0, 3 * std::size_t{c[ESOC_C_KEPT]}); !r) return r;
  for (int q = 0; q < 4; ++q) {
    if (auto r = same_prefix("quadrant points", a.quadrants, b.quadrants, 3 * std::size_t{p.paper.quadrant_capacity} * q,
                             3 * std::size_t{c[ESOC_C_QUAD_COUNT + q]});
        !r)
      return r << " (quadrant " << q + 1 << ")";
    if (auto r = same_prefix("voxels", a.voxels, b.voxels, 3 * std::size_t{p.paper.voxel_capacity} * q,
                             3 * std::size_t{c[ESOC_C_VOXEL_COUNT + q]});
        !r)
      return r << " (quadrant " << q + 1 << ")";
  }
  return same_prefix("map points", a.map, b.map, 0, 3 * std::size_t{c[ESOC_C_MAP_SIZE]});
}

::testing::AssertionResult same_map_to_rounding(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::fabs(a[i] - b[i]) <= 2e-6f))
      return ::testing::AssertionFailure() << "element " << i << ": " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
  return same_prefix("points", a, b, 0, a.size());
}

CliResult run_cli(const std::string& args, const std::string& env) {
  const std::string cmd = (env.empty() ? "" : env + " ") + ESOC_CLI + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), p)) > 0;) out.append(buf, n);
  const int status = ::pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

CliStreams run_cli_streams(const std::string& args) {
  const std::string dir = temp_dir("streams");
  const int status = std::system((std::string(ESOC_CLI) + " " + args + " > " + dir + "/out 2> " + dir + "/err").c_str());
  auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(dir + "/out"), read(dir + "/err")};
}

std::string scratch_root() { return ESOC_TEST_SCRATCH; }

namespace {

std::filesystem::path scratch_of(const ::testing::TestInfo& info) {
  return std::filesystem::path(scratch_root()) / (std::string(info.test_suite_name()) + "." + info.name());
}

// A test that did not fail leaves no scratch behind: the suite's simulated
// sequences and bags add up to 7 GB a build, more than a CI machine's disk
// holds for two builds. A failed test's scratch is kept to be looked at.
class ScratchCleaner : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (info.result()->Failed()) return;
    std::error_code ignored;
    std::filesystem::remove_all(scratch_of(info), ignored);
  }
};

const bool scratch_cleaner_appended = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleaner);
  return true;
}();

}  // namespace

std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = scratch_of(*::testing::UnitTest::GetInstance()->current_test_info()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string test_data(const std::string& relative) {
  const std::string path = std::string(ESOC_TEST_DATA) + "/" + relative;
  if (!std::filesystem::exists(path)) ADD_FAILURE() << "test data missing: " << path;
  return path;
}

Params small_capacities() {
  Params p;
  p.scan.input_capacity = 1000;
  p.paper.quadrant_capacity = 100;
  p.paper.voxel_capacity = 20;
  p.scan.map_capacity = 300;
  p.scan.raw_capacity = 20000;
  return p;
}

std::string simulated(const std::string& name, int scans) {
  const std::string dir = temp_dir(name) + "/seq";
  const CliResult r = run_cli("simulate --out " + dir + " --scans " + std::to_string(scans) + " --seed 4");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

}  // namespace esoc::test
