#include "afmpc/sim/controller_factory.hpp"

#include <cmath>
#include <string>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/pid/pid_controller.hpp"
#include "afmpc/sim/plant.hpp"

namespace afmpc {
namespace {

// What a design depends on, for the message of a design that fails on settings each in range.
const char* const kMpcDesignKeys =
    "settings the design can solve; it depends on output_weight, input_weight, move_weight, control_horizon, "
    "horizon.initial and fuzzy of this mpc block, nominal and sample_time_s";
const char* const kPidDesignKeys =
    "settings the design can solve; it depends on closed_loop_pole of this pid block, nominal and "
    "sample_time_s";
const char* const kPx4DesignKeys =
    "settings the controller can be built from; it depends on this px4 block, nominal (the torque "
    "authority) and sample_time_s";

[[noreturn]] void design_failed(const ControllerSpec& spec, const std::string& what) {
  const std::string problem = "the controller design failed: " + what;
  if (spec.kind == ControllerKind::pid) throw ParameterError("pid", kPidDesignKeys, problem);
  if (spec.kind == ControllerKind::px4_cascade) throw ParameterError("px4", kPx4DesignKeys, problem);
  throw ParameterError("mpc", kMpcDesignKeys, problem);
}

/// The designed matrices and limits of an MPC are finite (they feed every QP of a run).
void check_finite(const ControllerSpec& spec, const MpcController& c) {
  if (!c.compensation_gain().allFinite()) design_failed(spec, "the compensation gain K_d is not finite");
  if (!c.bounds().upper.allFinite() || !c.rate_limit().allFinite())
    design_failed(spec, "the torque bounds or rate limits are not finite");
  for (int i = 0; i < c.model().rule_count(); ++i) {
    const DiscreteAffineModel& m = c.model().local_model(i);
    if (!m.a.allFinite() || !m.b.allFinite() || !m.r.allFinite()) {
      design_failed(spec, "local model " + std::to_string(i) + " of the prediction model is not finite");
    }
  }
}

void check_finite(const ControllerSpec& spec, const PidController& c) {
  for (const PidGains& g : c.gains()) {
    if (!std::isfinite(g.kp) || !std::isfinite(g.ki) || !std::isfinite(g.kd))
      design_failed(spec, "the PID gains are not finite");
  }
  if (!c.bounds().upper.allFinite()) design_failed(spec, "the torque bounds are not finite");
}

void check_finite(const ControllerSpec& spec, const Px4CascadeController& c) {
  if (!c.torque_authority().allFinite()) design_failed(spec, "the torque authority is not finite");
}

template <typename Built, typename... Args>
std::unique_ptr<Controller> build(const ControllerSpec& spec, Args&&... args) {
  std::unique_ptr<Built> controller;
  try {
    controller = std::make_unique<Built>(std::forward<Args>(args)...);
  } catch (const ParameterError&) {
    throw;  // a setting out of its range: the struct's own message
  } catch (const std::exception& e) {
    design_failed(spec, e.what());  // a singular matrix, a failed factorisation, ...
  }
  check_finite(spec, *controller);
  return controller;
}

/// The plant's errors name "true_params.x": in a scenario that is "plant.x".
ParameterError as_plant_error(const ParameterError& e) {
  const std::string prefix = "true_params.";
  if (e.field().rfind(prefix, 0) != 0) return e;
  return ParameterError("plant." + e.field().substr(prefix.size()), e.allowed(), e.detail());
}

}  // namespace

ClosedLoopSetup closed_loop_setup(const Scenario& scenario) {
  ClosedLoopSetup setup;
  setup.true_params = scenario.plant;
  setup.sample_time_s = scenario.sample_time_s;
  setup.duration_s = scenario.duration_s;
  setup.integration_step_s = scenario.integration_step_s;
  setup.initial_state = scenario.initial_state;
  setup.reference = scenario.reference;
  setup.disturbance = scenario.disturbance;
  setup.flight = scenario.flight;
  setup.flight.seed = scenario.seed;
  if (setup.flight.vehicle) setup.flight.vehicle->believed = scenario.nominal;
  return setup;
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Scenario& scenario) {
  switch (spec.kind) {
    case ControllerKind::pid:
      return build<PidController>(spec, scenario.nominal, scenario.sample_time_s, spec.pid);
    case ControllerKind::mpc:
    case ControllerKind::fuzzy_mpc:
    case ControllerKind::afmpc:
    case ControllerKind::do_afmpc:
      return build<MpcController>(spec, scenario.nominal, scenario.sample_time_s, spec.mpc, spec.label);
    case ControllerKind::px4_cascade:
      // Torque authority: the paper's box input_bounds(nominal).upper (docs/px4-cascade.md).
      return build<Px4CascadeController>(spec, spec.px4, scenario.nominal, scenario.sample_time_s);
  }
  throw ParameterError("type", "pid, mpc, fuzzy-mpc, afmpc, do-afmpc, px4-cascade",
                       "unknown controller kind");
}

void check_buildable(const Scenario& scenario) {
  try {
    closed_loop_setup(scenario).validate();
    const Plant plant(scenario.plant, PlantConfig{scenario.integration_step_s}, scenario.disturbance);
  } catch (const ParameterError& e) {
    throw as_plant_error(e);
  }
  for (std::size_t i = 0; i < scenario.controllers.size(); ++i) {
    try {
      (void)make_controller(scenario.controllers[i], scenario);
    } catch (const ParameterError& e) {
      throw e.nested_in("controllers[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace afmpc
