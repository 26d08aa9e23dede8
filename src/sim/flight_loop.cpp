#include "afmpc/sim/flight_loop.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "afmpc/model/control_allocation.hpp"
#include "afmpc/model/rotor_geometry.hpp"
#include "afmpc/sim/delay_line.hpp"
#include "afmpc/sim/flight_plant.hpp"
#include "afmpc/sim/plant.hpp"
#include "afmpc/sim/sensor_model.hpp"
#include "afmpc/sim/turbulence.hpp"
#include "loop_parts.hpp"

namespace afmpc {
namespace {

/// What the actuators do with the command v_k of one sample.
struct Actuation {
  Input achieved = Input::Zero();  ///< u_a [N m]
  double thrust_n = 0.0;
  RotorSpeeds rotor_command = RotorSpeeds::Zero();
  bool rotor_saturated = false;
};

/// The parts of one flight run, built from the setup; the torque plant or the rotor plant.
class FlightWorld {
 public:
  explicit FlightWorld(const ClosedLoopSetup& setup)
      : setup_(setup),
        torque_plant_(setup.true_params, PlantConfig{setup.integration_step_s}, setup.disturbance),
        sensors_(setup.flight.sensors, setup.sample_time_s, setup.flight.seed),
        computation_delay_(setup.flight.sensors.computation_delay) {
    if (const auto& v = setup.flight.vehicle) {
      allocator_.emplace(v->believed, v->allocation);
      rotor_plant_.emplace(setup.true_params, v->allocation.frame, v->motor, setup.integration_step_s);
    }
    if (setup.flight.turbulence) {
      turbulence_.emplace(*setup.flight.turbulence, setup.integration_step_s, setup.duration_s,
                          setup.flight.seed);
    }
  }

  [[nodiscard]] FlightState initial_state() const {
    FlightState s{setup_.initial_state, RotorSpeeds::Zero()};
    if (allocator_)
      s.rotor_speed = allocator_->allocate(setup_.flight.vehicle->thrust_at(0.0), Input::Zero()).omega_cmd;
    return s;
  }

  State measure(const State& truth) noexcept { return sensors_.measure(truth); }

  Actuation actuate(const Input& command, double t) noexcept {
    const Input v = computation_delay_ ? delayed_.apply(command) : command;
    Actuation a;
    if (!allocator_) {
      a.achieved = torque_plant_.applied(v);
      return a;
    }
    const Allocation alloc = allocator_->allocate(setup_.flight.vehicle->thrust_at(t), v);
    a.achieved = alloc.torque_nm;
    a.thrust_n = alloc.thrust_n;
    a.rotor_command = alloc.omega_cmd;
    const QuadrotorParams& believed = setup_.flight.vehicle->believed;
    a.rotor_saturated = (alloc.omega_cmd.array() <= believed.omega_min * (1.0 + 1e-9)).any() ||
                        (alloc.omega_cmd.array() >= believed.omega_max * (1.0 - 1e-9)).any();
    return a;
  }

  /// d(t): the setup's signal plus the turbulence [N m].
  [[nodiscard]] Input disturbance(double t) const {
    const Input signal = torque_plant_.disturbance(t);
    return turbulence_ ? Input(signal + turbulence_->at(t)) : signal;
  }

  [[nodiscard]] Input rotor_torque(const FlightState& s) const {
    return rotor_plant_ ? Input(rotor_plant_->produced(s.rotor_speed).tail<3>()) : Input::Zero();
  }

  [[nodiscard]] FlightState advance(const FlightState& s, const Actuation& a, double t) const {
    const double ts = setup_.sample_time_s;
    if (rotor_plant_) {
      const auto d = [this](double time) { return disturbance(time); };
      return rotor_plant_->advance(s, a.rotor_command, t, ts, d).state;
    }
    if (!turbulence_) return {torque_plant_.advance(s.x, a.achieved, t, ts), s.rotor_speed};
    const auto extra = [this](double time) { return turbulence_->at(time); };
    return {torque_plant_.advance(s.x, a.achieved, t, ts, extra), s.rotor_speed};
  }

 private:
  const ClosedLoopSetup& setup_;
  Plant torque_plant_;
  std::optional<ControlAllocator> allocator_;
  std::optional<FlightPlant> rotor_plant_;
  std::optional<TurbulenceTorque> turbulence_;
  SensorModel sensors_;
  bool computation_delay_;
  CommandDelay delayed_;
};

}  // namespace

Trajectory run_flight_loop(const ClosedLoopSetup& setup, Controller& controller) {
  const long n = setup.sample_count();
  const double ts = setup.sample_time_s;
  FlightWorld world(setup);

  Trajectory trajectory = detail::sized_trajectory(controller, ts, n);
  trajectory.flight.resize(static_cast<std::size_t>(n) + 1);
  detail::PreviewBuffer preview(controller, setup.reference, ts);

  controller.reset();
  FlightState state = world.initial_state();
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * ts;
    TrajectorySample& row = trajectory.samples[static_cast<std::size_t>(k)];
    const State measured = world.measure(state.x);
    const Command command = detail::timed_step(controller, measured, preview.at(t), row.step_wall_time_s);
    const Actuation actuation = world.actuate(command.torque, t);
    controller.observe_applied(actuation.achieved);

    row.t_s = t;
    row.x = state.x;
    row.reference = preview.current();
    row.command = command.torque;
    row.applied = actuation.achieved;
    row.disturbance = world.disturbance(t);
    row.diagnostics = command.diagnostics;
    trajectory.flight[static_cast<std::size_t>(k)] = FlightSample{
        measured,          actuation.achieved,        actuation.thrust_n,       actuation.rotor_command,
        state.rotor_speed, world.rotor_torque(state), actuation.rotor_saturated};

    if (k < n) state = world.advance(state, actuation, t);
  }
  return trajectory;
}

}  // namespace afmpc
