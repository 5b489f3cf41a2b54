// Motion within a sweep (docs/deskew.md): a spinning LiDAR on a moving
// platform takes each point from a different pose over its sweep, so the
// scan is smeared (a car at 10 m/s by a metre over a 0.1 s sweep, a robot
// turning at 1 rad/s by 5.7 degrees). Each point is moved to where it is
// seen from the scan's reference pose, under a constant motion over the
// sweep. A point's place in the sweep is its phase: its time from the
// scan's reference time, in units of the step from the last scan to this
// one.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace esoc {

// A spinning LiDAR's sweep: 10 Hz is the default rate of the RS-16, the
// HDL-64E, the Ouster OS1 and the Hesai Pandar.
constexpr double kSweepS = 0.1;
// Scans further apart than this are not one stream's consecutive sweeps
// but keyframes some system chose (the MulRan keyframes are 0.2-1.2 s
// apart), or a thinned recording: their step is a poor guess of the motion
// within one sweep, and a keyframe's poses and points may already be a
// system's own (docs/deskew.md has the MulRan figures). Without point times
// they are taken as they are.
constexpr double kMaxAzimuthStepS = 1.5 * kSweepS;

// How many steps of `step_s` seconds one sweep of azimuth phases spans: a
// sweep lasts kSweepS, or `shortest_step_s` (the shortest step seen) when
// that is shorter (a 20 Hz sensor); 0 when the step is unknown or longer
// than kMaxAzimuthStepS (not deskewed from the azimuth).
double azimuth_steps_per_sweep(double step_s, double shortest_step_s);

// The phases of a spinning LiDAR's points (packed xyz in firing order, one
// sweep a scan) from their azimuths: the sweep starts at the first point's
// azimuth and turns the way the points' order turns; the reference time is
// the middle of the sweep (phases -0.5 to 0.5; a KITTI scan's time is when
// its sensor faces forward, the middle of a sweep cut at the back). Empty
// when the order shows no spin (a cloud sorted otherwise, a solid-state
// pattern): such a scan is not deskewed. Non-finite points get phase 0.
// Into `phases` (reused: a scan's worth of memory is not paged in anew).
void phases_from_azimuth(const std::vector<float>& xyz, std::vector<float>& phases);
inline std::vector<float> phases_from_azimuth(const std::vector<float>& xyz) {
  std::vector<float> phases;
  phases_from_azimuth(xyz, phases);
  return phases;
}

// How far a sweep lasting `sweep_steps` steps of `step` moves a point
// `lever_m` from the sensor, at most: its translation and its rotation's
// arc at that distance.
double smear_m(const Pose3& step, double sweep_steps, double lever_m);

// Moves each point (packed xyz, LiDAR frame) from the pose it was taken at
// to the scan's reference pose: `step` is the sensor's motion from the last
// scan to this one (last_T_this), taken as constant; a point of phase f was
// taken at the reference pose moved by f * scale of that step.
void deskew(std::vector<float>& xyz, const std::vector<float>& phases, const Pose3& step, double scale = 1.0);

}  // namespace esoc
