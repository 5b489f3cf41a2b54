# The two OpenCL programs, each embedded in the host as one expanded source
# string: the paper engine's (kernels/paper/) and the hash engine's
# (kernels/hash/), sharing the per-point headers of kernels/common/.
set(ESOC_COMMON_KERNEL_SOURCES
  common/build_info.cl
  common/esoc_compat.h
  common/esoc_counters.h
  common/esoc_hash.h
  common/esoc_kernel.h
  common/esoc_point.h
  common/esoc_register.h)
set(ESOC_PAPER_KERNEL_SOURCES
  paper/paper.cl
  paper/scope_limit.cl
  paper/quadrant_scatter.cl
  paper/voxel_filter.cl
  paper/map_init.cl
  paper/map_transform.cl
  paper/map_transform_rigid.cl
  paper/map_update.cl
  ${ESOC_COMMON_KERNEL_SOURCES})
set(ESOC_HASH_KERNEL_SOURCES
  hash/hash.cl
  hash/hash_points.cl
  hash/hash_scan.cl
  hash/hash_merge.cl
  hash/hash_refit.cl
  hash/register.cl
  ${ESOC_COMMON_KERNEL_SOURCES})
list(TRANSFORM ESOC_PAPER_KERNEL_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
list(TRANSFORM ESOC_HASH_KERNEL_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
# For board/de1soc's aoc targets.
set(ESOC_PAPER_KERNEL_SOURCES ${ESOC_PAPER_KERNEL_SOURCES} PARENT_SCOPE)
set(ESOC_HASH_KERNEL_SOURCES ${ESOC_HASH_KERNEL_SOURCES} PARENT_SCOPE)

# program: paper or hash; the C++ symbol is esoc_<program>_cl_source.
function(esoc_embed_program program sources)
  set(embedded "${CMAKE_CURRENT_BINARY_DIR}/esoc_${program}_cl.cpp")
  add_custom_command(
    OUTPUT "${embedded}"
    COMMAND "${CMAKE_COMMAND}"
      -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${program}/${program}.cl
      -DOUTPUT=${embedded}
      -DSYMBOL=esoc_${program}_cl_source
      "-DINCLUDE_DIRS=${CMAKE_CURRENT_SOURCE_DIR}|${CMAKE_CURRENT_SOURCE_DIR}/common"
      -P "${PROJECT_SOURCE_DIR}/cmake/EmbedOpenCL.cmake"
    DEPENDS ${sources} "${PROJECT_SOURCE_DIR}/cmake/EmbedOpenCL.cmake"
    COMMENT "Embedding the ${program} OpenCL program"
    VERBATIM)
  set(embedded_${program} "${embedded}" PARENT_SCOPE)
endfunction()
esoc_embed_program(paper "${ESOC_PAPER_KERNEL_SOURCES}")
esoc_embed_program(hash "${ESOC_HASH_KERNEL_SOURCES}")
add_library(esoc_kernel_source STATIC "${embedded_paper}" "${embedded_hash}")
add_library(esoc::kernel_source ALIAS esoc_kernel_source)

# The per-point headers, shared by the kernels and the CPU reference.
add_library(esoc_point_headers INTERFACE)
add_library(esoc::point_headers ALIAS esoc_point_headers)
target_include_directories(esoc_point_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}")
# docs/semantics.md: float work without contraction, so that every backend agrees bit
# for bit (an FMA rounds once where the kernels round twice). Without errno
# from math functions, the rounding to integer (esoc_compat.h) is one
# instruction instead of a libm call.
target_compile_options(esoc_point_headers INTERFACE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off;-fno-math-errno>")
