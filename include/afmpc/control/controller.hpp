#pragma once
/// The interface every attitude controller implements (docs/architecture.md "Interfaces").
#include <string_view>

#include "afmpc/control/command.hpp"
#include "afmpc/control/reference_preview.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// A discrete-time attitude controller sampled every ts.
///
/// Contract of step(): called once per sample t_k with the measured state x(t_k) and the
/// preview r(t_k + j ts), j = 0 .. preview_length()-1. It returns a finite torque within the
/// input bounds, never throws and performs no heap allocation; faults (non-finite measurement,
/// QP not optimal) are reported in the diagnostics and handled by a documented fallback.
class Controller {
 public:
  virtual ~Controller() = default;

  virtual Command step(const State& x, const ReferencePreview& reference) noexcept = 0;

  /// The torque actually applied to the vehicle for the command of the latest step() [N m], body
  /// x, y, z. Called by the closed loop after control allocation, before the next step(), so that
  /// observers and anti-windup see saturation the controller's own clamp does not know about
  /// (rotor limits, allocation priorities). Optional: a loop without allocation need not call it,
  /// and a controller must behave as documented without it. Must not allocate; a non-finite
  /// value must be ignored. The default ignores the feedback.
  virtual void observe_applied(const Input& /*achieved_torque_nm*/) noexcept {}

  /// Return to the state after construction (integrators, observer, warm start, horizon).
  virtual void reset() noexcept = 0;

  /// Short identifier, e.g. "pid", "mpc", "afmpc", "do-afmpc".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;

  /// Number of preview samples the controller reads at most (1 + its maximum horizon).
  [[nodiscard]] virtual int preview_length() const noexcept = 0;
};

}  // namespace afmpc
