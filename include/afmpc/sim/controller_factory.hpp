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

/// The controller of `spec`, built by its registered type (controller_registry.hpp) on the
/// scenario's nominal parameters and ts.
/// Throws ParameterError for settings the controller rejects (its struct's field names), and
/// ParameterError(<the type's block: "pid", "mpc", "px4" or "settings">, <what the design depends on>, "the
/// controller design failed: ...") when the design fails numerically on settings each within range: a
/// singular matrix, a failed factorisation, a non-finite gain, model or bound.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Scenario& scenario);

/// Builds the closed-loop set-up, the plant and every controller of a validated scenario once, as
/// a run would (nothing is simulated), so that whatever fails to build fails at load. Throws
/// ParameterError with the scenario's key path: "controllers[i].mpc" (or ".pid") for a failed
/// design, "plant.<field>" for the plant.
void check_buildable(const Scenario& scenario);

}  // namespace afmpc
