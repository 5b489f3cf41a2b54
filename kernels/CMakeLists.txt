# The OpenCL program, embedded in the host as one expanded source string.
set(ESOC_KERNEL_SOURCES
  esoc_lam.cl
  build_info.cl
  hash_merge.cl
  hash_points.cl
  hash_scan.cl
  scope_limit.cl
  quadrant_scatter.cl
  voxel_filter.cl
  map_init.cl
  map_transform.cl
  map_transform_rigid.cl
  map_update.cl
  common/esoc_compat.h
  common/esoc_counters.h
  common/esoc_hash.h
  common/esoc_kernel.h
  common/esoc_point.h)
list(TRANSFORM ESOC_KERNEL_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(ESOC_KERNEL_SOURCES ${ESOC_KERNEL_SOURCES} PARENT_SCOPE)  # for board/de1soc

set(embedded "${CMAKE_CURRENT_BINARY_DIR}/esoc_lam_cl.cpp")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND "${CMAKE_COMMAND}"
    -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/esoc_lam.cl
    -DOUTPUT=${embedded}
    -DSYMBOL=esoc_lam_cl_source
    "-DINCLUDE_DIRS=${CMAKE_CURRENT_SOURCE_DIR}|${CMAKE_CURRENT_SOURCE_DIR}/common"
    -P "${PROJECT_SOURCE_DIR}/cmake/EmbedOpenCL.cmake"
  DEPENDS ${ESOC_KERNEL_SOURCES} "${PROJECT_SOURCE_DIR}/cmake/EmbedOpenCL.cmake"
  COMMENT "Embedding the OpenCL program"
  VERBATIM)
add_library(esoc_kernel_source STATIC "${embedded}")
add_library(esoc::kernel_source ALIAS esoc_kernel_source)

# The per-point headers, shared by the kernels and the CPU reference.
add_library(esoc_point_headers INTERFACE)
add_library(esoc::point_headers ALIAS esoc_point_headers)
target_include_directories(esoc_point_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/common")
# docs/semantics.md: float work without contraction, so that every backend agrees bit
# for bit (an FMA rounds once where the kernels round twice). Without errno
# from math functions, the rounding to integer (esoc_compat.h) is one
# instruction instead of a libm call.
target_compile_options(esoc_point_headers INTERFACE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off;-fno-math-errno>")
