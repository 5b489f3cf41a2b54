// What carries the LiDAR, guessed from a scan (docs/cli.md, "Defaults that
// follow the platform"): the ground plane below the sensor, its height and
// its tilt in the LiDAR frame, and the range the scan's returns span. The
// hash engine's range, floor cut and odometry drift follow from it.
#pragma once

#include <vector>

namespace esoc {

enum class Platform {
  Auto,      // guessed from the first scan
  Ground,    // a robot on a floor: a level sensor under 1 m up (the paper's TurtleBot)
  Car,       // a level sensor 1 m or more over the road
  Handheld,  // a tilted sensor, or no ground found
};

const char* platform_name(Platform p);

struct PlatformGuess {
  Platform platform = Platform::Handheld;
  bool ground_found = false;
  double ground_height_m = 0;  // the sensor's height over the ground plane
  double tilt_deg = 0;         // the ground plane's normal against the LiDAR's z axis
  // Half again the range within which nine tenths of the finite returns
  // lie, in whole metres, from 5 to 30.
  double range_m = 5;
};

// From one scan (packed xyz, LiDAR frame). Deterministic: the same scan
// gives the same guess on every machine.
PlatformGuess guess_platform(const std::vector<float>& xyz);

}  // namespace esoc
