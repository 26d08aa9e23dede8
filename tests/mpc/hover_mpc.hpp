#pragma once
// The MPC of the latency and motor-lag tests: the hover model, a fixed Np = 12 on Tp = 5 ts
// (0.24 s at 250 Hz), move weight 1, and an observer with lambda = 0.9 per sample when asked.
#include "afmpc/mpc/mpc_config.hpp"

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

}  // namespace afmpc::test
