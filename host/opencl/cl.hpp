// The one place the OpenCL C++ bindings are configured (docs/semantics.md: exceptions,
// target and minimum version 1.2, the Intel FPGA runtime's level).
#pragma once

#define CL_HPP_ENABLE_EXCEPTIONS
#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#include <CL/opencl.hpp>
