#pragma once
/// Settings of the PID baseline (docs/experiments.md "Controllers").
#include "afmpc/scalar.hpp"
namespace afmpc {

/// Per-axis u = Kp e + Ki I - Kd w. The gains are not configured directly: they are designed in
/// code so that the three closed-loop poles of each axis's discretised double integrator with
/// integrator sit at z = closed_loop_pole (docs/paper-notes.md).
struct PidConfig {
  Real closed_loop_pole = 0.6;  ///< desired triple pole, 0 <= z < 1 (docs/experiments.md: 0.6)
  bool anti_windup = true;      ///< freeze the integrator while saturated in the direction of e
  void validate() const;        ///< throws ParameterError
};

}  // namespace afmpc
