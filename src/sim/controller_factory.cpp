#include "afmpc/sim/controller_factory.hpp"

#include <exception>
#include <string>

#include "afmpc/sim/controller_registry.hpp"
#include "afmpc/sim/plant.hpp"

namespace afmpc {
namespace {

/// What a design depends on, for the message of a design that fails on settings each in range.
const char* design_keys(SettingsBlock block) {
  switch (block) {
    case SettingsBlock::pid:
      return "settings the design can solve; it depends on closed_loop_pole of this pid block, nominal and "
             "sample_time_s";
    case SettingsBlock::mpc:
      return "settings the design can solve; it depends on output_weight, input_weight, move_weight, "
             "control_horizon, horizon.initial and fuzzy of this mpc block, nominal and sample_time_s";
    case SettingsBlock::px4:
      return "settings the controller can be built from; it depends on this px4 block, nominal (the torque "
             "authority) and sample_time_s";
    case SettingsBlock::own:
      break;
  }
  return "settings the controller can be built from; it depends on this settings block, nominal and "
         "sample_time_s";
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
  const std::shared_ptr<const ControllerTypeDefinition> type = require_controller_type(spec.type);
  std::unique_ptr<Controller> controller;
  try {
    controller = type->make(ControllerBuildArgs(spec, scenario, type->parameters));
  } catch (const ParameterError&) {
    throw;  // a setting out of its range: the struct's own message
  } catch (const std::exception& e) {
    // A singular matrix, a failed factorisation, a non-finite gain, model or bound.
    throw ParameterError(settings_block_name(type->block), design_keys(type->block),
                         std::string("the controller design failed: ") + e.what());
  }
  if (!controller) {
    throw ParameterError(settings_block_name(type->block), design_keys(type->block),
                         "the controller design failed: type '" + type->name + "' built no controller");
  }
  return controller;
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
