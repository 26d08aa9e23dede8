#include "afmpc/io/scenario_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scenario_error.hpp"

namespace afmpc::io {
namespace {

const std::string kSource = std::string(AFMPC_SOURCE_DIR) + "/scenarios/";

const std::string kMinimal =
    "name: t\n"
    "duration_s: 1\n"
    "controllers: [pid]\n";

TEST(ScenarioFile, E2FileMatchesScenariosMd) {
  const Scenario s = load_scenario(kSource + "e2_tracking.yaml");
  EXPECT_EQ(s.name, "E2-tracking");
  EXPECT_DOUBLE_EQ(s.sample_time_s, 0.2);
  EXPECT_DOUBLE_EQ(s.duration_s, 40.0);
  // r_phi = 0.3 sin(0.2 pi t), r_theta = 0.3 cos(0.2 pi t), r_psi = 0.3 sin(0.1 pi t).
  for (double t : {0.0, 0.7, 3.3, 12.1, 39.9}) {
    const Eigen::Vector3d r = s.reference.evaluate(t);
    EXPECT_NEAR(r(0), 0.3 * std::sin(0.2 * std::numbers::pi * t), 1e-15);
    EXPECT_NEAR(r(1), 0.3 * std::cos(0.2 * std::numbers::pi * t), 1e-15);
    EXPECT_NEAR(r(2), 0.3 * std::sin(0.1 * std::numbers::pi * t), 1e-15);
  }
  ASSERT_GE(s.controllers.size(), 4u);  // the four comparators first, then the variants
  EXPECT_EQ(s.controllers[0].type, "pid");
  EXPECT_EQ(s.controllers[1].mpc.model, PredictionModel::hover);
  EXPECT_EQ(s.controllers[1].mpc.horizon.rule, "fixed");
  EXPECT_EQ(s.controllers[2].mpc.horizon.rule, "adaptive");
  EXPECT_FALSE(s.controllers[2].mpc.observer.has_value());
  ASSERT_TRUE(s.controllers[3].mpc.observer.has_value());
  EXPECT_EQ(s.controllers[3].mpc.input_weight, Input::Constant(0.1));
}

TEST(ScenarioFile, E3DisturbanceIsOnEveryAxis) {
  const Scenario s = load_scenario(kSource + "e3_disturbance.yaml");
  for (double t : {0.0, 5.0, 17.3}) {
    const Eigen::Vector3d d = s.disturbance.evaluate(t);
    const double expected = 0.1 * std::sin(2.0 * std::numbers::pi * 0.0318 * t);
    EXPECT_NEAR(d(0), expected, 1e-15);
    EXPECT_NEAR(d(1), expected, 1e-15);
    EXPECT_NEAR(d(2), expected, 1e-15);
    EXPECT_EQ(s.reference.evaluate(t), Eigen::Vector3d::Zero());
  }
}

TEST(ScenarioFile, ResolvedYamlReadsBackToTheSameScenario) {
  for (const char* file : {"e2_tracking.yaml", "e3_disturbance.yaml"}) {
    const Scenario s = load_scenario(kSource + file);
    const std::string yaml = scenario_to_yaml(s);
    const Scenario again = parse_scenario(yaml, "resolved.yaml");
    EXPECT_EQ(scenario_to_yaml(again), yaml) << file;
  }
}

TEST(ScenarioFile, ControllerEntryOverridesTheSharedBlock) {
  const Scenario s = parse_scenario(
      "name: t\nduration_s: 1\n"
      "mpc: {horizon: {initial: 10}, input_weight: 0.1}\n"
      "controllers:\n"
      "  - {type: fuzzy-mpc, label: np6, mpc: {horizon: {initial: 6}}}\n"
      "  - fuzzy-mpc\n",
      "t.yaml");
  ASSERT_EQ(s.controllers.size(), 2u);
  EXPECT_EQ(s.controllers[0].label, "np6");
  EXPECT_EQ(s.controllers[0].mpc.horizon.initial, 6);
  EXPECT_EQ(s.controllers[0].mpc.input_weight, Input::Constant(0.1));
  EXPECT_EQ(s.controllers[1].mpc.horizon.initial, 10);
}

TEST(ScenarioFile, SetOverridesAValueAndIsNamedInErrors) {
  const Scenario s = parse_scenario(kMinimal, "t.yaml", {parse_override("duration_s=3.2")});
  EXPECT_DOUBLE_EQ(s.duration_s, 3.2);
  EXPECT_EQ(error_of(kMinimal, {parse_override("duration_s=-1")}),
            "--set duration_s: duration_s: got -1 (allowed: > 0 and finite)");
  EXPECT_EQ(
      error_of(kMinimal, {parse_override("mpc.horizon.intial=3")}),
      "--set mpc.horizon.intial: mpc.horizon.intial: unknown key 'intial' (allowed: rule, initial, minimum, "
      "maximum, threshold_rad, alpha, allocation_cap, grow_below_rad, shrink_above_rad, calm_horizon, "
      "transient_horizon, full_error_rad, rate_weight_s, max_step, candidate_count, compute_penalty); did "
      "you mean 'initial'?");
}

TEST(ScenarioFile, UnknownKeyNamesLineAndSuggestion) {
  EXPECT_EQ(
      error_of("name: t\nduration_s: 1\ncontrollers: [pid]\nsample_tme_s: 0.1\n"),
      "test.yaml:4:1: sample_tme_s: unknown key 'sample_tme_s' (allowed: name, description, sample_time_s, "
      "duration_s, integration_step_s, seed, nominal, plant, initial_state, reference, disturbance, vehicle, "
      "sensors, turbulence, controllers, pid, mpc, px4, monte_carlo, sweep, metrics, paper_experiment); did "
      "you "
      "mean "
      "'sample_time_s'?");
}

TEST(ScenarioFile, WrongTypesAndMissingKeys) {
  EXPECT_EQ(error_of("name: t\ncontrollers: [pid]\n"), "test.yaml: duration_s: missing required key");
  EXPECT_EQ(error_of("name: t\nduration_s: abc\ncontrollers: [pid]\n"),
            "test.yaml:2:13: duration_s: expected a number, got 'abc'");
  EXPECT_EQ(error_of("name: t\nduration_s: \"4\"\ncontrollers: [pid]\n"),
            "test.yaml:2:13: duration_s: expected a number, got the quoted string '4'");
  EXPECT_EQ(error_of("name: t\nduration_s: .nan\ncontrollers: [pid]\n"),
            "test.yaml:2:13: duration_s: expected a finite number, got .nan");
  EXPECT_EQ(
      error_of("name: t\nduration_s: 1\ncontrollers: [pdi]\n"),
      "test.yaml:3:15: controllers[0]: unknown value 'pdi' (allowed: pid, mpc, fuzzy-mpc, afmpc, do-afmpc, "
      "px4-cascade); did you mean 'pid'?");
  EXPECT_EQ(error_of("name: t\nduration_s: 1\ncontrollers: [pid]\ninitial_state: [0, 0]\n"),
            "test.yaml:4:16: initial_state: expected 6 numbers [phi, p, theta, q, psi, r], got 2");
  EXPECT_EQ(error_of(""), "test.yaml: the file is empty; expected a scenario map");
  EXPECT_EQ(error_of("[1, 2"), "test.yaml:1:1: not valid YAML: end of sequence flow not found");
}

TEST(ScenarioFile, ValidationErrorsPointAtTheKeyInTheFile) {
  EXPECT_EQ(error_of(kMinimal + "nominal:\n  inertia_xx: -0.029\n"),
            "test.yaml:5:15: nominal.inertia_xx: got -0.029 (allowed: > 0 and finite)");
  EXPECT_EQ(
      error_of(kMinimal + "plant:\n  omega_min: 1200\n"),
      "test.yaml:5:3: plant.omega_max: got 1100 (allowed: > omega_min (1200) and finite) [default value]");
  EXPECT_EQ(error_of(kMinimal + "sample_time_s: 0.3\n"),
            "test.yaml:2:13: duration_s: got 1 (allowed: a multiple of sample_time_s (0.3))");
}

TEST(ScenarioFile, FileProblemsAreNamed) {
  EXPECT_THROW(
      {
        try {
          (void)load_scenario("/nonexistent/x.yaml");
        } catch (const ConfigError& e) {
          EXPECT_STREQ(e.what(), "/nonexistent/x.yaml: no such file");
          throw;
        }
      },
      ConfigError);
  try {
    (void)load_scenario(kSource);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), kSource + ": is a directory, expected a scenario file");
  }
}

}  // namespace
}  // namespace afmpc::io
