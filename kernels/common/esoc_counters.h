/* Layout of the per-scan counter block shared by the kernels and the host.
 * Every stage writes its own slots unconditionally, so no stage needs the
 * block cleared first; ESOC_C_MAP_SIZE persists from scan to scan. */
#ifndef ESOC_COUNTERS_H
#define ESOC_COUNTERS_H

#define ESOC_C_POINTS_IN 0     /* points handed to the scope limiter */
#define ESOC_C_NONFINITE 1     /* dropped: NaN or Inf coordinate */
#define ESOC_C_OUT_OF_RANGE 2  /* dropped: 3D range above R */
#define ESOC_C_INPUT_CAP 3     /* dropped: decimated to fit the input capacity */
#define ESOC_C_KEPT 4          /* points written to the input buffer */
#define ESOC_C_FLOOR 5         /* dropped: z below the floor cut */
#define ESOC_C_QUAD_COUNT 6    /* +q, q = 0..3: points in quadrant q */
#define ESOC_C_QUAD_DROP 10    /* +q: dropped, quadrant q full */
#define ESOC_C_VOXEL_COUNT 14  /* +q: voxels emitted for quadrant q */
#define ESOC_C_VOXEL_DROP 18   /* +q: points left when quadrant q hit the voxel capacity */
#define ESOC_C_MAP_SIZE 22     /* points in the map (persistent) */
#define ESOC_C_MAP_MATCHED 23  /* voxels matching a map point (paper: replaced it; hash: already mapped) */
#define ESOC_C_MAP_APPENDED 24 /* voxels appended to the map */
#define ESOC_C_MAP_DROP 25     /* dropped: map full */
#define ESOC_C_KEY_RANGE 26    /* hash engine, dropped: outside the voxel key range */
#define ESOC_C_SCAN_VOXELS 27  /* hash engine: voxels of this scan */
#define ESOC_C_SPARSE 28       /* hash engine, dropped: points of new voxels below the minimum next to a denser one */
#define ESOC_C_REFITS 29       /* hash engine: map planes fitted again after the merge */
#define ESOC_C_BLIND_ZONE 30   /* host, dropped before the scope limiter: closer than the minimum range */
#define ESOC_C_SELF_BOX 31     /* host, dropped before the scope limiter: inside the platform's box */
#define ESOC_C_COUNT 32

/* The scope limiter's slots, as both engines' first stage writes them, into
 * any indexable block (a __global pointer, a host array, an HLS Avalon
 * master): a macro, since OpenCL C has no templates. */
#define ESOC_STORE_SCOPE_COUNTERS(c, n, nonfinite, out_of_range, in_scope, kept) \
  do {                                                                         \
    (c)[ESOC_C_POINTS_IN] = (n);                                               \
    (c)[ESOC_C_NONFINITE] = (nonfinite);                                       \
    (c)[ESOC_C_OUT_OF_RANGE] = (out_of_range);                                 \
    (c)[ESOC_C_INPUT_CAP] = (in_scope) - (kept);                               \
    (c)[ESOC_C_KEPT] = (kept);                                                 \
  } while (0)

#endif /* ESOC_COUNTERS_H */
