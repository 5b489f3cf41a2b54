#include "core/param_table.hpp"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/sensor_crop.hpp"

namespace esoc {

std::string exact_text(double v) {
  char buf[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {

double to_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument("expected a number, found '" + text + "'");
  return v;
}

std::uint32_t to_count(const std::string& text) {
  const double v = to_number(text);
  if (v < 0 || v != std::floor(v) || v > 4294967295.0)
    throw std::invalid_argument("expected a whole number from 0 to 2^32 - 1, found '" + text + "'");
  return static_cast<std::uint32_t>(v);
}

// One row per parameter; the member is named once, in the two conversions.
#define ESOC_NUMBER(flag, group, metavar, member, help)                                   \
  ParamField{flag, ParamGroup::group, metavar, help, true,                                 \
             [](const Params& p) { return exact_text(p.member); },                         \
             [](Params& p, const std::string& t) { p.member = to_number(t); }}
#define ESOC_COUNT(flag, group, metavar, member, help)                                    \
  ParamField{flag, ParamGroup::group, metavar, help, true,                                 \
             [](const Params& p) { return std::to_string(p.member); },                     \
             [](Params& p, const std::string& t) { p.member = to_count(t); }}

// The ground robot's floor cut: 2 cm above the ground under the sensor, to
// the centimetre (the paper's TurtleBot, 0.40 m up: -0.38).
constexpr double kFloorAboveGround = 0.02;
// The blind zone of a sensor on a car or in a hand: its own roof and
// bonnet return within about 2.5 m of a roof LiDAR, a walker's body within
// one, and they move with it. A tenth of the range, at most this.
constexpr double kMaxMinRange = 3.0;
// A car's fastest plausible speed (a motorway's 150 km/h); a ground robot's
// and a walker's is the table's 3 m/s.
constexpr double kCarMaxSpeed = 42.0;

// The hash engine's defaults that follow the platform (resolve_params).
template <typename Given>
void follow_platform(Params& p, const Given& given, const std::vector<float>* first_scan, PlatformGuess* guess) {
  std::optional<PlatformGuess> seen;
  if (first_scan) {
    std::vector<float> xyz = *first_scan;
    prepare_scan(xyz, p.scan);  // as the pipeline will see it
    seen = guess_platform(xyz);
    if (guess) *guess = *seen;
    if (p.hash.platform == Platform::Auto) p.hash.platform = seen->platform;
    if (!given("range")) p.scan.max_range_m = seen->range_m;
  }
  if (p.hash.platform == Platform::Auto) return;  // nothing known: the table's defaults
  if (!given("floor")) {
    if (p.hash.platform != Platform::Ground) p.scan.floor_z_m = -p.scan.max_range_m;  // no cut within scope
    else if (seen && seen->ground_found)
      p.scan.floor_z_m = -std::round((seen->ground_height_m - kFloorAboveGround) * 100) / 100;
  }
  if (!given("max-speed")) p.registration.max_speed_mps = p.hash.platform == Platform::Car ? kCarMaxSpeed : 3.0;
  if (!given("odometry-drift"))
    p.registration.odometry_drift = p.hash.platform == Platform::Handheld ? OdometryDrift::SixDof : OdometryDrift::Planar;
  if (!given("min-range") && p.hash.platform != Platform::Ground && !p.scan.has_self_box)
    p.scan.min_range_m = std::min(kMaxMinRange, p.scan.max_range_m / 10);
}

}  // namespace

const std::vector<ParamField>& param_fields() {
  // The bound a hand-held odometry takes, from its one source.
  static const std::string degeneracy_help =
      "directions seen less than this (eigenvalue per unit weight) keep the prior's value; " +
      exact_text(default_registration_degeneracy(OdometryDrift::SixDof)) + " with --odometry-drift 6dof";
  static const std::vector<ParamField> fields = {
      {"engine", ParamGroup::Engine, "paper|hash",
       "the paper's stages (LiDAR-frame map) or a world-frame voxel hash, linear in the points",
       false, [](const Params& p) { return std::string(p.engine == Engine::Hash ? "hash" : "paper"); },
       [](Params& p, const std::string& t) {
         if (t != "paper" && t != "hash") throw std::invalid_argument("expected paper or hash, found '" + t + "'");
         p = engine_defaults(t == "hash" ? Engine::Hash : Engine::Paper);
       }},
      ESOC_NUMBER("gate-translation", Gate, "M", gate.translation_m, "a scan runs once it moved this far on x or y"),
      ESOC_NUMBER("gate-rotation", Gate, "DEG", gate.rotation_deg, "... or turned this far"),
      ESOC_NUMBER("revisit", Gate, "M", gate.revisit_m, "within this of an integrated position per axis: a revisit"),
      ESOC_NUMBER("range", Scan, "M", scan.max_range_m, "scope limiter: keep points within this 3D range (hash engine: from the first scan, --platform)"),
      ESOC_NUMBER("scale", Scan, "UNITS_PER_M", scan.scale, "fixed-point units per metre"),
      ESOC_NUMBER("floor", Scan, "Z_M", scan.floor_z_m, "drop points below this height in the LiDAR frame (hash engine: per --platform)"),
      ESOC_NUMBER("elevation-correction", Scan, "DEG", scan.elevation_correction_deg,
                  "raise every point's elevation by this: the LiDAR's beams fire that far above what it "
                  "reports (KITTI's HDL-64E: 0.205)"),
      ESOC_NUMBER("min-range", Scan, "M", scan.min_range_m,
                  "blind zone: drop points closer than this (3D range) before anything else"),
      {"self-box", ParamGroup::Scan, "X0,Y0,Z0,X1,Y1,Z1",
       "drop points inside this LiDAR-frame box (the platform's own body, metres), or none", false,
       [](const Params& p) {
         if (!p.scan.has_self_box) return std::string("none");
         std::string out;
         for (const double v : p.scan.self_box) out += (out.empty() ? "" : ",") + exact_text(v);
         return out;
       },
       [](Params& p, const std::string& t) {
         if (t == "none") {
           p.scan.has_self_box = false;
           return;
         }
         std::vector<std::string> parts;
         std::size_t at = 0;
         for (std::size_t end; (end = t.find(',', at)) != std::string::npos; at = end + 1)
           parts.push_back(t.substr(at, end - at));
         parts.push_back(t.substr(at));
         if (parts.size() != 6)
           throw std::invalid_argument("expected six numbers x0,y0,z0,x1,y1,z1 or none, found '" + t + "'");
         std::array<double, 6> box{};
         for (std::size_t k = 0; k < 6; ++k) box[k] = to_number(parts[k]);
         p.scan.self_box = box;
         p.scan.has_self_box = true;
       }},
      {"deskew", ParamGroup::Scan, "auto|off",
       "take out the motion within each sweep: from the cloud's per-point times, else from the azimuth order "
       "(hash engine: auto)",
       false, [](const Params& p) { return std::string(p.scan.deskew == Deskew::Auto ? "auto" : "off"); },
       [](Params& p, const std::string& t) {
         if (t != "auto" && t != "off") throw std::invalid_argument("expected auto or off, found '" + t + "'");
         p.scan.deskew = t == "auto" ? Deskew::Auto : Deskew::Off;
       }},
      ESOC_COUNT("raw-capacity", Scan, "N", scan.raw_capacity, "points of one raw scan (a larger scan is an error)"),
      ESOC_COUNT("input-capacity", Scan, "N", scan.input_capacity, "points after the scope limiter (every k-th beyond)"),
      ESOC_COUNT("map-capacity", Scan, "N", scan.map_capacity, "map points (voxels of the hash engine)"),
      ESOC_NUMBER("neighbour", Paper, "M", paper.neighbour_m, "voxel filter neighbourhood per axis"),
      ESOC_NUMBER("match", Paper, "M", paper.match_m, "map update match tolerance per axis"),
      ESOC_COUNT("quadrant-capacity", Paper, "N", paper.quadrant_capacity, "points per quadrant"),
      ESOC_COUNT("voxel-capacity", Paper, "N", paper.voxel_capacity, "voxels per quadrant"),
      {"map-transform", ParamGroup::Paper, "planar|6dof",
       "map transform: planar (the paper) or the full relative pose (tilted sensors)", false,
       [](const Params& p) { return std::string(p.paper.map_transform_6dof ? "6dof" : "planar"); },
       [](Params& p, const std::string& t) {
         if (t != "planar" && t != "6dof") throw std::invalid_argument("expected planar or 6dof, found '" + t + "'");
         p.paper.map_transform_6dof = t == "6dof";
       }},
      {"platform", ParamGroup::Hash, "auto|ground|car|handheld",
       "what carries the LiDAR (auto: guessed from the first scan); the range, floor cut and odometry drift not "
       "given follow it", false, [](const Params& p) { return std::string(platform_name(p.hash.platform)); },
       [](Params& p, const std::string& t) {
         for (const Platform k : {Platform::Auto, Platform::Ground, Platform::Car, Platform::Handheld})
           if (t == platform_name(k)) {
             p.hash.platform = k;
             return;
           }
         throw std::invalid_argument("expected auto, ground, car or handheld, found '" + t + "'");
       }},
      ESOC_NUMBER("leaf", Hash, "M", hash.leaf_m, "voxel side; beyond 10 m of range, range / 100 unless given"),
      ESOC_COUNT("min-points", Hash, "N", hash.min_points,
                 "a new voxel of fewer points next to one of at least N is taken for range outliers"),
      {"registration", ParamGroup::Registration, "off|planar|6dof",
       "align each scan to the map: not at all, x/y/yaw (ground robots), or the full pose", false,
       [](const Params& p) {
         return std::string(p.registration.mode == Registration::Off      ? "off"
                            : p.registration.mode == Registration::Planar ? "planar"
                                                                          : "6dof");
       },
       [](Params& p, const std::string& t) {
         if (t != "off" && t != "planar" && t != "6dof")
           throw std::invalid_argument("expected off, planar or 6dof, found '" + t + "'");
         p.registration.mode = t == "off" ? Registration::Off : t == "planar" ? Registration::Planar : Registration::SixDof;
       }},
      ESOC_COUNT("registration-points", Registration, "N", registration.points,
                 "scan points registration aligns (every k-th in scope)"),
      ESOC_COUNT("registration-iterations", Registration, "N", registration.iterations,
                 "most Gauss-Newton iterations per scan"),
      ESOC_NUMBER("registration-distance", Registration, "M", registration.distance_m,
                  "correspondence distance, at least a voxel side; grows with the priors' errors, up to two"),
      ESOC_NUMBER("registration-degeneracy", Registration, "EIG", registration.degeneracy, degeneracy_help.c_str()),
      ESOC_NUMBER("registration-degeneracy-no-odometry", Registration, "EIG", registration.degeneracy_no_odometry,
                  "the same for directions of x, y and yaw without odometry (constant-velocity priors)"),
      ESOC_NUMBER("odometry-jump", Registration, "M", registration.odometry_jump_m,
                  "an odometry step longer than this between scans is ignored by the prior (a reset)"),
      ESOC_NUMBER("max-speed", Registration, "M_PER_S", registration.max_speed_mps,
                  "... unless within this speed over the time between them (hash engine: per --platform)"),
      {"odometry-drift", ParamGroup::Registration, "planar|6dof",
       "what the odometry errs in: x/y/yaw (ground robots; the prior keeps its z/roll/pitch) or all six", false,
       [](const Params& p) { return std::string(p.registration.odometry_drift == OdometryDrift::Planar ? "planar" : "6dof"); },
       [](Params& p, const std::string& t) {
         if (t != "planar" && t != "6dof") throw std::invalid_argument("expected planar or 6dof, found '" + t + "'");
         p.registration.odometry_drift = t == "planar" ? OdometryDrift::Planar : OdometryDrift::SixDof;
       }},
      ESOC_NUMBER("odometry-error", Registration, "F", registration.odometry_error,
                  "how far the odometry may be off per metre driven and per radian turned since the last keyframe "
                  "(times the scan's RMS range); the search follows it"),
      ESOC_NUMBER("odometry-tilt-error", Registration, "DEG", registration.odometry_tilt_error_deg,
                  "with planar drift: how far the odometry's roll and pitch (and so its z) may be off; weakly "
                  "seen, they are weighed against it (0: held)"),
  };
  return fields;
}

#undef ESOC_NUMBER
#undef ESOC_COUNT

const ParamField* find_param(const std::string& name) {
  for (const ParamField& f : param_fields())
    if (name == f.name) return &f;
  return nullptr;
}

const char* group_name(ParamGroup g) {
  switch (g) {
    case ParamGroup::Engine: return "engine";
    case ParamGroup::Gate: return "gate";
    case ParamGroup::Scan: return "scan";
    case ParamGroup::Paper: return "paper engine";
    case ParamGroup::Hash: return "hash engine";
    case ParamGroup::Registration: return "registration";
  }
  return "?";
}

bool engine_uses(Engine engine, ParamGroup group) {
  if (group == ParamGroup::Paper) return engine == Engine::Paper;
  if (group == ParamGroup::Hash || group == ParamGroup::Registration) return engine == Engine::Hash;
  return true;
}

Params engine_defaults(Engine engine) { return engine == Engine::Hash ? hash_engine_defaults(Params{}) : Params{}; }

Params resolve_params(const std::vector<ParamSetting>& settings, const std::vector<float>* first_scan,
                      PlatformGuess* guess) {
  const auto& fields = param_fields();
  auto set = [](Params& p, const ParamField& f, const std::string& text) {
    try {
      f.set(p, text);
    } catch (const std::invalid_argument& e) {
      throw ParamError(std::string("--") + f.name + ": " + e.what());
    }
  };
  auto given = [&](const char* name) {
    return std::any_of(settings.begin(), settings.end(), [&](const ParamSetting& s) { return s.name == name; });
  };
  Params p;
  for (const ParamSetting& s : settings)
    if (!find_param(s.name)) throw ParamError("--" + s.name + ": not a parameter");
  set(p, fields.front(), "paper");
  for (const ParamSetting& s : settings)
    if (s.name == fields.front().name) set(p, fields.front(), s.text);
  for (const ParamSetting& s : settings) {
    const ParamField& f = *find_param(s.name);
    if (f.group == ParamGroup::Engine) continue;
    if (!engine_uses(p.engine, f.group))
      throw ParamError(std::string("--") + f.name + " is a " + group_name(f.group) + " parameter; --engine " +
                       fields.front().get(p) + " does not use it");
    set(p, f, s.text);
  }
  if (p.engine == Engine::Hash) follow_platform(p, given, first_scan, guess);
  if (p.engine == Engine::Hash && !given("leaf")) p.hash.leaf_m = default_hash_leaf_m(p.scan.max_range_m);
  if (p.engine == Engine::Hash && !given("registration-degeneracy"))
    p.registration.degeneracy = default_registration_degeneracy(p.registration.odometry_drift);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw ParamError(e.what());
  }
  return p;
}

}  // namespace esoc
