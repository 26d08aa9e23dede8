// The scenario file's `metrics:` block and `paper_experiment` key (docs/scenario-format.md
// "Metrics block"): defaults, values, located errors, --set, and the resolved-scenario round trip.
#include <gtest/gtest.h>

#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "scenario_error.hpp"

namespace afmpc::io {
namespace {

const std::string kSource = std::string(AFMPC_SOURCE_DIR) + "/scenarios/";
const std::string kMinimal = "name: t\nduration_s: 10\ncontrollers: [pid]\n";

TEST(MetricsBlock, DefaultsAreTheE1SettlingRollIn005RadAndNoTransient) {
  const Scenario s = parse_scenario(kMinimal, "test.yaml");
  EXPECT_EQ(s.metrics.settling.channels, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(s.metrics.settling.band_rad, 0.05);
  EXPECT_EQ(s.metrics.transient_s, 0.0);
  EXPECT_TRUE(s.paper_experiment.empty());
}

TEST(MetricsBlock, ReadsChannelsBandAndTransient) {
  Scenario s = parse_scenario(
      kMinimal + "metrics: {settling: {channels: [theta, psi], band_rad: 0.02}, transient_s: 2.5}\n", "t");
  EXPECT_EQ(s.metrics.settling.channels, (std::array<bool, 3>{false, true, true}));
  EXPECT_EQ(s.metrics.settling.band_rad, 0.02);
  EXPECT_EQ(s.metrics.transient_s, 2.5);
  s = parse_scenario(kMinimal + "metrics: {settling: {channels: theta}}\n", "t");  // one name
  EXPECT_EQ(s.metrics.settling.channels, (std::array<bool, 3>{false, true, false}));
  s = parse_scenario(
      kMinimal, "t",
      {parse_override("metrics.settling.channels=[phi, psi]"), parse_override("metrics.transient_s=1")});
  EXPECT_EQ(s.metrics.settling.channels, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(s.metrics.transient_s, 1.0);
}

TEST(MetricsBlock, BadValuesAreLocatedErrors) {
  const std::string prefix = kMinimal + "metrics:\n";
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const Case cases[] = {
      {"  settling: {channels: [roll]}\n", "metrics.settling.channels[0]: unknown value 'roll'"},
      {"  settling: {channels: [phi, phi]}\n", "'phi' is listed twice"},
      {"  settling: {channels: []}\n", "expected at least one of phi, theta, psi"},
      {"  settling: {band_rad: -0.1}\n", "metrics.settling.band_rad: out of range"},
      {"  settling: {band_rd: 0.1}\n", "did you mean 'band_rad'"},
      {"  transient_s: 10\n", "allowed: 0 <= transient_s < duration_s = 10"},
      {"  transient_s: -1\n", "metrics.transient_s: out of range"},
      {"  transient_s: .nan\n", "finite"},
      {"  wrong: 1\n", "unknown key 'wrong'"},
  };
  for (const Case& c : cases) {
    const std::string error = error_of(prefix + c.yaml);
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.yaml << " gave: " << error;
  }
  EXPECT_NE(error_of(kMinimal + "paper_experiment: E5\n").find("allowed: E1, E2, E3, E4"), std::string::npos)
      << error_of(kMinimal + "paper_experiment: E5\n");
  EXPECT_NE(error_of(kMinimal, {parse_override("metrics.transient_s=20")}).find("--set metrics.transient_s"),
            std::string::npos);
}

TEST(MetricsBlock, TheResolvedScenarioSpellsItOutAndReadsBackEqual) {
  for (const char* file : {"e1_horizon.yaml", "e2_tracking.yaml", "e3_disturbance.yaml",
                           "e4_uncertainty.yaml", "e4_uncertainty_montecarlo.yaml"}) {
    const Scenario s = load_scenario(kSource + file);
    const std::string yaml = scenario_to_yaml(s);
    EXPECT_NE(yaml.find("metrics:"), std::string::npos) << file;
    const Scenario back = parse_scenario(yaml, "resolved.yaml");
    EXPECT_EQ(back.metrics.settling.channels, s.metrics.settling.channels) << file;
    EXPECT_EQ(back.metrics.settling.band_rad, s.metrics.settling.band_rad) << file;
    EXPECT_EQ(back.metrics.transient_s, s.metrics.transient_s) << file;
    EXPECT_EQ(back.paper_experiment, s.paper_experiment) << file;
    EXPECT_EQ(scenario_to_yaml(back), yaml) << file;
  }
}

TEST(MetricsBlock, TheShippedScenariosAreThePapersExperimentsWithTheirTransients) {
  const std::pair<const char*, const char*> experiments[] = {{"e1_horizon.yaml", "E1"},
                                                             {"e2_tracking.yaml", "E2"},
                                                             {"e3_disturbance.yaml", "E3"},
                                                             {"e4_uncertainty.yaml", "E4"},
                                                             {"e4_uncertainty_montecarlo.yaml", "E4"}};
  for (const auto& [file, id] : experiments) {
    const Scenario s = load_scenario(kSource + file);
    EXPECT_EQ(s.paper_experiment, id) << file;
    EXPECT_EQ(s.metrics.settling.describe(), "phi ±0.05 rad") << file;
    // E2 and E4 start with theta's reference at 0.3 rad from rest: the RMSE is also given from 2 s.
    const bool startup_jump = std::string(id) == "E2" || std::string(id) == "E4";
    EXPECT_EQ(s.metrics.transient_s, startup_jump ? 2.0 : 0.0) << file;
  }
}

}  // namespace
}  // namespace afmpc::io
