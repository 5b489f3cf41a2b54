// Every constant of the paper's pipeline, with its default (docs/semantics.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/platform.hpp"
#include "generated/esoc_capacities.h"

namespace esoc {

enum class Engine {
  Paper,  // the paper's stages: quadrants, quadratic voxel filter, map in the LiDAR frame
  Hash,   // beyond the paper: a voxel hash in the world frame, linear in the points
};

// Registration keeps the prior when fewer scan points than this (or than
// 5 % of them) find a plane: too little of the scan sees the map, and a
// false correction would carry into every later prior (docs/registration.md,
// "Why the thresholds are what they are").
constexpr std::uint32_t kMinCorrespondences = 200;

// What an odometry's error can be: it decides what of the correction
// registration made at the last keyframe the next prior keeps
// (docs/registration.md, step 1), and the bound on weakly seen directions
// unless one is given (step 7).
enum class OdometryDrift {
  Planar,  // x, y and yaw: wheels and a gyro on a floor, whose height, roll and pitch are right
  SixDof,  // all six: a hand-held sensor's, a visual-inertial odometry's
};

// The bound on weakly seen directions for an odometry's drift. A ground
// robot's, with the floor cut, errs in x, y and yaw, which the walls fix,
// and is right in height, roll and pitch, which only the walls' height
// spread and box tops see (on the simulated loops, solving those too made
// the maps worse). A hand-held sensor errs in all six, and over a
// floor-dominated scene x, y and yaw are the weakly seen ones: it needs a
// bound ten times lower.
constexpr double default_registration_degeneracy(OdometryDrift drift) {
  return drift == OdometryDrift::Planar ? 0.05 : 0.005;
}

// Scan-to-map registration (hash engine; docs/registration.md).
// Motion within a sweep (core/deskew).
enum class Deskew {
  Off,   // the points as the sensor reports them
  Auto,  // from the cloud's per-point times, else from the azimuth order
};

enum class Registration {
  Off,     // the odometry poses as they are
  Planar,  // x, y and yaw aligned; z, roll and pitch as the prior's
  SixDof,  // the full pose aligned
};

// The scope limiter, fixed point, floor cut and capacities: both engines
// (semantics steps 2-3).
struct ScanParams {
  double max_range_m = 2.0;          // scope limiter R (4.2.1)
  double scale = 1000.0;             // fixed-point units per metre (4.3.2: mm)
  double floor_z_m = -0.38;          // floor cut in the LiDAR frame (4.3.2)
  // Every point's elevation is raised by this before anything else: the
  // LiDAR's beams fire that far above the elevations it reports (an
  // intrinsic calibration error; docs/registration.md).
  double elevation_correction_deg = 0.0;
  // The sensor's blind zone and the platform's own body, dropped before the
  // scope limiter (counted): points closer than this (3D range), and points
  // inside this box of the LiDAR frame (min x, y, z then max x, y, z).
  double min_range_m = 0.0;
  bool has_self_box = false;
  std::array<double, 6> self_box{};
  // Motion within a sweep taken out (core/deskew): off for the paper's
  // engine, as the paper has it; the hash engine's default is auto.
  Deskew deskew = Deskew::Off;
  std::uint32_t raw_capacity = ESOC_DEFAULT_RAW_CAP;      // points of one raw scan (device buffer)
  std::uint32_t input_capacity = ESOC_DEFAULT_INPUT_CAP;  // after the scope limiter (4.3)
  std::uint32_t map_capacity = ESOC_DEFAULT_MAP_CAP;      // map points (voxels of the hash engine)

  // The single-precision and fixed-point forms every backend receives.
  float max_range_sq() const;
  float scale_f() const;
  float inv_scale() const;
  std::int32_t floor_fixed() const;
};

// The odometry gate and the revisit rule (4.2.2, semantics step 1).
struct GateParams {
  double translation_m = 0.10;  // a scan runs once it moved this far per axis
  double rotation_deg = 1.0;    // ... or turned this far in yaw
  double revisit_m = 0.10;      // revisit radius per axis
};

// The paper engine's stages only (4.3.3-4.3.5).
struct PaperParams {
  double neighbour_m = 0.100;  // voxel neighbourhood per axis (4.3.3)
  double match_m = 0.035;      // map match tolerance per axis (4.3.4)
  std::uint32_t quadrant_capacity = ESOC_DEFAULT_QUAD_CAP;  // per quadrant
  std::uint32_t voxel_capacity = ESOC_DEFAULT_VOXEL_CAP;    // voxels per quadrant
  bool map_transform_6dof = false;  // map transform: planar (the paper) or the full relative pose

  std::int32_t neighbour_fixed(const ScanParams& scan) const;
  float match_tolerance() const;
};

// The hash engine only (docs/hash-engine.md).
struct HashParams {
  // What carries the LiDAR: auto is guessed from the first scan by
  // resolve_params, and the range, floor cut and odometry drift not given
  // follow it (param_table.hpp).
  Platform platform = Platform::Auto;
  double leaf_m = 0.10;  // voxel side (the paper's 100 mm neighbourhood)
  // A new voxel of fewer points, next to a voxel of the scan with at least
  // this many, is taken for range outliers of that surface and stays out of
  // the map (a lone outlier makes a voxel of its own, off the surface, and
  // the first view stays); sparse voxels with no denser neighbour, far
  // surfaces seen thinly, enter it (docs/hash-engine.md, step 7).
  std::uint32_t min_points = 3;

  float inv_leaf() const;
};

// The hash engine's scan-to-map registration (docs/registration.md).
struct RegistrationParams {
  // Off, or which directions are aligned (the hash engine's default is
  // 6-DoF): at most `points` scan points (every k-th in scope), at most
  // `iterations`, and the correspondence distance (it grows with the
  // priors' errors, up to two voxel sides).
  Registration mode = Registration::Off;
  std::uint32_t points = 2048;
  std::uint32_t iterations = 10;
  double distance_m = 0.10;
  // A direction of the scaled normal equations whose eigenvalue per unit of
  // weight is below a bound is held at the prior (docs/registration.md,
  // step 7); resolve_params takes the drift's unless it is given.
  double degeneracy = default_registration_degeneracy(OdometryDrift::Planar);
  // Without odometry the prior's x, y and yaw are a constant-velocity guess,
  // not a measurement: directions mostly of those take this bound instead.
  // A street fixes a car's length only through poles, parked cars and the
  // ends of blocks, weakly: held at 0.05, the guess never learns the car
  // sped up. Height, roll and pitch keep the bound above: a ground vehicle's
  // change little, and the guess keeps them.
  double degeneracy_no_odometry = 0.005;
  // An odometry step longer than this between two scans is a reset or a
  // fault, not motion: the prior ignores it for that scan (counted). Where
  // the scans' times are known, a step within `max_speed_mps` times the time
  // between them is motion however long (a car at 10 m/s steps 1 m a scan,
  // 4 m over three frames a driver dropped).
  double odometry_jump_m = 1.0;
  double max_speed_mps = 3.0;  // a ground robot's or a walker's; a car's per --platform
  // With planar drift (a ground robot's) the prior keeps the odometry's own
  // height, roll and pitch, and the last keyframe's correction in x, y and
  // yaw alone: what registration got wrong in the others, where a scan sees
  // them weakly, does not pass from keyframe to keyframe.
  OdometryDrift odometry_drift = OdometryDrift::Planar;
  // With planar drift, how far the odometry's roll and pitch may be off
  // (a standard error, degrees; its height by as much as that tilt moves a
  // point at the scan's RMS range): where a scan sees them too weakly to
  // solve alone, they are weighed against it, not held (docs/registration.md,
  // step 7). 0 holds them.
  double odometry_tilt_error_deg = 0.1;
  // How far the odometry may be off, relative to the distance driven and
  // the angle turned since the keyframe its prior counts from (a
  // TurtleBot's: 2 % wheel scale, 3 % gyro scale): the correspondence
  // distance covers it, and beyond the search's reach the coarse levels
  // look first.
  double odometry_error = 0.03;
};

// Every parameter of a run, by concern; each module takes the groups it
// reads (the gate its own, registration the scan's, the hash engine's and
// its own). resolve_params (param_table.hpp) makes a run's.
struct Params {
  Engine engine = Engine::Paper;
  ScanParams scan;
  GateParams gate;
  PaperParams paper;
  HashParams hash;
  RegistrationParams registration;

  // Throws std::invalid_argument naming the offending field.
  void validate() const;

  // Hash engine tables, powers of two: the scan table above the input
  // capacity (n points make at most n voxels), the map table at least twice
  // the map capacity (load at most 1/2), so that linear probing always ends.
  std::uint32_t hash_scan_slots() const;
  std::uint32_t hash_map_slots() const;
};

// The hash engine's capacities when none are given (no decimation of a raw
// scan, and a map of 2^21 voxels: 144 MiB of tables), and 6-DoF registration.
Params hash_engine_defaults(Params p);

// The hash engine's voxel side at `max_range_m` when none is given: sparser
// returns far out take larger voxels, a hundredth of the range (KISS-ICP's
// rule), not below the default (0.3 m at 30 m; 0.1 m within 10 m).
double default_hash_leaf_m(double max_range_m);

}  // namespace esoc
