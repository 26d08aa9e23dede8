#pragma once
// The MPC of the latency and motor-lag tests: the hover model, a fixed Np = 12 on Tp = 5 ts
// (0.24 s at 250 Hz), move weight 1, and an observer with lambda = 0.9 per sample when asked.
#include <vector>

#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc::test {

inline MpcConfig hover_mpc_on_tp(bool observer) {
  MpcConfig c;
  c.model = PredictionModel::hover;
  c.horizon.rule = "fixed";
  c.horizon.initial = 12;
  c.prediction_step_samples = 5;
  c.move_weight = Input::Ones();
  if (observer) {
    c.observer = ObserverConfig{};
    c.observer->lambda = Input::Constant(0.9);
  }
  return c;
}

/// Heap allocations of 20 steps (each followed by observe_applied) after a first one, on a
/// reference held at (0.2, -0.1, 0.3) rad and a roll that moves by 0.01 rad per step.
inline std::size_t allocations_of_steps(MpcController& controller) {
  const std::vector<Output> reference(400, Output(0.2, -0.1, 0.3));
  State x = State::Zero();
  (void)controller.step(x, ReferencePreview(reference));
  const AllocationCounter scope;
  for (int k = 0; k < 20; ++k) {
    x(0) = 0.01 * k;
    const Command command = controller.step(x, ReferencePreview(reference));
    controller.observe_applied(command.torque);
  }
  return scope.allocations();
}

}  // namespace afmpc::test
