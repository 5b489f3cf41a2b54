// The OpenCL runtime wrapper: readable errors, build logs, device choice.
#include <gtest/gtest.h>

#include "cl_runtime.hpp"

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
