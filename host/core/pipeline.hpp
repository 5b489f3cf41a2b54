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
#include "core/sweep_deskew.hpp"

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
  Deskewed deskewed = Deskewed::No;
  // Without registration: the odometry stepped further and faster than the
  // platform can (a pose file's fault, a reset); the scan is mapped as given.
  bool implausible_step = false;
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
  // `time_s`: the scan's time (NaN: unknown), for the prior's error model
  // and the deskew. `point_times`: each point's time from `time_s`
  // (seconds), when the cloud carries them.
  ScanRecord process(std::size_t index, const std::vector<float>& raw, const std::optional<Pose3>& odometry,
                     double time_s = std::numeric_limits<double>::quiet_NaN(),
                     const std::vector<float>* point_times = nullptr);

  // The map (packed xyz) in the LiDAR frame of the last triggered scan, or in
  // the world frame through that scan's full pose (semantics step 8).
  std::vector<float> map(Frame frame);

  MapEngine& engine() { return *engine_; }
  bool started() const { return started_; }

 private:
  // The sensor's motion from the last scan to this one, as the odometry
  // (or, without it, the prior) has it; none when it is unknown.
  std::optional<Pose3> step_to(const Prior& prior, const std::optional<Pose3>& odometry) const;

  Params params_;
  std::unique_ptr<MapEngine> engine_;
  std::unique_ptr<Registrar> registrar_;  // after the engine: it aligns to the engine's map
  Gate gate_;
  MotionPrior prior_;
  bool started_ = false;
  Pose3 map_pose_ = Pose3::Identity();
  std::uint32_t map_size_ = 0;
  SweepDeskew sweep_;
  std::optional<Pose3> last_odometry_;  // the last scan's: its step to the next without registration
  double last_time_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace esoc
