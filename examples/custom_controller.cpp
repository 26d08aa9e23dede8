// Adding a controller type in one file (docs/extending.md "A controller type"): a Controller
// class, its registration under a name with its own settings, and a scenario that names it next
// to the built-in types. Nothing in the library is edited: the scenario reader accepts the type
// and its `settings` keys (checked against the declared ranges at their line), the runner and
// the report treat it like any other row, and the resolved-scenario writer writes it back.
// Built by the build (tests/CMakeLists.txt) and run by the test examples.custom_controller,
// which checks what it prints.
//
// The controller, "pd": a decoupled PD law on each axis,
//   u_i = J_i (w^2 (r_i - eta_i) - 2 zeta w omega_i),   i = roll, pitch, yaw,
// with eta = (phi, theta, psi) [rad], omega = (p, q, r) [rad/s] and J_i the nominal inertias, so
// that each axis of the linearised plant J_i eta_i'' = u_i has the poles of s^2 + 2 zeta w s + w^2.
// The torque is clamped to the paper's box; a non-finite measurement gives zero torque, flagged.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/sim/controller_registry.hpp"

namespace {

class PdController final : public afmpc::Controller {
 public:
  PdController(const afmpc::QuadrotorParams& nominal, double natural_frequency_rad_s, double damping_ratio)
      : inertia_(nominal.inertia_xx, nominal.inertia_yy, nominal.inertia_zz),
        kp_(natural_frequency_rad_s * natural_frequency_rad_s),
        kd_(2.0 * damping_ratio * natural_frequency_rad_s),
        bounds_(afmpc::input_bounds(nominal)) {}

  afmpc::Command step(const afmpc::State& x, const afmpc::ReferencePreview& reference) noexcept override {
    afmpc::Command command;
    if (!x.allFinite()) {
      command.diagnostics.flags = afmpc::StepFlag::non_finite_measurement;
      return command;  // zero torque
    }
    const afmpc::Output& r = reference.current();
    afmpc::Input u;
    for (int i = 0; i < 3; ++i) u(i) = inertia_(i) * (kp_ * (r(i) - x(2 * i)) - kd_ * x(2 * i + 1));
    command.torque = bounds_.saturate(u);
    if (command.torque != u) command.diagnostics.flags = afmpc::StepFlag::command_saturated;
    return command;
  }
  void reset() noexcept override {}
  [[nodiscard]] std::string_view name() const noexcept override { return "pd"; }
  [[nodiscard]] int preview_length() const noexcept override { return 1; }

 private:
  afmpc::Input inertia_;
  double kp_, kd_;
  afmpc::InputBounds bounds_;
};

void register_pd() {
  afmpc::ControllerTypeDefinition pd;
  pd.name = "pd";
  pd.summary = "decoupled PD per axis with poles s^2 + 2 zeta w s + w^2";
  pd.block = afmpc::SettingsBlock::own;
  pd.parameters = {{"natural_frequency_rad_s", 3.0, 0.1, 50.0, false, "w of each axis [rad/s]"},
                   {"damping_ratio", 0.9, 0.1, 5.0, false, "zeta of each axis [-]"}};
  pd.make = [](const afmpc::ControllerBuildArgs& a) {
    return std::make_unique<PdController>(a.nominal(), a.parameter("natural_frequency_rad_s"),
                                          a.parameter("damping_ratio"));
  };
  afmpc::register_controller_type(std::move(pd));
}

// E2's reference (scenarios/e2_tracking.yaml), shortened to 20 s.
constexpr const char* kScenario = R"(name: pd-demo
sample_time_s: 0.2
duration_s: 20
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}
controllers:
  - pid
  - pd
  - {type: pd, label: pd-fast, settings: {natural_frequency_rad_s: 6}}
)";

/// The error a scenario text gives, or "" when it is read.
std::string error_of(const std::string& text) {
  try {
    (void)afmpc::io::parse_scenario(text, "bad.yaml");
  } catch (const afmpc::io::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

int main() {
  register_pd();
  int failures = 0;
  auto expect = [&failures](bool ok, const char* what) {
    if (!ok) std::printf("FAILED: %s\n", what);
    failures += ok ? 0 : 1;
  };
  // 1. By name, from a scenario file, beside a built-in type.
  const afmpc::Scenario scenario = afmpc::io::parse_scenario(kScenario, "pd-demo.yaml");
  double rmse_default = 0.0, rmse_fast = 0.0;
  for (const afmpc::io::RunRecord& run : afmpc::run_scenario(scenario)) {
    std::printf("%s (%s): RMSE phi %.4f theta %.4f psi %.4f rad\n", run.spec->label.c_str(),
                run.spec->type.c_str(), run.metrics.rmse(0), run.metrics.rmse(1), run.metrics.rmse(2));
    if (run.spec->label == "pd") rmse_default = run.metrics.rmse(0);
    if (run.spec->label == "pd-fast") rmse_fast = run.metrics.rmse(0);
  }
  // The tracking lag of a second-order loop at a frequency far below w falls as w grows.
  expect(rmse_fast > 0.0 && rmse_fast < rmse_default, "the faster PD tracks the sine more closely");
  // 2. The resolved scenario writes the type and its settings back, and reads back the same.
  const afmpc::Scenario again =
      afmpc::io::parse_scenario(afmpc::io::scenario_to_yaml(scenario), "again.yaml");
  expect(again.controllers.size() == 3 && again.controllers[2].type == "pd" &&
             again.controllers[2].settings.size() == 1 &&
             again.controllers[2].settings[0].key == "natural_frequency_rad_s" &&
             again.controllers[2].settings[0].value == 6.0,
         "the written scenario keeps the type and its settings");
  // 3. Bad settings are refused at their line, with the declared range or keys.
  const std::string head = "name: x\nduration_s: 1\nreference: {all: 0}\ncontrollers:\n";
  const std::string range = error_of(head + "  - {type: pd, settings: {damping_ratio: 9}}\n");
  const std::string key = error_of(head + "  - {type: pd, settings: {damping: 1}}\n");
  const std::string block = error_of(head + "  - {type: pd, mpc: {control_horizon: 2}}\n");
  std::printf("%s\n%s\n%s\n", range.c_str(), key.c_str(), block.c_str());
  expect(range.rfind("bad.yaml:5:42: controllers[0].settings.damping_ratio: got 9 (allowed: in [0.1, 5]",
                     0) == 0,
         "an out-of-range setting is refused at its key with the declared range");
  expect(key.rfind("bad.yaml:5:27: controllers[0].settings.damping: unknown key 'damping'", 0) == 0,
         "an undeclared key is refused at its key");
  expect(
      block.rfind("bad.yaml:5:21: controllers[0].mpc: mpc settings do not apply to a controller of type pd",
                  0) == 0,
      "a block the type does not read is refused");
  return failures == 0 ? 0 : 1;
}
