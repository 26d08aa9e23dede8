#include "builtin_controllers.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/mpc/mpc_timing.hpp"
#include "afmpc/pid/pid_controller.hpp"

namespace afmpc::detail {
namespace {

/// A design that produced something unusable: make_controller() reports it at the block.
[[noreturn]] void not_finite(const std::string& what) { throw std::runtime_error(what + " is not finite"); }

/// The designed matrices and limits of an MPC are finite (they feed every QP of a run).
void check_finite(const MpcController& c) {
  if (!c.compensation_gain().allFinite()) not_finite("the compensation gain K_d");
  if (!c.bounds().upper.allFinite() || !c.rate_limit().allFinite())
    not_finite("the torque bounds or rate limits");
  for (int i = 0; i < c.model().rule_count(); ++i) {
    const DiscreteAffineModel& m = c.model().local_model(i);
    if (!m.a.allFinite() || !m.b.allFinite() || !m.r.allFinite())
      not_finite("local model " + std::to_string(i) + " of the prediction model");
  }
}

void check_finite(const PidController& c) {
  for (const PidGains& g : c.gains()) {
    if (!std::isfinite(g.kp) || !std::isfinite(g.ki) || !std::isfinite(g.kd)) not_finite("the PID gains");
  }
  if (!c.bounds().upper.allFinite()) not_finite("the torque bounds");
}

void check_finite(const Px4CascadeController& c) {
  if (!c.torque_authority().allFinite()) not_finite("the torque authority");
}

template <typename Built, typename... Args>
std::unique_ptr<Controller> build_checked(Args&&... args) {
  auto controller = std::make_unique<Built>(std::forward<Args>(args)...);
  check_finite(*controller);
  return controller;
}

/// An MPC reads up to Np_max prediction steps of m samples (its settings validated).
int mpc_preview_samples(const ControllerBuildArgs& a) {
  const MpcConfig resolved = resolve_timing(a.spec().mpc, a.sample_time_s());
  return resolved.horizon.capacity(HorizonTiming{a.sample_time_s(), resolved.prediction_step_samples}) *
         resolved.prediction_step_samples;
}

/// One of the paper's MPC family: a preset of MpcConfig (docs/experiments.md "Controllers").
ControllerTypeDefinition mpc_type(const char* name, const char* summary, PredictionModel model,
                                  const char* rule, bool observer) {
  ControllerTypeDefinition d;
  d.name = name;
  d.summary = summary;
  d.block = SettingsBlock::mpc;
  d.mpc_preset = [model, rule, observer] {
    MpcConfig m;
    m.model = model;
    m.horizon.rule = rule;
    if (observer) m.observer = ObserverConfig{};
    return m;
  };
  d.make = [](const ControllerBuildArgs& a) {
    return build_checked<MpcController>(a.nominal(), a.sample_time_s(), a.spec().mpc, a.spec().label);
  };
  d.preview_samples = mpc_preview_samples;
  return d;
}

}  // namespace

std::vector<ControllerTypeDefinition> builtin_controller_types() {
  std::vector<ControllerTypeDefinition> types;
  ControllerTypeDefinition pid;
  pid.name = "pid";
  pid.summary = "per-axis PID on the nominal linearisation (paper §5 baseline)";
  pid.block = SettingsBlock::pid;
  pid.make = [](const ControllerBuildArgs& a) {
    return build_checked<PidController>(a.nominal(), a.sample_time_s(), a.spec().pid);
  };
  types.push_back(std::move(pid));
  types.push_back(
      mpc_type("mpc", "linear MPC on the hover model, fixed Np", PredictionModel::hover, "fixed", false));
  types.push_back(
      mpc_type("fuzzy-mpc", "MPC on the T-S fuzzy model, fixed Np", PredictionModel::fuzzy, "fixed", false));
  types.push_back(mpc_type("afmpc", "fuzzy MPC with the adaptive horizon (paper §3.2)",
                           PredictionModel::fuzzy, "adaptive", false));
  types.push_back(mpc_type("do-afmpc", "AFMPC with the disturbance observer (paper §3.3)",
                           PredictionModel::fuzzy, "adaptive", true));
  ControllerTypeDefinition px4;
  px4.name = "px4-cascade";
  px4.summary = "PX4's cascaded attitude P / rate PID (docs/px4-cascade.md)";
  px4.block = SettingsBlock::px4;
  px4.make = [](const ControllerBuildArgs& a) {
    // Torque authority: the paper's box input_bounds(nominal).upper (docs/px4-cascade.md).
    return build_checked<Px4CascadeController>(a.spec().px4, a.nominal(), a.sample_time_s());
  };
  px4.preview_samples = [](const ControllerBuildArgs& a) {
    return a.spec().px4.yaw_rate_feedforward ? 2 : 1;
  };
  types.push_back(std::move(px4));
  return types;
}

}  // namespace afmpc::detail
