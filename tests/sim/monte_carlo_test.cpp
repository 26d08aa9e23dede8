#include "afmpc/sim/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <utility>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {
namespace {

MonteCarloConfig full_config() {
  MonteCarloConfig c;
  c.draws = 50;
  c.inertia_scale = UniformRange{0.9, 1.1};
  c.mass_scale = UniformRange{0.8, 1.2};
  c.disturbance_amplitude_scale = UniformRange{0.5, 2.0};
  c.disturbance_phase_rad = UniformRange{-1.0, 1.0};
  StateRange x;
  x.min << -0.2, -0.1, -0.3, 0.0, 0.1, -1.0;
  x.max << 0.2, 0.1, 0.3, 0.0, 0.4, 1.0;
  c.initial_state = x;
  return c;
}

/// The message of the ConfigError that parsing `yaml` raises ("" when it parses).
std::string error_of(const std::string& yaml) {
  try {
    (void)io::parse_scenario(yaml, "mc.yaml");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MonteCarloDraw, SplitMix64MatchesTheReferenceSequence) {
  // The reference SplitMix64 generator from state 0 first returns 0xE220A8397B1DCDAF.
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(draw_seed(5, 0), splitmix64(5));
  EXPECT_EQ(draw_seed(5, 3), splitmix64(5 ^ (3 * 0x9E3779B97F4A7C15ull)));
  EXPECT_NE(draw_seed(5, 3), draw_seed(5, 4));
  EXPECT_NE(draw_seed(5, 3), draw_seed(6, 3));
}

TEST(MonteCarloDraw, UnitUniformUsesTheTop53Bits) {
  EXPECT_EQ(unit_uniform(0), 0.0);
  EXPECT_EQ(unit_uniform(~0ull), 1.0 - 0x1.0p-53);
  EXPECT_EQ(unit_uniform(1ull << 63), 0.5);
  EXPECT_EQ(unit_uniform((1ull << 11) - 1), 0.0);  // the low 11 bits are dropped
}

TEST(MonteCarloDraw, DependsOnlyOnSeedAndIndex) {
  const MonteCarloConfig config = full_config();
  MonteCarloConfig more = config;
  more.draws = 5000;
  const MonteCarloDraw a = make_draw(config, 42, 17, State::Zero());
  const MonteCarloDraw b = make_draw(more, 42, 17, State::Zero());
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.inertia_scale, b.inertia_scale);
  EXPECT_EQ(a.mass_scale, b.mass_scale);
  EXPECT_EQ(a.disturbance_phase_rad, b.disturbance_phase_rad);
  EXPECT_EQ(a.initial_state, b.initial_state);
  // Unsetting the other ranges does not change the inertia draws.
  MonteCarloConfig only_inertia;
  only_inertia.inertia_scale = config.inertia_scale;
  const MonteCarloDraw c = make_draw(only_inertia, 42, 17, State::Zero());
  EXPECT_EQ(c.inertia_scale, a.inertia_scale);
  EXPECT_EQ(c.mass_scale, 1.0);
  EXPECT_EQ(c.disturbance_amplitude_scale, 1.0);
  EXPECT_EQ(c.disturbance_phase_rad, 0.0);
  // Another index or seed gives other values.
  EXPECT_NE(make_draw(config, 42, 18, State::Zero()).inertia_scale, a.inertia_scale);
  EXPECT_NE(make_draw(config, 43, 17, State::Zero()).inertia_scale, a.inertia_scale);
}

TEST(MonteCarloDraw, ValuesStayInTheirRangesAndCoverThem) {
  const MonteCarloConfig config = full_config();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(10), hi = Eigen::Vector3d::Zero(),
                  sum = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (long i = 0; i < n; ++i) {
    const MonteCarloDraw d = make_draw(config, 1, i, State::Zero());
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(d.inertia_scale(a), 0.9);
      ASSERT_LE(d.inertia_scale(a), 1.1);
    }
    lo = lo.cwiseMin(d.inertia_scale);
    hi = hi.cwiseMax(d.inertia_scale);
    sum += d.inertia_scale;
    ASSERT_GE(d.mass_scale, 0.8);
    ASSERT_LE(d.mass_scale, 1.2);
    ASSERT_GE(d.disturbance_amplitude_scale, 0.5);
    ASSERT_LE(d.disturbance_amplitude_scale, 2.0);
    ASSERT_GE(d.disturbance_phase_rad, -1.0);
    ASSERT_LE(d.disturbance_phase_rad, 1.0);
    for (int k = 0; k < kStateDim; ++k) {
      ASSERT_GE(d.initial_state(k), config.initial_state->min(k));
      ASSERT_LE(d.initial_state(k), config.initial_state->max(k));
    }
    ASSERT_EQ(d.initial_state(3), 0.0);  // a degenerate range [0, 0]
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(lo(a), 0.901);
    EXPECT_GT(hi(a), 1.099);
    EXPECT_NEAR(sum(a) / n, 1.0, 0.004);  // std of the mean: 0.2 / sqrt(12 n) = 0.0009
  }
  // The three axes are drawn independently.
  const MonteCarloDraw d = make_draw(config, 1, 0, State::Zero());
  EXPECT_NE(d.inertia_scale(0), d.inertia_scale(1));
  EXPECT_NE(d.inertia_scale(1), d.inertia_scale(2));
}

TEST(MonteCarloDraw, UnsetStateRangeKeepsTheScenarioState) {
  MonteCarloConfig config;
  State x0;
  x0 << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  EXPECT_EQ(make_draw(config, 9, 3, x0).initial_state, x0);
}

TEST(MonteCarloDraw, ApplyScalesThePlantAndTheDisturbanceOnly) {
  Scenario s;
  s.plant.inertia_xx = 2.0;
  s.plant.mass_kg = 3.0;
  SignalTerm sine;
  sine.kind = SignalTerm::Kind::sine;
  sine.amplitude = 0.1;
  sine.phase_rad = 0.25;
  sine.offset = 0.01;
  SignalTerm step;
  step.kind = SignalTerm::Kind::step;
  step.value = 0.2;
  step.before = 0.05;
  s.disturbance.channels[1].terms = {sine, step};
  s.reference.channels[0].terms = {sine};
  MonteCarloDraw d;
  d.inertia_scale = {1.1, 0.9, 1.05};
  d.mass_scale = 0.5;
  d.disturbance_amplitude_scale = 2.0;
  d.disturbance_phase_rad = 0.5;
  d.initial_state(0) = 0.3;
  const Scenario out = apply_draw(s, d);
  EXPECT_EQ(out.plant.inertia_xx, 2.0 * 1.1);
  EXPECT_EQ(out.plant.inertia_yy, s.plant.inertia_yy * 0.9);
  EXPECT_EQ(out.plant.inertia_zz, s.plant.inertia_zz * 1.05);
  EXPECT_EQ(out.plant.mass_kg, 1.5);
  EXPECT_EQ(out.nominal.inertia_xx, s.nominal.inertia_xx);  // the controllers keep the nominal values
  const auto& terms = out.disturbance.channels[1].terms;
  EXPECT_EQ(terms[0].amplitude, 0.2);
  EXPECT_EQ(terms[0].offset, 0.02);
  EXPECT_EQ(terms[0].phase_rad, 0.75);
  EXPECT_EQ(terms[1].value, 0.4);
  EXPECT_EQ(terms[1].before, 0.1);
  EXPECT_EQ(terms[1].phase_rad, 0.0);  // phase only shifts sine terms
  EXPECT_EQ(out.reference.channels[0].terms[0].amplitude, 0.1);
  EXPECT_EQ(out.reference.channels[0].terms[0].phase_rad, 0.25);
  EXPECT_EQ(out.initial_state(0), 0.3);
}

TEST(MonteCarloConfigValidation, NamesTheField) {
  const auto field_of = [](const MonteCarloConfig& c) -> std::string {
    try {
      c.validate();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return "";
  };
  MonteCarloConfig c = full_config();
  EXPECT_EQ(field_of(c), "");
  c.inertia_scale = UniformRange{0.0, 1.1};
  EXPECT_EQ(field_of(c), "inertia_scale.min");
  c = full_config();
  c.mass_scale = UniformRange{1.2, 1.1};
  EXPECT_EQ(field_of(c), "mass_scale.max");
  c = full_config();
  c.disturbance_phase_rad = UniformRange{-5.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(field_of(c), "disturbance_phase_rad.max");
  c = full_config();
  c.disturbance_phase_rad = UniformRange{-5.0, -4.0};  // offsets may be negative
  EXPECT_EQ(field_of(c), "");
  c.initial_state->max(2) = 1.6;
  EXPECT_EQ(field_of(c), "initial_state.max");
  c = full_config();
  c.draws = MonteCarloConfig::kMaxDraws + 1;
  EXPECT_EQ(field_of(c), "draws");
}

const std::string kBase =
    "name: t\n"
    "duration_s: 1\n"
    "controllers: [pid]\n";

TEST(MonteCarloScenarioFile, ErrorsNameTheKeyAndLine) {
  EXPECT_EQ(error_of(kBase + "monte_carlo: {draws: 10, inertia_scale: {min: 0.9, max: 1.1}}\n"), "");
  std::string e = error_of(kBase + "monte_carlo:\n  inertia_scale: {min: -0.9, max: 1.1}\n");
  EXPECT_NE(e.find("mc.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("monte_carlo.inertia_scale.min"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo:\n  mass_scale: {min: 1.2, max: 1.1}\n");
  EXPECT_NE(e.find("monte_carlo.mass_scale.max"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo: {draws: 0}\n");
  EXPECT_NE(e.find("monte_carlo.draws"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo: {draws: 20000000}\n");
  EXPECT_NE(e.find("monte_carlo.draws"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo: {inertia_scal: {min: 1, max: 1}}\n");
  EXPECT_NE(e.find("inertia_scale"), std::string::npos) << e;  // did you mean
  e = error_of(kBase + "monte_carlo: {inertia_scale: {min: 1}}\n");
  EXPECT_NE(e.find("monte_carlo.inertia_scale.max"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo: {initial_state: {min: [0, 0, 0], max: [0, 0, 0, 0, 0, 0]}}\n");
  EXPECT_NE(e.find("expected 6 numbers"), std::string::npos) << e;
  e = error_of(kBase + "monte_carlo: {initial_state: {min: [0, 0, 0, 0, 0, 0], max: [0, 0, 0, 0, -1, 0]}}\n");
  EXPECT_NE(e.find("monte_carlo.initial_state.max"), std::string::npos) << e;
}

TEST(MonteCarloScenarioFile, BlockIsReadAsWrittenAndRoundTrips) {
  const Scenario s = io::parse_scenario(
      kBase +
          "monte_carlo:\n"
          "  draws: 7\n"
          "  inertia_scale: {min: 0.9, max: 1.1}\n"
          "  mass_scale: {min: 0.95, max: 1.05}\n"
          "  disturbance_amplitude_scale: {min: 0.5, max: 1.5}\n"
          "  disturbance_phase_rad: {min: -3.14, max: 3.14}\n"
          "  initial_state: {min: [-0.1, 0, -0.1, 0, 0, 0], max: [0.1, 0, 0.1, 0, 0, 0]}\n",
      "mc.yaml");
  EXPECT_EQ(s.monte_carlo.draws, 7);
  EXPECT_EQ(s.monte_carlo.inertia_scale, (UniformRange{0.9, 1.1}));
  EXPECT_EQ(s.monte_carlo.mass_scale, (UniformRange{0.95, 1.05}));
  EXPECT_EQ(s.monte_carlo.disturbance_amplitude_scale, (UniformRange{0.5, 1.5}));
  EXPECT_EQ(s.monte_carlo.disturbance_phase_rad, (UniformRange{-3.14, 3.14}));
  ASSERT_TRUE(s.monte_carlo.initial_state.has_value());
  EXPECT_EQ(s.monte_carlo.initial_state->min(2), -0.1);
  const std::string yaml = io::scenario_to_yaml(s);
  const Scenario again = io::parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(again.monte_carlo.mass_scale, s.monte_carlo.mass_scale);
  EXPECT_EQ(io::scenario_to_yaml(again), yaml);
  // Only what the file sets: no block without one, and a partial block stays partial.
  const Scenario none = io::parse_scenario(kBase, "t.yaml");
  EXPECT_TRUE(none.monte_carlo.empty());
  EXPECT_EQ(io::scenario_to_yaml(none).find("monte_carlo"), std::string::npos);
  const Scenario partial =
      io::parse_scenario(kBase + "monte_carlo: {mass_scale: {min: 1, max: 2}}\n", "t.yaml");
  EXPECT_EQ(partial.monte_carlo.draws, 0);
  EXPECT_FALSE(partial.monte_carlo.inertia_scale.has_value());
  EXPECT_EQ(io::scenario_to_yaml(io::parse_scenario(io::scenario_to_yaml(partial), "r.yaml")),
            io::scenario_to_yaml(partial));
}

TEST(MonteCarloScenarioFile, E4MonteCarloFileMatchesScenariosMd) {
  const Scenario s = io::load_scenario(AFMPC_SOURCE_DIR "/scenarios/e4_uncertainty_montecarlo.yaml");
  EXPECT_EQ(s.monte_carlo.draws, 200);
  EXPECT_EQ(s.monte_carlo.inertia_scale, (UniformRange{0.9, 1.1}));
  EXPECT_FALSE(s.monte_carlo.mass_scale || s.monte_carlo.disturbance_amplitude_scale ||
               s.monte_carlo.disturbance_phase_rad || s.monte_carlo.initial_state);
  EXPECT_EQ(s.plant.inertia_xx, s.nominal.inertia_xx);  // the draws scale the nominal plant
  ASSERT_EQ(s.controllers.size(), 5u);                  // the paper's four and do-afmpc-plus
  // The shared settings and references are E2's.
  const Scenario e2 = io::load_scenario(AFMPC_SOURCE_DIR "/scenarios/e2_tracking.yaml");
  EXPECT_EQ(s.duration_s, e2.duration_s);
  // The resolved settings of a controller of each file, everything else made equal.
  const auto resolved = [&](const ControllerSpec& mc, const ControllerSpec& tracking) {
    Scenario a = s, b = e2;
    a.controllers = {mc};
    b.controllers = {tracking};
    a.name = b.name = a.description = b.description = "";
    a.seed = b.seed;
    a.paper_experiment = b.paper_experiment;  // E4 and E2 are different experiments of the paper
    a.monte_carlo = {};
    return std::pair{io::scenario_to_yaml(a), io::scenario_to_yaml(b)};
  };
  for (std::size_t i = 0; i < 4; ++i) {
    const auto [mc, tracking] = resolved(s.controllers[i], e2.controllers[i]);
    EXPECT_EQ(mc, tracking) << i;
  }
  // do-afmpc-plus is E2's row of that label, unchanged.
  const ControllerSpec* plus = e2.find_controller("do-afmpc-plus");
  ASSERT_NE(plus, nullptr);
  EXPECT_EQ(s.controllers[4].label, "do-afmpc-plus");
  const auto [mc, tracking] = resolved(s.controllers[4], *plus);
  EXPECT_EQ(mc, tracking);
}

}  // namespace
}  // namespace afmpc
