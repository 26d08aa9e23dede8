// In their own test program (tests/controller_types/): the types registered here would otherwise
// change the list of type names that other programs' exact-message tests expect.
// The controller-type registry: the built-in types, a program's own types (an MPC preset and a
// controller with its own settings), and the checks of a definition (docs/extending.md).
#include "afmpc/sim/controller_registry.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/report/scenario_certificate.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/sim/controller_factory.hpp"

namespace afmpc {
namespace {

/// A constant torque u = (level, 0, 0) [N m]: the simplest controller with an own setting.
class ConstantTorque final : public Controller {
 public:
  explicit ConstantTorque(double level) : level_(level) {}
  Command step(const State& /*x*/, const ReferencePreview& /*reference*/) noexcept override {
    Command c;
    c.torque = Input(level_, 0.0, 0.0);
    return c;
  }
  void reset() noexcept override {}
  [[nodiscard]] std::string_view name() const noexcept override { return "test-constant"; }
  [[nodiscard]] int preview_length() const noexcept override { return 1; }

 private:
  double level_;
};

/// Registers, once per test program: "test-constant" (own setting `level`, whose factory fails
/// numerically for level = 0.5) and "test-fuzzy-np5" (an MPC preset: T-S model, fixed Np = 5).
void register_test_types() {
  static const bool registered = [] {
    ControllerTypeDefinition constant;
    constant.name = "test-constant";
    constant.summary = "u = (level, 0, 0) (test only)";
    constant.parameters = {{"level", 0.0, -1.0, 1.0, false, "roll torque [N m]"}};
    constant.make = [](const ControllerBuildArgs& a) -> std::unique_ptr<Controller> {
      const double level = a.parameter("level");
      if (level == 0.5) throw std::runtime_error("level 0.5 is singular (test)");
      if (level == -0.5) return nullptr;
      return std::make_unique<ConstantTorque>(level);
    };
    register_controller_type(std::move(constant));
    ControllerTypeDefinition np5;
    np5.name = "test-fuzzy-np5";
    np5.block = SettingsBlock::mpc;
    np5.mpc_preset = [] {
      MpcConfig m = mpc_preset("fuzzy-mpc");
      m.horizon.initial = 5;
      return m;
    };
    np5.make = find_controller_type("fuzzy-mpc")->make;
    np5.preview_samples = find_controller_type("fuzzy-mpc")->preview_samples;
    register_controller_type(std::move(np5));
    return true;
  }();
  (void)registered;
}

std::string config_error(const std::string& yaml) {
  try {
    (void)io::parse_scenario(yaml, "t.yaml");
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "<none>";
}

const std::string kHead = "name: t\nduration_s: 2\nreference: {all: 0.1}\ncontrollers:\n";

TEST(ControllerRegistry, TheBuiltInTypesComeFirstWithTheirBlocksAndPresets) {
  const std::vector<std::string> names = controller_type_names();
  const std::vector<std::string> builtin = {"pid", "mpc", "fuzzy-mpc", "afmpc", "do-afmpc", "px4-cascade"};
  ASSERT_GE(names.size(), builtin.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 6), builtin);
  EXPECT_EQ(find_controller_type("pid")->block, SettingsBlock::pid);
  EXPECT_EQ(find_controller_type("px4-cascade")->block, SettingsBlock::px4);
  EXPECT_EQ(mpc_preset("mpc").model, PredictionModel::hover);
  EXPECT_EQ(mpc_preset("fuzzy-mpc").model, PredictionModel::fuzzy);
  EXPECT_EQ(mpc_preset("fuzzy-mpc").horizon.rule, "fixed");
  EXPECT_EQ(mpc_preset("afmpc").horizon.rule, "adaptive");
  EXPECT_FALSE(mpc_preset("afmpc").observer.has_value());
  EXPECT_TRUE(mpc_preset("do-afmpc").observer.has_value());
  EXPECT_EQ(find_controller_type("nope"), nullptr);
}

TEST(ControllerRegistry, MpcPresetOfANonMpcTypeNamesTheMpcTypes) {
  try {
    (void)mpc_preset("pid");
    FAIL() << "pid has no MPC preset";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "type");
    EXPECT_EQ(e.detail(), "'pid' is not an MPC type");
    EXPECT_EQ(e.allowed().rfind("one of mpc, fuzzy-mpc, afmpc, do-afmpc", 0), 0u) << e.allowed();
  }
}

TEST(ControllerRegistry, RefusesBadDefinitions) {
  auto refusal = [](ControllerTypeDefinition d) {
    try {
      register_controller_type(std::move(d));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<registered>");
  };
  const auto factory = [](const ControllerBuildArgs&) { return std::make_unique<ConstantTorque>(0.0); };
  ControllerTypeDefinition d;
  d.make = factory;
  d.name = "has space";
  EXPECT_EQ(refusal(d), "controller type 'has space': a name of letters, digits, '_' and '-'");
  d.name = "pid";
  EXPECT_EQ(refusal(d), "controller type 'pid' is already registered");
  d.name = "test-bad";
  d.block = SettingsBlock::pid;
  d.parameters = {{"k", 1.0, 0.0, 2.0, false, "k"}};
  EXPECT_EQ(refusal(d),
            "controller type 'test-bad': own settings are declared only by a type of SettingsBlock::own");
  d.parameters.clear();
  d.block = SettingsBlock::mpc;
  EXPECT_EQ(refusal(d), "controller type 'test-bad': an MPC type needs its mpc_preset");
  d.block = SettingsBlock::own;
  d.parameters = {{"k", 3.0, 0.0, 2.0, false, "k"}};
  EXPECT_EQ(refusal(d), "controller type 'test-bad', parameter 'k': the default lies outside the range");
  d.parameters.clear();
  d.make = nullptr;
  EXPECT_EQ(refusal(d), "controller type 'test-bad': no factory");
  EXPECT_EQ(find_controller_type("test-bad"), nullptr);
}

TEST(ControllerRegistry, AnOwnTypeReadsItsSettingsAndRunsBesideTheBuiltIns) {
  register_test_types();
  const Scenario s = io::parse_scenario(
      kHead + "  - pid\n  - {type: test-constant, label: c, settings: {level: 0.25}}\n  - test-constant\n",
      "t.yaml");
  ASSERT_EQ(s.controllers.size(), 3u);
  EXPECT_EQ(s.controllers[1].block(), SettingsBlock::own);
  EXPECT_FALSE(s.controllers[1].uses_mpc());
  const std::vector<io::RunRecord> runs = run_scenario(s);
  ASSERT_EQ(runs.size(), 3u);
  for (const TrajectorySample& k : runs[1].trajectory.samples) EXPECT_EQ(k.command, Input(0.25, 0.0, 0.0));
  for (const TrajectorySample& k : runs[2].trajectory.samples)
    EXPECT_EQ(k.command, Input::Zero());  // default
  EXPECT_THROW(require_certifiable(s.controllers[1]), io::ConfigError);
}

TEST(ControllerRegistry, AnOwnTypesBadSettingsAndFailedDesignAreReportedAtTheirKeys) {
  register_test_types();
  EXPECT_EQ(config_error(kHead + "  - {type: test-constant, settings: {level: 2}}\n"),
            "t.yaml:5:45: controllers[0].settings.level: got 2 (allowed: in [-1, 1] (roll torque [N m])) "
            "(controller 'test-constant')");
  EXPECT_EQ(config_error(kHead + "  - {type: test-constant, settings: {levle: 0}}\n"),
            "t.yaml:5:38: controllers[0].settings.levle: unknown key 'levle' (allowed: level); did you mean "
            "'level'?");
  EXPECT_EQ(
      config_error(kHead + "  - {type: test-constant, settings: {level: 0.5}}\n"),
      "t.yaml:5:37: controllers[0].settings: the controller design failed: level 0.5 is singular (test) "
      "(allowed: settings the controller can be built from; it depends on this settings block, nominal "
      "and sample_time_s) (controller 'test-constant')");
  EXPECT_EQ(
      config_error(kHead + "  - {type: test-constant, settings: {level: -0.5}}\n"),
      "t.yaml:5:37: controllers[0].settings: the controller design failed: type 'test-constant' built no "
      "controller (allowed: settings the controller can be built from; it depends on this settings "
      "block, nominal and sample_time_s) (controller 'test-constant')");
  EXPECT_EQ(config_error(kHead + "  - {type: pid, settings: {level: 0}}\n"),
            "t.yaml:5:27: controllers[0].settings: own settings do not apply to a controller of type pid "
            "(it reads pid)");
}

TEST(ControllerRegistry, AnUnregisteredTypeInASpecIsRefusedAtItsEntry) {
  Scenario s = io::parse_scenario(kHead + "  - pid\n", "t.yaml");
  s.controllers[0].type = "nope";
  try {
    s.validate();
    FAIL() << "an unregistered type validates";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "controllers[0].type");
    EXPECT_EQ(e.detail(), "got 'nope'");
  }
}

TEST(ControllerRegistry, AnMpcPresetTypeIsTheMpcItStandsForAndIsCertifiable) {
  register_test_types();
  // The registered preset and the built-in type with the same settings written out: two routes
  // to one configuration, so the runs agree bit for bit.
  const Scenario s =
      io::parse_scenario(kHead +
                             "  - {type: test-fuzzy-np5, label: preset}\n"
                             "  - {type: fuzzy-mpc, label: written, mpc: {horizon: {initial: 5}}}\n",
                         "t.yaml");
  EXPECT_TRUE(s.controllers[0].uses_mpc());
  EXPECT_NO_THROW(require_certifiable(s.controllers[0]));
  const std::vector<io::RunRecord> runs = run_scenario(s);
  ASSERT_EQ(runs.size(), 2u);
  ASSERT_EQ(runs[0].trajectory.size(), runs[1].trajectory.size());
  for (std::size_t k = 0; k < runs[0].trajectory.size(); ++k) {
    EXPECT_EQ(runs[0].trajectory[k].diagnostics.horizon, 5);
    EXPECT_EQ(runs[0].trajectory[k].command, runs[1].trajectory[k].command) << "k = " << k;
  }
  // The shared mpc block applies to it like to any MPC type, and the writer keeps its type.
  const Scenario shared =
      io::parse_scenario(kHead + "  - test-fuzzy-np5\nmpc: {control_horizon: 2}\n", "t.yaml");
  EXPECT_EQ(shared.controllers[0].mpc.control_horizon, 2);
  const Scenario again = io::parse_scenario(io::scenario_to_yaml(shared), "again.yaml");
  EXPECT_EQ(again.controllers[0].type, "test-fuzzy-np5");
  EXPECT_EQ(again.controllers[0].mpc.horizon.initial, 5);
  EXPECT_EQ(again.controllers[0].mpc.control_horizon, 2);
}

}  // namespace
}  // namespace afmpc
