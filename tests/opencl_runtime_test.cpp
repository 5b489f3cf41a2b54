// The OpenCL runtime wrapper: readable errors, build logs, device choice.
#include <algorithm>
#include <gtest/gtest.h>

#include "opencl/cl_device.hpp"
#include "opencl/cl_runtime.hpp"

namespace esoc::cl_runtime {
namespace {

TEST(OpenClRuntime, ErrorCodesHaveTheirNames) {
  EXPECT_STREQ(error_name(CL_OUT_OF_RESOURCES), "CL_OUT_OF_RESOURCES");
  EXPECT_STREQ(error_name(CL_INVALID_KERNEL_ARGS), "CL_INVALID_KERNEL_ARGS");
  EXPECT_STREQ(error_name(-12345), "unknown OpenCL error");
}

TEST(OpenClRuntime, EmptyMatchChoosesTheFirstDeviceAndNamesItsPlatform) {
  const auto all = list_devices();
  ASSERT_FALSE(all.empty());
  const DeviceEntry d = choose_device("");
  EXPECT_EQ(d.device_name, all.front().device_name);
  EXPECT_EQ(choose_device("PORTABLE computing").platform_name, d.platform_name);  // case-insensitive
}

TEST(OpenClRuntime, FailedBuildCarriesTheBuildLog) {
  const DeviceEntry d = choose_device("");
  const cl::Context context(d.device);
  try {
    build_program(context, d.device, "__kernel void broken(void) { not_a_function(1); }", "-cl-std=CL1.2");
    FAIL() << "the build succeeded";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos) << what;
    EXPECT_NE(what.find("build log:"), std::string::npos) << what;
    EXPECT_NE(what.find("not_a_function"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace esoc::cl_runtime

namespace esoc::test {
namespace {

// Every point count a scan can have launches hash_points in one of the few
// sizes the warm-up compiled: a scan of a new size compiles nothing.
TEST(OpenClRuntime, EveryPointCountUpToTheRawCapacityLaunchesInAWarmedUpSize) {
  const std::size_t capacity = ScanParams{}.raw_capacity;
  const std::vector<std::size_t> sizes = ndrange_sizes(capacity);
  EXPECT_LE(sizes.size(), 8u);
  for (std::size_t n = 0; n <= capacity; ++n) {
    const std::size_t g = ndrange_size(n, capacity);
    ASSERT_GE(g, n);
    ASSERT_EQ(g % kLocalSize, 0u) << n;
    ASSERT_TRUE(std::find(sizes.begin(), sizes.end(), g) != sizes.end()) << n;
  }
  EXPECT_THROW(ndrange_size(capacity + 1, capacity), std::logic_error);
}

}  // namespace
}  // namespace esoc::test
