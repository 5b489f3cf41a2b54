/* The hash engine's program (beyond the paper): the per-point decisions, the
 * scan's voxel sums and the merge into the world-frame map table. */
#include "hash/hash_points.cl"
#include "hash/hash_scan.cl"
#include "hash/hash_merge.cl"
#include "common/build_info.cl"
