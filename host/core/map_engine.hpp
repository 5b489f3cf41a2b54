// An engine: the stage order of one way of mapping a triggered scan, over its
// own backend. The pipeline runs the gate and hands each triggered scan to
// its engine.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/backend.hpp"
#include "core/gate.hpp"
#include "core/pose.hpp"

namespace esoc {

enum class Frame { World, Lidar };

// Where a triggered scan was taken, against the map's frame before it.
struct ScanPose {
  Pose3 pose;           // the scan's full pose
  Pose3 map_pose;       // the last triggered scan's (the map's frame); the scan's own at init
  PlanarPose planar;    // the scan's planar pose
  PlanarPose map_planar;
};

class MapEngine {
 public:
  virtual ~MapEngine() = default;
  virtual std::string describe() const = 0;
  // Enqueues the stages for a triggered scan (init, integrated or revisit).
  virtual void run(Outcome outcome, const std::vector<float>& xyz, const ScanPose& at) = 0;
  // Waits for the stages; the counters and, if asked, stage times.
  virtual Counters finish(StageTimes* times) = 0;
  // The map (packed xyz) in `frame`; `map_pose` is the last triggered scan's.
  virtual std::vector<float> map(Frame frame, const Pose3& map_pose) = 0;
  // Empties the map, when the engine can: false when it cannot.
  virtual bool restart() { return false; }
};

// Points of a map (packed xyz) under a rigid transform, in double.
std::vector<float> transform_points(const std::vector<float>& xyz, const Pose3& pose);

}  // namespace esoc
