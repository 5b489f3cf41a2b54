// Scan-to-map registration against its peers on the same cases
// (registration_cases(): the same local map, query scans and priors):
// esoc-lam's registration on each backend, PCL's GICP and NDT, Open3D's
// point-to-plane ICP. Each peer registers the points esoc-lam registers
// (registration_points: at most 2048 of the scan) to the map's points; its
// target is set once, outside the timing (its search tree and covariances or
// normals are then reused where the library allows), so a peer's time is its
// per-scan work only. Accuracy is one pass over every case before the timing:
// median and 95th-percentile errors against the true poses.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "esoc_bench.hpp"
#include "core/registration/point_choice.hpp"
#include "fixtures.hpp"
#include "core/registration/registrar.hpp"

#ifdef ESOC_HAVE_PCL
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/ndt.h>
#endif
#ifdef ESOC_HAVE_OPEN3D
#include <open3d/geometry/KDTreeSearchParam.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#endif

namespace esoc::bench {
namespace {

// A peer gets every case's registration points and its prior, and returns
// the registered pose.
using Register = std::function<Pose3(std::size_t query, const Pose3& prior)>;

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)];
}

// Errors of `got` against the true poses, as counters.
void report_errors(benchmark::State& state, const std::vector<Pose3>& got) {
  const RegistrationCases& c = registration_cases();
  std::vector<double> t_mm, r_deg;
  for (std::size_t i = 0; i < got.size(); ++i) {
    t_mm.push_back((got[i].translation() - c.queries.poses[i].translation()).norm() * 1e3);
    r_deg.push_back(Eigen::AngleAxisd(got[i].linear().transpose() * c.queries.poses[i].linear()).angle() * 180 / M_PI);
  }
  state.counters["t_err_mm_p50"] = quantile(t_mm, 0.5);
  state.counters["t_err_mm_p95"] = quantile(t_mm, 0.95);
  state.counters["r_err_deg_p50"] = quantile(r_deg, 0.5);
  state.counters["r_err_deg_p95"] = quantile(r_deg, 0.95);
}

// The priors' own errors: what every method starts from.
void priors(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(registration_cases().priors.data());
  report_errors(state, registration_cases().priors);
}

// A stepper whose map holds the local map's scans at their true poses.
Stepper local_map(const std::string& backend, const Params& params) {
  const RegistrationCases& c = registration_cases();
  Stepper s(backend, params);
  for (std::size_t i = 0; i < c.map_scans.scans.size(); ++i) s.step(c.map_scans.scans[i], c.map_scans.poses[i]);
  return s;
}

// `degeneracy`: the bound on weakly seen directions (the default, and one
// for priors off in every direction, as these are).
void esoc_align(benchmark::State& state, std::string backend, double degeneracy) {
  const RegistrationCases& c = registration_cases();
  Params params = c.params;
  params.registration.degeneracy = degeneracy;
  Stepper s = local_map(backend, params);
  std::vector<Pose3> got;
  double fallbacks = 0, iterations = 0;
  for (std::size_t i = 0; i < c.queries.scans.size(); ++i) {
    const RegistrationResult r = s.align(c.queries.scans[i], c.priors[i]);
    got.push_back(r.pose);
    fallbacks += r.fallback != nullptr;
    iterations += r.iterations;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.align(c.queries.scans[i], c.priors[i]).pose.data());
    i = (i + 1) % c.queries.scans.size();
  }
  report_errors(state, got);
  state.counters["fallbacks"] = fallbacks;
  state.counters["iterations"] = iterations / static_cast<double>(got.size());
  state.counters["map_points"] = s.map_size();
  state.SetLabel(s.describe());
}

// Registration, then the rest of the hash engine at the registered pose:
// the whole per-scan cost with registration on (every query is merged, so
// the map grows by what the queries add).
void esoc_registered_step(benchmark::State& state, std::string backend) {
  const RegistrationCases& c = registration_cases();
  Stepper s = local_map(backend, c.params);
  run_steps(state, s, c.queries.scans.size(),
            [&](std::size_t i) { s.step_registered(c.queries.scans[i], c.priors[i]); });
}

[[maybe_unused]] void peer(benchmark::State& state, const std::function<Register()>& make) {
  const RegistrationCases& c = registration_cases();
  const Register reg = make();
  std::vector<Pose3> got;
  for (std::size_t i = 0; i < c.priors.size(); ++i) got.push_back(reg(i, c.priors[i]));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(reg(i, c.priors[i]).data());
    i = (i + 1) % c.priors.size();
  }
  report_errors(state, got);
}

// The map and the per-query points every peer gets.
struct PeerInput {
  std::vector<float> map;
  std::vector<std::vector<float>> points;
};

[[maybe_unused]] const PeerInput& peer_input() {
  static PeerInput in = [] {
    const RegistrationCases& c = registration_cases();
    PeerInput p;
    p.map = local_map("reference", c.params).map();
    for (const auto& scan : c.queries.scans) p.points.push_back(choose_registration_points(c.params.scan, c.params.registration.points, scan).xyz);
    return p;
  }();
  return in;
}

// Peers search correspondences as far as esoc-lam's distance may grow (two
// voxel sides) and iterate at most 30 times (esoc-lam: 10).
[[maybe_unused]] constexpr double kPeerDistance = 0.2;
[[maybe_unused]] constexpr int kPeerIterations = 30;

#ifdef ESOC_HAVE_PCL
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr pcl_cloud(const std::vector<float>& xyz) {
  auto c = pcl::make_shared<Cloud>();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) c->push_back(pcl::PointXYZ(xyz[i], xyz[i + 1], xyz[i + 2]));
  return c;
}

// A PCL registration with its target set once; each call sets the source.
template <class Method>
Register pcl_register(std::shared_ptr<Method> method) {
  const PeerInput& in = peer_input();
  method->setInputTarget(pcl_cloud(in.map));
  auto sources = std::make_shared<std::vector<Cloud::Ptr>>();
  for (const auto& p : in.points) sources->push_back(pcl_cloud(p));
  return [method, sources](std::size_t query, const Pose3& prior) -> Pose3 {
    Cloud out;
    method->setInputSource((*sources)[query]);
    method->align(out, Eigen::Matrix4f(prior.matrix().cast<float>()));
    const Eigen::Matrix4d m = method->getFinalTransformation().template cast<double>();
    return Pose3(m);
  };
}

Register pcl_gicp() {
  auto m = std::make_shared<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
  m->setMaxCorrespondenceDistance(kPeerDistance);
  m->setMaximumIterations(kPeerIterations);
  return pcl_register(m);
}

// Cells of 0.25 m: a room's furniture at 5 m range (PCL's example uses 1 m
// outdoors).
Register pcl_ndt() {
  auto m = std::make_shared<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>>();
  m->setResolution(0.25f);
  m->setStepSize(0.1);
  m->setTransformationEpsilon(1e-4);
  m->setMaximumIterations(kPeerIterations);
  return pcl_register(m);
}
#endif

#ifdef ESOC_HAVE_OPEN3D
namespace o3d = open3d;

std::shared_ptr<o3d::geometry::PointCloud> o3d_cloud(const std::vector<float>& xyz) {
  auto c = std::make_shared<o3d::geometry::PointCloud>();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) c->points_.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  return c;
}

// Target normals from 30 neighbours within 0.3 m, estimated once. Open3D's
// RegistrationICP builds the target's search tree on every call: that is
// its API's per-scan cost.
Register open3d_point_to_plane() {
  const PeerInput& in = peer_input();
  auto target = o3d_cloud(in.map);
  target->EstimateNormals(o3d::geometry::KDTreeSearchParamHybrid(0.3, 30));
  auto sources = std::make_shared<std::vector<std::shared_ptr<o3d::geometry::PointCloud>>>();
  for (const auto& p : in.points) sources->push_back(o3d_cloud(p));
  return [target, sources](std::size_t query, const Pose3& prior) {
    const auto r = o3d::pipelines::registration::RegistrationICP(
        *(*sources)[query], *target, kPeerDistance, prior.matrix(),
        o3d::pipelines::registration::TransformationEstimationPointToPlane(),
        o3d::pipelines::registration::ICPConvergenceCriteria(1e-6, 1e-6, kPeerIterations));
    return Pose3(r.transformation_);
  };
}
#endif

}  // namespace

void register_registration_benchmarks() {
  benchmark::RegisterBenchmark("registration/prior", priors)->Iterations(1);
  for (const char* backend : {"reference", "opencl"}) {
    const std::string name = std::string("registration/esoc/") + backend;
    benchmark::RegisterBenchmark(name.c_str(), esoc_align, backend,
                                 default_registration_degeneracy(OdometryDrift::Planar))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((name + kLowDegeneracyName).c_str(), esoc_align, backend, kLowDegeneracy)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("registered_scan/hash/") + backend).c_str(), esoc_registered_step,
                                 backend)
        ->Unit(benchmark::kMillisecond);
  }
#ifdef ESOC_HAVE_PCL
  benchmark::RegisterBenchmark("registration/peer/pcl_gicp", peer, pcl_gicp)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("registration/peer/pcl_ndt", peer, pcl_ndt)->Unit(benchmark::kMillisecond);
#endif
#ifdef ESOC_HAVE_OPEN3D
  benchmark::RegisterBenchmark("registration/peer/open3d_point_to_plane", peer, open3d_point_to_plane)
      ->Unit(benchmark::kMillisecond);
#endif
}

}  // namespace esoc::bench
