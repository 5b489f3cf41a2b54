/* The eSoC-SLAM program: every stage in one compilation unit, so that aoc
 * builds one .aocx and the host builds one program. */
#include "scope_limit.cl"
#include "quadrant_scatter.cl"
#include "voxel_filter.cl"
#include "map_init.cl"
#include "map_transform.cl"
#include "map_transform_rigid.cl"
#include "map_update.cl"
#include "build_info.cl"
#include "hash_points.cl"
#include "hash_scan.cl"
#include "hash_merge.cl"
