// One scan at a time (semantics steps 1-8): the motion prior, registration,
// the gate, the engine.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/gate.hpp"
#include "core/map_engine.hpp"
#include "core/pose.hpp"
#include "core/registration/motion_prior.hpp"
#include "core/registration/registrar.hpp"
#include "core/sensor_crop.hpp"

namespace esoc {

struct ScanRecord {
  std::size_t index = 0;
  Outcome outcome = Outcome::Skipped;
  std::uint32_t points_in = 0;
  Counters counters{};     // meaningful for the stages that ran (see outcome)
  StageTimes device_ms{};  // per stage; negative where it did not run
  double latency_ms = 0;   // host wall time: registration, upload, stages, counter read-back
  std::uint32_t map_size = 0;
  Pose3 pose = Pose3::Identity();  // the pose the scan was mapped at (registered, or the odometry's)
  RegistrationResult registration;  // ran: false without registration
};

class Pipeline {
 public:
  // `registrar`: with registration on (params.registration), the registrar
  // on the engine's map; none otherwise. opencl/backend_factory builds both.
  Pipeline(const Params& params, std::unique_ptr<MapEngine> engine, std::unique_ptr<Registrar> registrar = nullptr);

  // Processes one scan (packed xyz, LiDAR frame, as the sensor reports it)
  // with its odometry pose: registered to the map from the motion prior
  // with registration (then the odometry may be missing), taken as it is
  // otherwise.
  // `time_s`: the scan's time (NaN: unknown), for the prior's error model.
  ScanRecord process(std::size_t index, const std::vector<float>& raw, const std::optional<Pose3>& odometry,
                     double time_s = std::numeric_limits<double>::quiet_NaN());

  // The map (packed xyz) in the LiDAR frame of the last triggered scan, or in
  // the world frame through that scan's full pose (semantics step 8).
  std::vector<float> map(Frame frame);

  MapEngine& engine() { return *engine_; }
  bool started() const { return started_; }

 private:
  // The scan with the elevation correction applied and the blind zone and
  // the platform's body dropped (a copy in prepared_, the drops in `crop`),
  // or `raw` itself when there is neither.
  const std::vector<float>& prepared(const std::vector<float>& raw, CropCounts* crop);

  Params params_;
  std::unique_ptr<MapEngine> engine_;
  std::unique_ptr<Registrar> registrar_;  // after the engine: it aligns to the engine's map
  Gate gate_;
  MotionPrior prior_;
  bool started_ = false;
  Pose3 map_pose_ = Pose3::Identity();
  std::uint32_t map_size_ = 0;
  std::vector<float> prepared_;
};

}  // namespace esoc
