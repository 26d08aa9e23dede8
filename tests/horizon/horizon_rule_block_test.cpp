// In their own test program (tests/horizon/): the rules registered here would otherwise change
// the lists of names and keys that other programs' exact-message tests expect.
// `mpc.horizon.rule` names a registered rule, and a rule's own settings are keys of the block
// (docs/horizon-policies.md): read, located errors, the shared block, and the resolved round trip.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "io/scenario_error.hpp"

namespace afmpc::io {
namespace {

/// "test_band": the fixed horizon `initial`, with an own setting `band_rad` in [0, 1] (test only).
void register_band_rule() {
  static const bool registered = [] {
    register_horizon_rule({"test_band",
                           "fixed, with an own setting (test only)",
                           {{"band_rad", 0.1, 0.0, 1.0, false, "a band [rad]"}},
                           [](const HorizonRuleArgs& a) {
                             (void)a.parameter("band_rad");
                             return std::make_unique<FixedHorizon>(a.config().initial);
                           }});
    return true;
  }();
  (void)registered;
}

std::string names() {
  std::string text;
  for (const std::string& n : horizon_rule_names()) text += (text.empty() ? "" : ", ") + n;
  return text;
}

const std::string kHead = "name: t\nduration_s: 1\n";

TEST(HorizonRuleBlock, ARegisteredRuleAndItsOwnSettingAreReadAndWrittenBack) {
  register_band_rule();
  const Scenario s = parse_scenario(
      kHead +
          "controllers:\n  - {type: afmpc, label: b, mpc: {horizon: {rule: test_band, band_rad: 0.25}}}\n",
      "test.yaml");
  const HorizonConfig& h = s.controllers.at(0).mpc.horizon;
  EXPECT_EQ(h.rule, "test_band");
  EXPECT_EQ(h.parameter("band_rad"), 0.25);
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("band_rad: 0.25"), std::string::npos) << yaml;
  const Scenario again = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(again.controllers.at(0).mpc.horizon.parameter("band_rad"), 0.25);
  EXPECT_EQ(scenario_to_yaml(again), yaml);
}

TEST(HorizonRuleBlock, AnUnknownRuleIsRefusedAtItsLineWithTheRegisteredNames) {
  register_band_rule();
  EXPECT_EQ(error_of(kHead + "controllers:\n  - {type: afmpc, mpc: {horizon: {rule: test_bnad}}}\n"),
            "test.yaml:4:41: controllers[0].mpc.horizon.rule: unknown value 'test_bnad' (allowed: " +
                names() + "); did you mean 'test_band'?");
}

TEST(HorizonRuleBlock, AnOwnSettingOutOfRangeIsRefusedAtItsKey) {
  register_band_rule();
  EXPECT_EQ(
      error_of(kHead +
               "controllers:\n  - {type: afmpc, label: b, mpc: {horizon: {rule: test_band, band_rad: 2}}}\n"),
      "test.yaml:4:72: controllers[0].mpc.horizon.band_rad: got 2 (allowed: in [0, 1] (a band [rad])) "
      "(controller 'b')");
}

TEST(HorizonRuleBlock, AnEntrysSettingOfAnotherRuleIsRefusedAtItsKey) {
  register_band_rule();
  EXPECT_EQ(error_of(kHead + "controllers:\n  - {type: afmpc, label: a, mpc: {horizon: {band_rad: 0.2}}}\n"),
            "test.yaml:4:55: controllers[0].mpc.horizon.band_rad: not a setting of rule 'adaptive' "
            "(controllers[0].mpc.horizon.rule, the type's; its own: none)");
  EXPECT_EQ(
      error_of(kHead +
               "controllers:\n  - {type: afmpc, label: a, mpc: {horizon: {rule: fixed, band_rad: 0.2}}}\n"),
      "test.yaml:4:68: controllers[0].mpc.horizon.band_rad: not a setting of rule 'fixed' "
      "(controllers[0].mpc.horizon.rule; its own: none)");
}

TEST(HorizonRuleBlock, TheSharedBlockConfiguresOnlyTheEntriesWhoseRuleHasTheSetting) {
  register_band_rule();
  const Scenario s = parse_scenario(kHead +
                                        "controllers:\n  - afmpc\n  - {type: afmpc, label: b, mpc: {horizon: "
                                        "{rule: test_band}}}\nmpc:\n  horizon: {band_rad: 0.3}\n",
                                    "test.yaml");
  EXPECT_TRUE(s.controllers.at(0).mpc.horizon.parameters.empty());
  EXPECT_EQ(s.controllers.at(1).mpc.horizon.parameter("band_rad"), 0.3);
}

TEST(HorizonRuleBlock, ARuleCanBeChosenByOverride) {
  register_band_rule();
  const Scenario s = parse_scenario(kHead + "controllers: [afmpc]\n", "test.yaml",
                                    {parse_override("controllers[0].mpc.horizon.rule=test_band"),
                                     parse_override("controllers[0].mpc.horizon.band_rad=0.5")});
  EXPECT_EQ(s.controllers.at(0).mpc.horizon.rule, "test_band");
  EXPECT_EQ(s.controllers.at(0).mpc.horizon.parameter("band_rad"), 0.5);
}

}  // namespace
}  // namespace afmpc::io
