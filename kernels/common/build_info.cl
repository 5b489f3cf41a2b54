/* The capacities a program was built with, so that the host can refuse a
 * precompiled binary (.aocx) whose buffers do not match its parameters, and
 * the run of points a hash_points work-item decides, which sets its launch. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void build_info(__global uint *restrict out) {
  out[0] = ESOC_INPUT_CAP;
  out[1] = ESOC_QUAD_CAP;
  out[2] = ESOC_VOXEL_CAP;
  out[3] = ESOC_MAP_CAP;
  out[4] = ESOC_POINTS_PER_ITEM;
}
