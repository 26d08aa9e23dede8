// The `timing:` block of an mpc block and the observer's `time_constant_s`
// (docs/scenario-format.md "Controllers"): read, located errors, --set, and the resolved-scenario
// round trip that keeps the durations as written.
#include <gtest/gtest.h>

#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "scenario_error.hpp"

namespace afmpc::io {
namespace {

const std::string kHead = "name: t\nduration_s: 1\nsample_time_s: 0.004\nintegration_step_s: 0.0005\n";
const std::string kEntry =
    "controllers:\n"
    "  - type: do-afmpc\n"
    "    label: flight\n"
    "    mpc:\n"
    "      timing: {prediction_step_s: 0.04, prediction_horizon_s: 0.8, horizon_min_s: 0.4,\n"
    "               horizon_max_s: 0.8, control_horizon_s: 0.12}\n"
    "      observer: {time_constant_s: 0.2}\n";

TEST(TimingBlock, IsReadAsWrittenAndSurvivesTheResolvedRoundTrip) {
  const Scenario s = parse_scenario(kHead + kEntry, "test.yaml");
  const MpcTiming& t = s.controllers.at(0).mpc.timing;
  EXPECT_EQ(t.prediction_step_s, 0.04);
  EXPECT_EQ(t.prediction_horizon_s, 0.8);
  EXPECT_EQ(t.horizon_min_s, 0.4);
  EXPECT_EQ(t.horizon_max_s, 0.8);
  EXPECT_EQ(t.control_horizon_s, 0.12);
  EXPECT_EQ(s.controllers.at(0).mpc.observer->time_constant_s, 0.2);
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("prediction_step_s: 0.04"), std::string::npos) << yaml;
  const Scenario again = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(again), yaml);
  EXPECT_EQ(again.controllers.at(0).mpc.timing.control_horizon_s, 0.12);
}

TEST(TimingBlock, BadDurationsAreReportedAtTheirKey) {
  EXPECT_EQ(
      error_of(kHead + kEntry, {parse_override("controllers[0].mpc.timing.horizon_min_s=0.1")}),
      "--set controllers[0].mpc.timing.horizon_min_s: controllers[0].mpc.timing.horizon_min_s: got 0.1 s "
      "(2.5 Tp) (allowed: an integer multiple of Tp = 0.04 s, e.g. 0.08 or 0.12) (controller 'flight')");
  std::string bad = kHead + kEntry;
  bad.replace(bad.find("prediction_step_s: 0.04"), 23, "prediction_step_s: 0.05");
  EXPECT_EQ(error_of(bad),
            "test.yaml:9:35: controllers[0].mpc.timing.prediction_step_s: got 0.05 s (12.5 ts) (allowed: an "
            "integer multiple of ts = 0.004 s, e.g. 0.048 or 0.052) (controller 'flight')");
  const std::string unknown = error_of(kHead + kEntry + "mpc:\n  timing: {period_s: 1}\n");
  EXPECT_NE(unknown.find("period_s"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("prediction_step_s"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace afmpc::io
