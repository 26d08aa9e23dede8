#pragma once
/// The optional flight-realistic parts of a closed-loop run (docs/experiments.md "The flight
/// suite F1-F4"): a rotor-level vehicle with control allocation, a sensor chain with noise and
/// latency, a computation delay, and turbulence. With none of them set a run is the paper's
/// (run_closed_loop's torque plant, exact state, no delay), bit for bit.
#include <cstdint>
#include <optional>

#include "afmpc/model/control_allocation.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/sim/motor_model.hpp"
#include "afmpc/sim/sensor_model.hpp"
#include "afmpc/sim/signal.hpp"
#include "afmpc/sim/turbulence.hpp"

namespace afmpc {

/// The rotor-level vehicle: the flight stack's allocation turns the controller's torque into rotor
/// commands; the true motors follow them with a first-order lag (sim/flight_plant.hpp).
struct VehicleSetup {
  /// What the flight stack believes: the allocation's effectiveness matrix and rotor limits, and
  /// so the achieved torque fed back to the controller (the scenario's nominal parameters).
  QuadrotorParams believed;
  AllocationConfig allocation;  ///< frame and airmode (model/control_allocation.hpp)
  MotorConfig motor;            ///< the TRUE motors' time constants
  /// Collective thrust setpoint T(t) [N]; no terms: the hover thrust m g of `believed`.
  ScalarSignal thrust_n;

  /// T(t_k) [N].
  [[nodiscard]] double thrust_at(double t) const;
};

/// Which flight-realistic parts a run uses; the default is none.
struct FlightSetup {
  std::optional<VehicleSetup> vehicle;         ///< absent: torques applied at once (paper §1 plant)
  SensorConfig sensors;                        ///< ideal() (the default): the exact state, at once
  std::optional<TurbulenceConfig> turbulence;  ///< absent: no turbulence torque
  /// Seed of the sensor noise and turbulence streams (the scenario's seed, or a Monte Carlo
  /// draw's), so a run is reproducible per seed.
  std::uint64_t seed = 1;

  /// True when any part is set: run_closed_loop then runs the flight loop.
  [[nodiscard]] bool any() const;
  /// Throws ParameterError naming the field: "vehicle.believed.<field>", "vehicle.motor.<field>",
  /// "sensors.<field>" (SensorConfig::validate at ts), "turbulence.<field>". (The thrust signal's
  /// terms are checked with the other signals by ClosedLoopSetup::validate.)
  void validate(double sample_time_s) const;
};

}  // namespace afmpc
