// Bad numbers never reach "internal error" (exit 1). A value out of its documented
// range, a reference beyond the Euler singularity, a dropped required key and a design that fails
// numerically on settings each in range all exit with code 2 and one exact message, and write
// nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_fixture.hpp"

namespace {

using afmpc::cli_test::CliFixture;
using afmpc::cli_test::read_text;
namespace fs = std::filesystem;

class ValidationCli : public CliFixture {
 protected:
  /// `afmpc run FILE --out out` in the scratch folder: exit code 2, exactly `expected` on
  /// stderr, and no output folder.
  void expect_rejected(const std::string& file, const std::string& expected) {
    const auto outcome = run("run " + file + " --out out");
    EXPECT_EQ(outcome.exit_code, 2) << file;
    EXPECT_EQ(outcome.err, expected) << file;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << file << ": the output folder was created";
  }
};

TEST_F(ValidationCli, HugeOutputWeightIsOutOfItsRangeNotAnInternalError) {
  write("weight.yaml", "name: t\nduration_s: 1\ncontrollers: [pid, do-afmpc]\nmpc: {output_weight: 1e308}\n");
  expect_rejected(
      "weight.yaml",
      "afmpc: weight.yaml:4:22: mpc.output_weight: got 1e+308 (allowed: in [1e-6, 1e6] (weight ratios "
      "beyond 1e12 defeat the design)) (controller 'do-afmpc')\n");
}

TEST_F(ValidationCli, ThetaReferenceBeyondTheSingularityIsRejectedLikeTheInitialState) {
  write("theta.yaml", "name: t\nduration_s: 1\ncontrollers: [pid]\nreference: {theta: 2.0}\n");
  expect_rejected(
      "theta.yaml",
      "afmpc: theta.yaml:4:20: reference.theta: theta can reach 2 (allowed: |theta| < 1.5 rad (the "
      "Euler-angle model is singular at pi/2))\n");
  write("sine.yaml",
        "name: t\nduration_s: 10\ncontrollers: [pid]\nreference: {theta: {sine: {amplitude: 2, frequency_hz: "
        "0.5}}}\n");
  expect_rejected(
      "sine.yaml",
      "afmpc: sine.yaml:4:20: reference.theta: theta can reach 2 (allowed: |theta| < 1.5 rad (the "
      "Euler-angle model is singular at pi/2))\n");
}

TEST_F(ValidationCli, ShippedScenarioWithoutItsDurationNamesTheMissingKey) {
  const std::string e2 = read_text(fs::path(AFMPC_SOURCE_DIR) / "scenarios" / "e2_tracking.yaml");
  const std::size_t line = e2.find("\nduration_s:");
  ASSERT_NE(line, std::string::npos);
  write("e2.yaml", e2.substr(0, line + 1) + e2.substr(e2.find('\n', line + 1) + 1));
  expect_rejected("e2.yaml", "afmpc: e2.yaml: duration_s: missing required key\n");
}

TEST_F(ValidationCli, DesignThatFailsOnSettingsInRangeIsBadInputAtTheController) {
  // A 1e6 kg m^2 vehicle sampled at 10 kHz: each value in range, no steady state for any feedback.
  write("design.yaml",
        "name: t\nsample_time_s: 1e-4\nintegration_step_s: 1e-4\nduration_s: 0.001\n"
        "nominal: {inertia_xx: 1e6, inertia_yy: 1e6, inertia_zz: 1e6}\n"
        "controllers: [pid, {type: mpc, mpc: {control_horizon: 2}}]\n");
  expect_rejected(
      "design.yaml",
      "afmpc: design.yaml:6:37: controllers[1].mpc: the controller design failed: compensation_gain: C "
      "(I - A - B F)^-1 B is singular (outputs not controllable in steady state) (allowed: settings the "
      "design can solve; it depends on output_weight, input_weight, move_weight, control_horizon, "
      "horizon.initial and fuzzy of this mpc block, nominal and sample_time_s) (controller 'mpc')\n");
}

}  // namespace
