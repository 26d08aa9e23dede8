#include "afmpc/sim/controller_factory.hpp"

#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/pid/pid_controller.hpp"

namespace afmpc {

ClosedLoopSetup closed_loop_setup(const Scenario& scenario) {
  ClosedLoopSetup setup;
  setup.true_params = scenario.plant;
  setup.sample_time_s = scenario.sample_time_s;
  setup.duration_s = scenario.duration_s;
  setup.integration_step_s = scenario.integration_step_s;
  setup.initial_state = scenario.initial_state;
  setup.reference = scenario.reference;
  setup.disturbance = scenario.disturbance;
  return setup;
}

std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Scenario& scenario) {
  switch (spec.kind) {
    case ControllerKind::pid:
      return std::make_unique<PidController>(scenario.nominal, scenario.sample_time_s, spec.pid);
    case ControllerKind::mpc:
    case ControllerKind::fuzzy_mpc:
    case ControllerKind::afmpc:
    case ControllerKind::do_afmpc:
      return std::make_unique<MpcController>(scenario.nominal, scenario.sample_time_s, spec.mpc, spec.label);
  }
  throw ParameterError("type", "pid, mpc, fuzzy-mpc, afmpc, do-afmpc", "unknown controller kind");
}

}  // namespace afmpc
