// `mpc.normalised_weights` and `mpc.actuator_time_constant_s` (docs/scenario-format.md
// "Controllers", docs/flight-rates.md): read, written back in the resolved scenario, and bad
// values reported at their key.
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
    "      normalised_weights: {reference_scale_rad: [0.3, 0.3, 0.2]}\n"
    "      actuator_time_constant_s: 0.02\n"
    "mpc:\n"
    "  fuzzy: {discretisation: zoh}\n";

TEST(WeightsBlock, IsReadAndSurvivesTheResolvedRoundTrip) {
  const Scenario s = parse_scenario(kHead + kEntry, "test.yaml");
  const MpcConfig& m = s.controllers.at(0).mpc;
  ASSERT_TRUE(m.normalised_weights.has_value());
  EXPECT_EQ(m.normalised_weights->reference_scale_rad, Output(0.3, 0.3, 0.2));
  EXPECT_EQ(m.actuator_time_constant_s, 0.02);
  const std::string yaml = scenario_to_yaml(s);
  const Scenario again = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(again), yaml);
  EXPECT_EQ(again.controllers.at(0).mpc.normalised_weights->reference_scale_rad, Output(0.3, 0.3, 0.2));
  EXPECT_EQ(again.controllers.at(0).mpc.actuator_time_constant_s, 0.02);
}

TEST(WeightsBlock, BadValuesAreReportedAtTheirKey) {
  std::string bad = kHead + kEntry;
  bad.replace(bad.find("[0.3, 0.3, 0.2]"), 15, "[0.3, -1, 0.2]");
  EXPECT_EQ(error_of(bad),
            "test.yaml:9:55: controllers[0].mpc.normalised_weights.reference_scale_rad[1]: got -1 "
            "(allowed: > 0 and finite [rad]) (controller 'flight')");
  EXPECT_EQ(error_of(kHead + kEntry, {parse_override("controllers[0].mpc.actuator_time_constant_s=-0.5")}),
            "--set controllers[0].mpc.actuator_time_constant_s: controllers[0].mpc.actuator_time_constant_s: "
            "got -0.5 (allowed: 0 (off) or in (0, 10] s) (controller 'flight')");
  const std::string unknown = error_of(kHead + kEntry + "  normalised_weights: {scale: 1}\n");
  EXPECT_NE(unknown.find("reference_scale_rad"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace afmpc::io
