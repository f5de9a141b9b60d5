// The one place that configures the OpenCL C++ bindings. PoCL's OpenCL C is 1.2, and on bookworm
// CL/opencl.hpp fails to compile with CL_HPP_TARGET_OPENCL_VERSION 300: target 1.2.
#pragma once

#define CL_HPP_TARGET_OPENCL_VERSION 120
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#define CL_HPP_ENABLE_EXCEPTIONS
#include <CL/opencl.hpp>
