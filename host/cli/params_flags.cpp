#include "params_flags.hpp"

#include <stdexcept>

namespace esoc::cli {
namespace {

std::uint32_t capacity(Args& args, const char* name, std::uint32_t fallback) {
  const std::uint64_t v = args.count(name, fallback);
  if (v > 0xffffffffu) throw UsageError(std::string("--") + name + ": too large");
  return static_cast<std::uint32_t>(v);
}

}  // namespace

Params read_params(Args& args) {
  const std::string engine = args.text("engine", "paper");
  if (engine != "paper" && engine != "hash")
    throw UsageError("--engine: expected paper or hash, found '" + engine + "'");
  Params p = engine == "hash" ? hash_engine_defaults(Params{}) : Params{};
  p.hash_leaf_m = args.number("leaf", p.hash_leaf_m);
  p.hash_min_points = capacity(args, "min-points", p.hash_min_points);
  p.max_range_m = args.number("range", p.max_range_m);
  p.scale = args.number("scale", p.scale);
  p.floor_z_m = args.number("floor", p.floor_z_m);
  p.neighbour_m = args.number("neighbour", p.neighbour_m);
  p.match_m = args.number("match", p.match_m);
  p.raw_capacity = capacity(args, "raw-capacity", p.raw_capacity);
  p.input_capacity = capacity(args, "input-capacity", p.input_capacity);
  p.quadrant_capacity = capacity(args, "quadrant-capacity", p.quadrant_capacity);
  p.voxel_capacity = capacity(args, "voxel-capacity", p.voxel_capacity);
  p.map_capacity = capacity(args, "map-capacity", p.map_capacity);
  p.gate_translation_m = args.number("gate-translation", p.gate_translation_m);
  p.gate_rotation_deg = args.number("gate-rotation", p.gate_rotation_deg);
  p.revisit_m = args.number("revisit", p.revisit_m);
  const std::string transform = args.text("transform", "planar");
  if (transform != "planar" && transform != "6dof")
    throw UsageError("--transform: expected planar or 6dof, found '" + transform + "'");
  p.six_dof = transform == "6dof";
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return p;
}

}  // namespace esoc::cli
