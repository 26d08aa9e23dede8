#include "afmpc/sim/flight_plant.hpp"

#include <string>

#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

FlightState operator+(const FlightState& s, const FlightDerivative& d) {
  return {s.x + d.x, s.rotor_speed + d.rotor_speed};
}

FlightDerivative operator*(double h, const FlightDerivative& d) { return {h * d.x, h * d.rotor_speed}; }

}  // namespace

FlightPlant::FlightPlant(const QuadrotorParams& true_params, RotorFrame frame, MotorConfig motor,
                         double integration_step_s)
    : rigid_body_(true_params, PlantConfig{integration_step_s}),
      frame_(frame),
      motor_(motor),
      effectiveness_(effectiveness_matrix(rigid_body_.params(), frame)) {
  const double tau = motor_.config().fastest_time_constant_s();
  if (integration_step_s > tau) {
    throw ParameterError("integration_step_s",
                         "> 0 and <= the fastest motor time constant (" + format_number(tau) + " s)",
                         "got " + format_number(integration_step_s));
  }
}

RotorSpeeds FlightPlant::applied_command(const RotorSpeeds& omega_cmd) const noexcept {
  return omega_cmd.cwiseMax(params().omega_min).cwiseMin(params().omega_max);
}

Eigen::Vector4d FlightPlant::produced(const RotorSpeeds& omega) const noexcept {
  return effectiveness_ * omega.cwiseAbs2();
}

FlightDerivative FlightPlant::derivative(const FlightState& state, const RotorSpeeds& applied_cmd,
                                         const Input& disturbance_nm) const noexcept {
  const Input rotor_torque = effectiveness_.bottomRows<3>() * state.rotor_speed.cwiseAbs2();
  return {dynamics(params(), state.x, rotor_torque + disturbance_nm),
          motor_.derivative(state.rotor_speed, applied_cmd)};
}

FlightStep FlightPlant::advance(const FlightState& state, const RotorSpeeds& omega_cmd, double t0,
                                double duration, const DisturbanceTorque& disturbance) const {
  const long n = rigid_body_.steps_in(duration);
  if (!omega_cmd.allFinite()) {
    throw ParameterError("omega_cmd", "finite [rad/s]", "got a NaN or infinite rotor speed command");
  }
  const RotorSpeeds cmd = applied_command(omega_cmd);
  const double h = rigid_body_.integration_step_s();
  auto f = [&](const FlightState& s, double t) {
    return derivative(s, cmd, disturbance ? disturbance(t) : Input(Input::Zero()));
  };
  FlightState s = state;
  for (long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    const FlightDerivative k1 = f(s, t);
    const FlightDerivative k2 = f(s + (0.5 * h) * k1, t + 0.5 * h);
    const FlightDerivative k3 = f(s + (0.5 * h) * k2, t + 0.5 * h);
    const FlightDerivative k4 = f(s + h * k3, t + h);
    s.x += (h / 6.0) * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    s.rotor_speed +=
        (h / 6.0) * (k1.rotor_speed + 2.0 * k2.rotor_speed + 2.0 * k3.rotor_speed + k4.rotor_speed);
  }
  const Eigen::Vector4d end = produced(s.rotor_speed);
  return {s, end(0), end.tail<3>()};
}

}  // namespace afmpc
