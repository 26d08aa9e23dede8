#pragma once
/// The simulated quadrotor: the nonlinear attitude model of paper §1 integrated with classic RK4
/// under a zero-order hold of the command (docs/experiments.md "Common to all experiments").
#include <functional>

#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/signal.hpp"

namespace afmpc {

/// Settings of the plant integrator.
struct PlantConfig {
  double integration_step_s = 1e-3;  ///< fixed RK4 step h [s] (docs/experiments.md: 1 ms); > 0, finite
  void validate() const;             ///< throws ParameterError("integration_step_s", ...)
};

/// The "true" quadrotor of a simulation.
///
/// Over one hold interval [t0, t0 + T) the plant integrates
///   x' = f_true(x, sat(u_cmd) + d(t))
/// with classic RK4 at the fixed step h, where f_true is `dynamics()` with the TRUE parameters,
/// sat() is InputBounds::saturate with the bounds of the TRUE parameters (held constant over the
/// interval: zero-order hold) and d(t) [N m] is the disturbance torque, evaluated as a continuous
/// signal at each RK4 stage time t_i, t_i + h/2, t_i + h/2, t_i + h (added after saturation).
/// Step times are computed as t0 + i h (no accumulation). The true parameters may differ from
/// the nominal ones a controller was designed with.
class Plant {
 public:
  /// Throws ParameterError when `true_params` or `config` is invalid (fields of QuadrotorParams
  /// prefixed "true_params.", "integration_step_s" for the config).
  Plant(const QuadrotorParams& true_params, PlantConfig config = {}, VectorSignal disturbance = {});

  [[nodiscard]] const QuadrotorParams& params() const noexcept { return params_; }
  [[nodiscard]] const InputBounds& bounds() const noexcept { return bounds_; }
  [[nodiscard]] double integration_step_s() const noexcept { return step_s_; }

  /// The torque actually applied for command u_cmd [N m]: sat(u_cmd) to the true bounds
  /// (a NaN component maps to 0). The disturbance is not included.
  [[nodiscard]] Input applied(const Input& u_cmd) const { return bounds_.saturate(u_cmd); }

  /// d(t) [N m], the disturbance torque at time t [s].
  [[nodiscard]] Input disturbance(double t) const { return disturbance_.evaluate(t); }

  /// The state at t0 + duration from x at t0 with the command u_cmd held (saturated via applied()).
  /// `duration` [s] must be a positive integer multiple of the integration step (relative slack
  /// 1e-9), else ParameterError("duration_s", ...). Saturating an already saturated torque is
  /// the identity, so passing an applied torque gives the same result.
  [[nodiscard]] State advance(const State& x, const Input& u_cmd, double t0, double duration) const;
  /// The same with the torque extra(t) [N m] added to d(t) at every RK4 stage time (the flight
  /// loop's turbulence); advance() above is this with extra = 0, bit for bit.
  [[nodiscard]] State advance(const State& x, const Input& u_cmd, double t0, double duration,
                              const std::function<Input(double)>& extra) const;

  /// Number of RK4 steps in `duration`; throws ParameterError("duration_s", ...) when it is not a
  /// positive integer multiple of the step (relative slack 1e-9).
  [[nodiscard]] long steps_in(double duration) const;

 private:
  /// RK4 over `duration` from (x, t0) with u + disturbance_at(t) at every stage time.
  template <class DisturbanceAt>
  State integrate(const State& x, const Input& u, double t0, double duration,
                  const DisturbanceAt& disturbance_at) const;

  QuadrotorParams params_;
  InputBounds bounds_;
  double step_s_;
  VectorSignal disturbance_;
};

/// n = round(duration / step) when duration is a positive integer multiple of step within relative
/// slack 1e-9 (|duration / step - n| <= 1e-9 n), else 0. Both arguments must be > 0 and finite.
[[nodiscard]] long integer_multiple(double duration, double step) noexcept;

}  // namespace afmpc
