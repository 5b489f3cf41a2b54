/* The hash engine's program (beyond the paper): the per-point decisions, the
 * scan's voxel sums, the merge into the world-frame map table, the planes of
 * the map and scan-to-map registration. */
#include "hash/hash_points.cl"
#include "hash/hash_scan.cl"
#include "hash/hash_merge.cl"
#include "hash/hash_refit.cl"
#include "hash/register.cl"
#include "common/build_info.cl"
