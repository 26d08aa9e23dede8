// The `px4:` settings of px4-cascade controllers (docs/scenario-format.md "Controllers"): the
// defaults are PX4's, an entry's block over the shared block over the defaults, `off` for the two
// settings whose infinity switches them off, located errors, --set, the resolved-scenario round
// trip and the controller the factory builds from it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/sim/controller_factory.hpp"

namespace afmpc::io {
namespace {

const std::string kHead = "name: t\nduration_s: 1\n";
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  try {
    (void)parse_scenario(yaml, "test.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Every field of the settings, to compare two of them at once (gtest prints a differing tuple).
auto fields(const Px4RateGains& g) { return std::tuple(g.p, g.i, g.d, g.ff, g.k, g.integrator_limit); }
auto fields(const Px4CascadeConfig& c) {
  return std::tuple(c.roll_p, c.pitch_p, c.yaw_p, c.yaw_weight, c.roll_rate_max_rad_s, c.pitch_rate_max_rad_s,
                    c.yaw_rate_max_rad_s, c.yaw_rate_feedforward, fields(c.roll_rate), fields(c.pitch_rate),
                    fields(c.yaw_rate), c.d_term_cutoff_hz, c.integrator_attenuation_rate_rad_s);
}

TEST(Px4Block, ABareEntryHasPx4sDefaults) {
  const Scenario s = parse_scenario(kHead + "controllers: [px4-cascade]\n", "test.yaml");
  ASSERT_EQ(s.controllers.size(), 1u);
  EXPECT_EQ(s.controllers[0].type, "px4-cascade");
  EXPECT_EQ(s.controllers[0].label, "px4-cascade");
  EXPECT_EQ(fields(s.controllers[0].px4), fields(Px4CascadeConfig{}));
}

TEST(Px4Block, EntryOverSharedOverDefaults) {
  const Scenario s =
      parse_scenario(kHead +
                         "px4: {roll_p: 5, roll_rate: {p: 0.1, i: 0.3}, yaw_rate_feedforward: true}\n"
                         "controllers:\n"
                         "  - {type: px4-cascade, label: a, px4: {roll_rate: {p: 0.2}, yaw_p: 1}}\n"
                         "  - px4-cascade\n",
                     "test.yaml");
  const Px4CascadeConfig& a = s.controllers[0].px4;
  EXPECT_EQ(a.roll_p, 5.0);         // shared
  EXPECT_EQ(a.roll_rate.p, 0.2);    // entry over shared
  EXPECT_EQ(a.roll_rate.i, 0.3);    // shared, beside the entry's key of the same map
  EXPECT_EQ(a.roll_rate.d, 0.003);  // default
  EXPECT_EQ(a.yaw_p, 1.0);          // entry
  EXPECT_EQ(a.pitch_p, 6.5);        // default
  EXPECT_TRUE(a.yaw_rate_feedforward);
  const Px4CascadeConfig& b = s.controllers[1].px4;
  EXPECT_EQ(b.roll_p, 5.0);
  EXPECT_EQ(b.roll_rate.p, 0.1);
  EXPECT_EQ(b.yaw_p, 2.8);
}

TEST(Px4Block, OffIsInfinityAndInfIsRefusedWithTheHint) {
  const Scenario s = parse_scenario(kHead +
                                        "controllers: [{type: px4-cascade, px4: {d_term_cutoff_hz: off, "
                                        "integrator_attenuation_rate_rad_s: off}}]\n",
                                    "test.yaml");
  EXPECT_EQ(s.controllers[0].px4.d_term_cutoff_hz, kInf);
  EXPECT_EQ(s.controllers[0].px4.integrator_attenuation_rate_rad_s, kInf);
  EXPECT_EQ(
      error_of(kHead + "px4:\n  d_term_cutoff_hz: .inf\ncontrollers: [pid]\n"),
      "test.yaml:4:21: px4.d_term_cutoff_hz: expected a number or off, got .inf (write off for infinity)");
  EXPECT_EQ(error_of(kHead + "px4:\n  roll_p: off\ncontrollers: [pid]\n"),
            "test.yaml:4:11: px4.roll_p: expected a number, got 'off'");
}

// Each bad px4 setting, with the whole message: at the key as written (an entry's, or the shared
// block's when the value comes from there), with the allowed range and the controller's label.
struct BadSetting {
  const char* what;
  std::string yaml;
  std::string message;
};

TEST(Px4Block, EveryBadSettingIsReportedAtItsKey) {
  const std::vector<BadSetting> cases = {
      {"rate gain out of range in an entry",
       kHead + "controllers:\n  - pid\n  - {type: px4-cascade, label: x, px4: {roll_rate: {p: -1}}}\n",
       "test.yaml:5:56: controllers[1].px4.roll_rate.p: got -1 (allowed: [0, 1e6]) (controller 'x')"},
      {"shared value out of range", kHead + "px4:\n  yaw_weight: 1.5\ncontrollers: [px4-cascade]\n",
       "test.yaml:4:15: px4.yaw_weight: got 1.5 (allowed: [0, 1]) (controller 'px4-cascade')"},
      {"cutoff 0", kHead + "controllers: [{type: px4-cascade, px4: {d_term_cutoff_hz: 0}}]\n",
       "test.yaml:3:59: controllers[0].px4.d_term_cutoff_hz: got 0 (allowed: > 0 (inf: off)) (controller "
       "'px4-cascade')"},
      {"k 0", kHead + "controllers: [{type: px4-cascade, px4: {yaw_rate: {k: 0}}}]\n",
       "test.yaml:3:55: controllers[0].px4.yaw_rate.k: got 0 (allowed: (0, 1e6]) (controller 'px4-cascade')"},
      // unknown keys and wrong types
      {"misspelled key", kHead + "px4: {rol_p: 1}\ncontrollers: [pid]\n",
       "test.yaml:3:7: px4.rol_p: unknown key 'rol_p' (allowed: roll_p, pitch_p, yaw_p, yaw_weight, "
       "roll_rate_max_rad_s, pitch_rate_max_rad_s, yaw_rate_max_rad_s, yaw_rate_feedforward, roll_rate, "
       "pitch_rate, yaw_rate, d_term_cutoff_hz, integrator_attenuation_rate_rad_s); did you mean 'roll_p'?"},
      {"unknown key of a rate map",
       kHead + "controllers: [{type: px4-cascade, px4: {pitch_rate: {integrator: 1}}}]\n",
       "test.yaml:3:54: controllers[0].px4.pitch_rate.integrator: unknown key 'integrator' (allowed: p, i, "
       "d, ff, k, integrator_limit)"},
      {"rate map not a map", kHead + "controllers: [{type: px4-cascade, px4: {roll_rate: 3}}]\n",
       "test.yaml:3:52: controllers[0].px4.roll_rate: expected a map, got a scalar"},
      {"bool not a bool", kHead + "controllers: [{type: px4-cascade, px4: {yaw_rate_feedforward: 1}}]\n",
       "test.yaml:3:63: controllers[0].px4.yaw_rate_feedforward: expected true or false, got '1'"},
      {"quoted number", kHead + "controllers: [{type: px4-cascade, px4: {roll_p: '5'}}]\n",
       "test.yaml:3:49: controllers[0].px4.roll_p: expected a number, got the quoted string '5'"},
      // settings of another family
      {"px4 on a pid entry", kHead + "controllers: [{type: pid, px4: {roll_p: 1}}]\n",
       "test.yaml:3:32: controllers[0].px4: px4 settings do not apply to a controller of type pid (it reads "
       "pid)"},
      {"px4 on an MPC entry", kHead + "controllers: [{type: afmpc, px4: {roll_p: 1}}]\n",
       "test.yaml:3:34: controllers[0].px4: px4 settings do not apply to a controller of type afmpc (it "
       "reads mpc)"},
      {"mpc on a px4 entry", kHead + "controllers: [{type: px4-cascade, mpc: {control_horizon: 2}}]\n",
       "test.yaml:3:40: controllers[0].mpc: mpc settings do not apply to a controller of type px4-cascade "
       "(it reads px4)"},
      {"pid on a px4 entry", kHead + "controllers: [{type: px4-cascade, pid: {anti_windup: false}}]\n",
       "test.yaml:3:40: controllers[0].pid: pid settings do not apply to a controller of type px4-cascade "
       "(it reads px4)"},
      // the shared block is checked even when no controller uses it
      {"unused shared block is read", kHead + "px4: {roll_rate: {p: x}}\ncontrollers: [pid]\n",
       "test.yaml:3:22: px4.roll_rate.p: expected a number, got 'x'"},
  };
  for (const BadSetting& c : cases) EXPECT_EQ(error_of(c.yaml), c.message) << c.what;
}

TEST(Px4Block, SetChangesASettingOfAnEntryOrTheSharedBlock) {
  const std::string yaml = kHead + "controllers: [pid, px4-cascade]\n";
  const std::vector<Override> overrides = {parse_override("controllers[1].px4.roll_p=5"),
                                           parse_override("px4.d_term_cutoff_hz=off"),
                                           parse_override("px4.yaw_rate.i=0.05")};
  const Scenario s = parse_scenario(yaml, "test.yaml", overrides);
  EXPECT_EQ(s.controllers[1].label, "px4-cascade");
  EXPECT_EQ(s.controllers[1].px4.roll_p, 5.0);
  EXPECT_EQ(s.controllers[1].px4.d_term_cutoff_hz, kInf);
  EXPECT_EQ(s.controllers[1].px4.yaw_rate.i, 0.05);
  EXPECT_EQ(error_of(yaml, {"controllers[1].px4.roll_p=-2"}),
            "--set controllers[1].px4.roll_p: controllers[1].px4.roll_p: got -2 (allowed: [0, 1e6]) "
            "(controller 'px4-cascade')");
  EXPECT_NE(error_of(yaml, {"px4.roll_rate.d_term_cutoff_hz=1"}).find("unknown key 'd_term_cutoff_hz'"),
            std::string::npos);
  EXPECT_EQ(error_of(yaml, {"controllers[0].px4.roll_p=5"}),
            "--set controllers[0].px4.roll_p: controllers[0].px4: px4 settings do not apply to a "
            "controller of type pid (it reads pid)");
}

TEST(Px4Block, ResolvedYamlReadsBackToTheSameSettings) {
  const Scenario s =
      parse_scenario(kHead +
                         "px4: {pitch_p: 4, yaw_rate: {ff: 0.01, integrator_limit: 0.2}}\n"
                         "controllers:\n"
                         "  - pid\n"
                         "  - {type: px4-cascade, label: a, px4: {yaw_rate_feedforward: true, "
                         "d_term_cutoff_hz: off, roll_rate: {k: 1.2, d: 0.0041}}}\n"
                         "  - {type: px4-cascade, label: b, px4: {integrator_attenuation_rate_rad_s: "
                         "off, roll_rate_max_rad_s: 3.0000000000000004}}\n"
                         "  - afmpc\n",
                     "test.yaml");
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("d_term_cutoff_hz: off"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("roll_rate: {p: 0.15, i: 0.2, d: 0.0041, ff: 0, k: 1.2, integrator_limit: 0.3}"),
            std::string::npos)
      << yaml;
  const Scenario again = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(again), yaml);
  ASSERT_EQ(again.controllers.size(), s.controllers.size());
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    EXPECT_EQ(again.controllers[i].type, s.controllers[i].type);
    EXPECT_EQ(again.controllers[i].label, s.controllers[i].label);
    EXPECT_EQ(fields(again.controllers[i].px4), fields(s.controllers[i].px4));
  }
  EXPECT_EQ(again.controllers[2].px4.roll_rate_max_rad_s, 3.0000000000000004);
  EXPECT_EQ(again.controllers[1].px4.pitch_p, 4.0);
}

TEST(Px4Block, TheFactoryBuildsTheCascadeWithThePapersTorqueBoxAsAuthority) {
  const Scenario s =
      parse_scenario(kHead +
                         "sample_time_s: 0.004\nintegration_step_s: 0.0005\n"
                         "controllers: [{type: px4-cascade, px4: {roll_p: 4, yaw_rate_feedforward: true}}]\n",
                     "test.yaml");
  const std::unique_ptr<Controller> built = make_controller(s.controllers[0], s);
  const auto* cascade = dynamic_cast<const Px4CascadeController*>(built.get());
  ASSERT_NE(cascade, nullptr);
  EXPECT_EQ(cascade->name(), "px4-cascade");
  EXPECT_EQ(cascade->torque_authority(), input_bounds(s.nominal).upper);
  EXPECT_EQ(cascade->sample_time_s(), 0.004);
  EXPECT_EQ(cascade->preview_length(), 2);
  EXPECT_EQ(fields(cascade->config()), fields(s.controllers[0].px4));
}

}  // namespace
}  // namespace afmpc::io
