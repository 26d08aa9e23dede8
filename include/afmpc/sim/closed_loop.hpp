#pragma once
/// The closed-loop runner: a controller sampled every ts against the RK4 plant (docs/experiments.md).
#include "afmpc/control/controller.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/sim/flight_setup.hpp"
#include "afmpc/sim/signal.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// Everything a run needs besides the controller. Defaults: the paper's parameters and ts, 1 ms
/// RK4 step, start at rest, zero reference and no disturbance.
struct ClosedLoopSetup {
  QuadrotorParams true_params;          ///< the plant's parameters (may differ from the controller's)
  double sample_time_s = 0.2;           ///< ts [s] (paper §5); an integer multiple of the RK4 step
  double duration_s = 12.0;             ///< T [s]; an integer multiple of ts (relative slack 1e-9)
  double integration_step_s = 1e-3;     ///< RK4 step h [s]
  State initial_state = State::Zero();  ///< x(0), finite
  VectorSignal reference;               ///< r(t) [rad] on (phi, theta, psi)
  VectorSignal disturbance;             ///< d(t) [N m] on (u1, u2, u3), added after saturation
  FlightSetup flight;                   ///< rotors, sensors, delays, turbulence; none by default

  /// Throws ParameterError naming the field: "true_params.<field>", "sample_time_s" (> 0, finite,
  /// integer multiple of integration_step_s), "duration_s" (> 0, finite, integer multiple of ts),
  /// "integration_step_s" (> 0, finite), "initial_state" (finite),
  /// "reference.channels[i].terms[j].<field>" and the same for "disturbance" (finite values),
  /// "flight.<field>" (FlightSetup::validate) and "flight.vehicle.thrust_n.terms[j].<field>".
  void validate() const;

  /// N = duration / ts (the run has N + 1 samples). Calls validate().
  [[nodiscard]] long sample_count() const;
};

/// Runs `controller` in closed loop with the plant of `setup` (docs/experiments.md "Timing and
/// conventions"):
///   controller.reset();
///   for k = 0 .. N:  t_k = k ts;  preview_j = r(t_k + j ts), j = 0 .. max(1, preview_length())-1;
///                    u_k = controller.step(x(t_k), preview)   (timed with steady_clock);
///                    if k < N: x(t_{k+1}) = plant.advance(x(t_k), u_k, t_k, ts).
/// The preview buffer is allocated once and reused. At k = N the controller is stepped so the
/// row is complete, but its command is not applied. Throws ParameterError from validate().
/// When setup.flight.any(), the run is run_flight_loop's (sim/flight_loop.hpp) instead.
Trajectory run_closed_loop(const ClosedLoopSetup& setup, Controller& controller);

}  // namespace afmpc
