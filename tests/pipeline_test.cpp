// The whole pipeline on a simulated sequence: the OpenCL map equals the
// reference map bit for bit, scan for scan.
#include "opencl/backend_factory.hpp"
#include "opencl/opencl_hash_backend.hpp"
#include "opencl/opencl_paper_backend.hpp"
#include "core/pipeline.hpp"
#include "opencl/program_file.hpp"
#include "io/text.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include "sim/lidar.hpp"
#include "core/summary.hpp"
#include "support/support.hpp"
#include "sim/trajectory.hpp"

namespace esoc::test {
namespace {

struct MappedRun {
  std::vector<ScanRecord> records;
  std::vector<float> world_map, lidar_map;
};

MappedRun map_simulated(const std::string& backend, const Params& params, std::size_t scans) {
  const sim::World world = sim::furnished_room(3);
  std::vector<Pose3> poses = sim::loop_around_table(sim::Drive{});
  poses.resize(std::min(poses.size(), scans));
  std::mt19937_64 rng(3);
  sim::Lidar sensor;
  sensor.range_noise_m = 0.01;
  Pipeline pipeline = pipeline_on(backend, params);
  MappedRun run;
  for (std::size_t i = 0; i < poses.size(); ++i)
    run.records.push_back(pipeline.process(i, sim::scan(world, poses[i], sensor, rng), poses[i]));
  run.world_map = pipeline.map(Frame::World);
  run.lidar_map = pipeline.map(Frame::Lidar);
  return run;
}

void expect_same_runs(const MappedRun& a, const MappedRun& b) {
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    EXPECT_EQ(a.records[i].outcome, b.records[i].outcome);
    EXPECT_EQ(a.records[i].counters, b.records[i].counters);
  }
  EXPECT_TRUE(same_bits(a.lidar_map, b.lidar_map));
  EXPECT_TRUE(same_bits(a.world_map, b.world_map));
}

TEST(Pipeline, OpenClMapEqualsReferenceMapOnSimulatedSequence) {
  const Params p;
  const MappedRun ref = map_simulated("reference", p, 260);
  const MappedRun cl = map_simulated("opencl", p, 260);
  expect_same_runs(ref, cl);
  expect_same_runs(ref, map_simulated("opencl-onchip", p, 260));
  const Summary s = summarize(ref.records);
  EXPECT_EQ(s.outcomes.at("init"), 1u);
  EXPECT_GT(s.outcomes.at("integrated"), 20u);
  EXPECT_GT(s.outcomes.at("revisit"), 10u);  // the turns in place
  EXPECT_GT(s.outcomes.at("skipped"), 100u);
  EXPECT_GT(ref.lidar_map.size() / 3, 1000u);
}

TEST(Pipeline, OpenClMapEqualsReferenceMapAtFiveMetresWithCapacityDrops) {
  Params p;
  p.scan.max_range_m = 5.0;
  const MappedRun ref = map_simulated("reference", p, 80);
  const MappedRun cl = map_simulated("opencl", p, 80);
  expect_same_runs(ref, cl);
  const Summary s = summarize(ref.records);
  std::uint64_t quadrant = 0;
  for (const auto& [name, n] : s.drops)
    if (name == "quadrant_capacity") quadrant = n;
  EXPECT_GT(quadrant, 0u);
}

TEST(Pipeline, InOrderAndOutOfOrderQueuesGiveTheSameMap) {
  const Params p;
  OpenClOptions in_order;
  in_order.in_order = true;
  const auto cloud = random_cloud(9, 20000, 2.5f);
  Pose3 second = Pose3::Identity();
  second.translation() = Eigen::Vector3d(0.2, 0.1, 0);
  std::vector<float> maps[2];
  for (int k = 0; k < 2; ++k) {
    Pipeline pipeline = esoc::make_pipeline("opencl", p, k == 0 ? OpenClOptions{} : in_order);
    pipeline.process(0, cloud, Pose3::Identity());
    EXPECT_EQ(pipeline.process(1, random_cloud(10, 20000, 2.5f), second).outcome, Outcome::Integrated);
    maps[k] = pipeline.map(Frame::Lidar);
  }
  EXPECT_TRUE(same_bits(maps[0], maps[1]));
}

// The SoC configurations (precompiled program, zero-copy buffers) against the
// default one, on the same simulated drive.
std::vector<float> map_with(const OpenClOptions& options, std::size_t scans, const Params& p = Params{}) {
  const sim::World world = sim::furnished_room(6);
  std::vector<Pose3> poses = sim::loop_around_table(sim::Drive{});
  poses.resize(scans);
  std::mt19937_64 rng(6);
  Pipeline pipeline = esoc::make_pipeline("opencl", p, options);
  for (std::size_t i = 0; i < poses.size(); ++i) pipeline.process(i, sim::scan(world, poses[i], sim::Lidar{}, rng), poses[i]);
  return pipeline.map(Frame::World);
}

TEST(Pipeline, ZeroCopyBuffersGiveTheSameMap) {
  OpenClOptions zero_copy;
  zero_copy.buffers = BufferMode::ZeroCopy;
  const auto a = map_with({}, 120), b = map_with(zero_copy, 120);
  EXPECT_GT(a.size(), 3000u);
  EXPECT_TRUE(same_bits(a, b));
}

TEST(Pipeline, PrecompiledProgramGivesTheSameMap) {
  const std::string path = temp_dir("binary") + "/esoc_lam.bin";
  write_program_file(path, OpenClPaperBackend(Params{}, {}).binary());
  OpenClOptions binary;
  binary.binary = path;
  EXPECT_TRUE(same_bits(map_with({}, 60), map_with(binary, 60)));
}

TEST(Pipeline, PrecompiledHashProgramGivesTheSameMap) {
  const std::string path = temp_dir("binary") + "/esoc_hash.bin";
  const Params p = hash_engine_defaults(Params{});
  write_program_file(path, OpenClHashBackend(p, {}).binary());
  OpenClOptions binary;
  binary.binary = path;
  const auto a = map_with({}, 60, p), b = map_with(binary, 60, p);
  EXPECT_GT(a.size(), 3 * 500u);
  EXPECT_TRUE(same_bits(a, b));
}

// ESOC_PROGRAM_CACHE for one test.
struct CacheDir {
  explicit CacheDir(const std::string& dir) { setenv("ESOC_PROGRAM_CACHE", dir.c_str(), 1); }
  ~CacheDir() { unsetenv("ESOC_PROGRAM_CACHE"); }
};

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path().string());
  return files;
}

TEST(ProgramCache, AProgramFromTheCacheMapsEqualToOneBuiltFromSource) {
  const Params p = hash_engine_defaults(Params{});
  std::vector<float> from_source;
  {
    const CacheDir off("off");
    from_source = map_with({}, 60, p);
  }
  const std::string dir = temp_dir("program_cache");
  const CacheDir on(dir);
  const auto first = map_with({}, 60, p);  // builds and stores
  ASSERT_EQ(files_in(dir).size(), 1u);
  EXPECT_NO_THROW(read_program_file(files_in(dir).front()));
  const auto second = map_with({}, 60, p);  // loads
  EXPECT_GT(from_source.size(), 3 * 500u);
  EXPECT_TRUE(same_bits(from_source, first));
  EXPECT_TRUE(same_bits(from_source, second));
}

TEST(ProgramCache, EachBuildOptionSetHasItsOwnEntry) {
  const std::string dir = temp_dir("program_cache");
  const CacheDir on(dir);
  Params small = hash_engine_defaults(Params{});
  small.scan.input_capacity = 40000;
  OpenClHashBackend(hash_engine_defaults(Params{}), {});
  OpenClHashBackend(small, {});  // would fail its capacity check if it got the other's binary
  OpenClPaperBackend(Params{}, {});
  EXPECT_EQ(files_in(dir).size(), 3u);
}

TEST(ProgramCache, ACorruptEntryIsRebuiltNotAnError) {
  const std::string dir = temp_dir("program_cache");
  const CacheDir on(dir);
  OpenClPaperBackend(Params{}, {});
  ASSERT_EQ(files_in(dir).size(), 1u);
  const std::string entry = files_in(dir).front();
  const std::string bytes = read_file(entry);
  std::ofstream(entry, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  EXPECT_THROW(read_program_file(entry), std::runtime_error);
  EXPECT_TRUE(same_bits(map_with({}, 30), map_with(OpenClOptions{}, 30)));
  EXPECT_NO_THROW(read_program_file(entry));  // stored again by the rebuild
}

TEST(ProgramCache, OffStoresNothing) {
  const std::string dir = temp_dir("program_cache");
  const CacheDir off("off");
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);  // where it would go if it were on
  OpenClPaperBackend(Params{}, {});
  unsetenv("XDG_CACHE_HOME");
  EXPECT_FALSE(std::filesystem::exists(dir + "/esoc-lam"));  // PoCL keeps its own cache there too
  EXPECT_FALSE(std::filesystem::exists("off"));  // not taken for a directory name
}

TEST(Pipeline, PrecompiledProgramWithOtherCapacitiesIsRefused) {
  const std::string path = temp_dir("binary") + "/esoc_lam.bin";
  write_program_file(path, OpenClPaperBackend(Params{}, {}).binary());
  Params p;
  p.paper.voxel_capacity = 128;
  OpenClOptions binary;
  binary.binary = path;
  try {
    OpenClPaperBackend backend(p, binary);
    FAIL() << "accepted a binary built for other capacities";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + " was built with ESOC_VOXEL_CAP=256 but --voxel-capacity is 128"),
              std::string::npos)
        << e.what();
  }
}

TEST(Pipeline, TruncatedProgramBinaryIsAnErrorNotACrash) {
  const std::string dir = temp_dir("binary");
  write_program_file(dir + "/good.bin", OpenClPaperBackend(Params{}, {}).binary());
  const std::string bytes = read_file(dir + "/good.bin");
  std::ofstream(dir + "/cut.bin", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  OpenClOptions binary;
  binary.binary = dir + "/cut.bin";
  EXPECT_THROW(OpenClPaperBackend(Params{}, binary), std::runtime_error);
}

TEST(Pipeline, WorldExportAppliesTheLastTriggeredPose) {
  Params p;
  Pipeline pipeline = pipeline_on("reference", p);
  Pose3 pose = Pose3::Identity();
  pose.translation() = Eigen::Vector3d(10, 20, 0.4);
  pipeline.process(0, {0.5f, 0.5f, 0.1f}, pose);
  const auto world = pipeline.map(Frame::World);
  ASSERT_EQ(world.size(), 3u);
  EXPECT_FLOAT_EQ(world[0], 10.5f);
  EXPECT_FLOAT_EQ(world[1], 20.5f);
  EXPECT_FLOAT_EQ(world[2], 0.5f);
}

}  // namespace
}  // namespace esoc::test
