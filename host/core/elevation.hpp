// A spinning LiDAR's elevation-angle error, corrected on its points. Each
// point is turned in its vertical plane (through the sensor's z axis) by the
// correction, keeping its range and azimuth: a sensor whose beams fire above
// the elevations it reports gives a scene bent into a shallow bowl (the road
// at range r lies r tan(error) too low), which registration follows down,
// scan by scan (docs/registration.md, "A sensor's elevation error").
#pragma once

#include <vector>

namespace esoc {

// Raises every point's elevation by `deg` (packed xyz, the LiDAR frame).
// Points on the z axis and points with a non-finite coordinate keep their
// values; 0 leaves the points as they are.
void correct_elevation(std::vector<float>& xyz, double deg);

}  // namespace esoc
