#pragma once
/// The flight-realistic closed loop (docs/experiments.md "The flight suite F1-F4").
#include "afmpc/control/controller.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/trajectory.hpp"

namespace afmpc {

/// Runs `controller` against the flight-realistic parts of setup.flight (FlightSetup). At each
/// sample k = 0 .. N, t_k = k ts, with true state x_k (and rotor speeds omega_k):
///   y_k   = SensorModel::measure(x_k)           noisy and L samples late (the exact x_k if ideal);
///   u_k   = controller.step(y_k, r(t_k + j ts))  (timed with steady_clock);
///   v_k   = u_{k-1} with a computation delay (v_0 = 0), else u_k;
///   with a vehicle: (omega_cmd, T_a, u_a) = ControlAllocator::allocate(T(t_k), v_k) on the
///                   believed vehicle; the rotors follow omega_cmd (FlightPlant);
///   without one:    u_a = sat(v_k) to the true bounds, applied at once (Plant);
///   controller.observe_applied(u_a);  then, if k < N, the plant advances over [t_k, t_{k+1})
///   with d(t) = the setup's disturbance signal + the turbulence torque at each RK4 stage time.
/// The rotors start at the allocation of (T(0), 0). Noise and turbulence are drawn from
/// setup.flight.seed. The trajectory's rows hold the TRUE state; `applied` is u_a, `command` u_k;
/// trajectory.flight holds y_k, u_a, T_a, omega_cmd, omega_k, E omega_k^2 and the saturation.
/// Throws ParameterError from setup.validate() and the parts' constructors.
Trajectory run_flight_loop(const ClosedLoopSetup& setup, Controller& controller);

}  // namespace afmpc
