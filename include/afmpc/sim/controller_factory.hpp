#pragma once
/// Builds the plant set-up and the controllers of a scenario (docs/architecture.md: the factory sits in
/// sim, above mpc and pid, so no controller knows the others).
#include <memory>

#include "afmpc/control/controller.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

/// The closed-loop set-up of a scenario: true plant, timing, initial state and signals.
ClosedLoopSetup closed_loop_setup(const Scenario& scenario);

/// The controller of `spec`, designed on the scenario's nominal parameters and ts.
/// Throws ParameterError for settings the controller rejects.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Scenario& scenario);

}  // namespace afmpc
