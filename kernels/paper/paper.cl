/* The paper engine's program: its stages in one compilation unit, so that
 * aoc builds one .aocx and the host builds one program. */
#include "paper/scope_limit.cl"
#include "paper/quadrant_scatter.cl"
#include "paper/voxel_filter.cl"
#include "paper/map_init.cl"
#include "paper/map_transform.cl"
#include "paper/map_transform_rigid.cl"
#include "paper/map_update.cl"
#include "common/build_info.cl"
