// The peers on the same scans as esoc-lam: PCL's VoxelGrid and
// ApproximateVoxelGrid at 0.1 m, OctoMap's insertPointCloud at 0.05 m with
// the same range, and the naive baseline (every scope-limited point into a
// 10 cm voxel average in the world frame). PCL and OctoMap only when found.
#include <benchmark/benchmark.h>

#include "esoc_bench.hpp"
#include "fixtures.hpp"
#include "eval/voxel_grid.hpp"

#ifdef ESOC_HAVE_PCL
#include <pcl/filters/approximate_voxel_grid.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#endif
#ifdef ESOC_HAVE_OCTOMAP
#include <octomap/octomap.h>
#endif

namespace esoc::bench {
namespace {

#ifdef ESOC_HAVE_PCL
std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> pcl_clouds(const ScanSet& set) {
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> out;
  for (const auto& xyz : set.scans) {
    auto c = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) c->push_back(pcl::PointXYZ(xyz[i], xyz[i + 1], xyz[i + 2]));
    out.push_back(c);
  }
  return out;
}

template <class Filter>
void pcl_filter(benchmark::State& state, std::string data) {
  const auto clouds = pcl_clouds(data == "balm" ? balm_scans() : simulated_scans());
  pcl::PointCloud<pcl::PointXYZ> out;
  Filter f;
  f.setLeafSize(0.1f, 0.1f, 0.1f);
  std::size_t i = 0;
  for (auto _ : state) {
    f.setInputCloud(clouds[i]);
    f.filter(out);
    benchmark::DoNotOptimize(out.size());
    i = (i + 1) % clouds.size();
  }
  state.counters["points_in"] = clouds[0]->size();
  state.counters["voxels"] = out.size();
}
#endif

#ifdef ESOC_HAVE_OCTOMAP
void octomap_insert(benchmark::State& state, double range) {
  const ScanSet& set = simulated_scans();
  std::vector<octomap::Pointcloud> clouds(set.scans.size());
  for (std::size_t k = 0; k < set.scans.size(); ++k)
    for (std::size_t i = 0; i + 2 < set.scans[k].size(); i += 3) {
      const Eigen::Vector3d w = set.poses[k] * Eigen::Vector3d(set.scans[k][i], set.scans[k][i + 1], set.scans[k][i + 2]);
      clouds[k].push_back(float(w.x()), float(w.y()), float(w.z()));
    }
  octomap::OcTree tree(0.05);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& t = set.poses[i].translation();
    tree.insertPointCloud(clouds[i], octomap::point3d(float(t.x()), float(t.y()), float(t.z())), range);
    i = (i + 1) % clouds.size();
  }
  state.counters["leaf_nodes"] = tree.getNumLeafNodes();
}
#endif

void naive_baseline(benchmark::State& state, double range) {
  const ScanSet& set = simulated_scans();
  eval::VoxelAverage grid(0.10);
  const double r2 = range * range;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& xyz = set.scans[i];
    for (std::size_t k = 0; k + 2 < xyz.size(); k += 3) {
      const Eigen::Vector3d p(xyz[k], xyz[k + 1], xyz[k + 2]);
      if (p.squaredNorm() > r2 || p.z() < -0.38) continue;
      const Eigen::Vector3d w = set.poses[i] * p;
      grid.add(float(w.x()), float(w.y()), float(w.z()));
    }
    i = (i + 1) % set.scans.size();
  }
  state.counters["voxels"] = grid.cells();
}

}  // namespace

void register_peer_benchmarks() {
#ifdef ESOC_HAVE_PCL
  for (const char* data : {"sim", "balm"}) {
    const std::string suffix = std::string("/") + data;
    benchmark::RegisterBenchmark(("peer/pcl_voxelgrid" + suffix).c_str(), pcl_filter<pcl::VoxelGrid<pcl::PointXYZ>>, data)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("peer/pcl_approximate_voxelgrid" + suffix).c_str(),
                                 pcl_filter<pcl::ApproximateVoxelGrid<pcl::PointXYZ>>, data)
        ->Unit(benchmark::kMillisecond);
  }
#endif
#ifdef ESOC_HAVE_OCTOMAP
  benchmark::RegisterBenchmark("peer/octomap_insert/sim_5m", octomap_insert, 5.0)->Unit(benchmark::kMillisecond);
#endif
  benchmark::RegisterBenchmark("peer/naive_baseline/sim_5m", naive_baseline, 5.0)->Unit(benchmark::kMillisecond);
}

}  // namespace esoc::bench
