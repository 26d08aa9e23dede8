// The core's error policy (include/afmpc/model/error_policy.hpp): with exceptions a bad setting
// throws the ParameterError of the check, message as always; without (the float core-only build
// and the firmware), afmpc_fault is called with the check's file, line and error expression and
// nothing of the message is formatted.
#include "afmpc/model/error_policy.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/mpc_config.hpp"

// This program's fault handler, in place of the library's weak trap: report and exit with 3.
extern "C" void afmpc_fault(const char* file, int line, const char* expression) noexcept {
  std::fprintf(stderr, "afmpc_fault %s:%d: %s\n", file, line, expression);
  std::_Exit(3);
}

namespace afmpc {
namespace {

#if AFMPC_TEST_CORE_HAS_EXCEPTIONS

TEST(ErrorPolicy, ABadSettingThrowsTheChecksParameterErrorWithItsMessage) {
  QuadrotorParams params;
  params.mass_kg = -1;
  try {
    params.validate();
    FAIL() << "validate() returned";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "mass_kg: got -1 (allowed: > 0 and finite)");
  }
}

TEST(ErrorPolicy, ANestedSettingsFieldCarriesItsPrefix) {
  MpcConfig config;
  config.fuzzy.sigma_rad = 0;
  try {
    config.validate();
    FAIL() << "validate() returned";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "fuzzy.sigma_rad");
  }
}

#else

TEST(ErrorPolicyDeathTest, ABadSettingCallsTheFaultHandlerWithTheChecksExpression) {
  QuadrotorParams params;
  params.mass_kg = -1;
  EXPECT_EXIT(
      params.validate(), testing::ExitedWithCode(3),
      "afmpc_fault quadrotor_params.cpp:[0-9]+: ParameterError\\(field, \"> 0 and finite\", \"got \" \\+ "
      "format_number\\(value\\)\\)");
}

TEST(ErrorPolicyDeathTest, ANestedSettingReachesTheHandlerFromItsOwnCheck) {
  MpcConfig config;
  config.fuzzy.sigma_rad = 0;
  EXPECT_EXIT(config.validate(), testing::ExitedWithCode(3),
              "afmpc_fault fuzzy_config.cpp:[0-9]+: ParameterError\\(\"sigma_rad\"");
}

#endif

TEST(ErrorPolicy, AGoodSettingRaisesNothing) {
  QuadrotorParams::paper().validate();
  MpcConfig().validate();
  SUCCEED();
}

}  // namespace
}  // namespace afmpc
