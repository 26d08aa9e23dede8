#include "afmpc/report/scenario_certificate.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "afmpc/io/config_error.hpp"

namespace afmpc {

void require_certifiable(const ControllerSpec& spec) {
  if (spec.uses_mpc()) return;
  throw io::ConfigError("--controller: '" + spec.label + "' is a " + spec.kind_name() +
                        " controller; certify applies to the MPC family");
}

MpcConfig certifiable_mpc(const ControllerSpec& spec, double sample_time_s) {
  require_certifiable(spec);
  return resolve_timing(spec.mpc, sample_time_s);
}

CertificateProblem scenario_certificate_problem(const Scenario& scenario, const ControllerSpec& spec,
                                                const MpcConfig& mpc) {
  CertificateProblem problem{spec.label, scenario.nominal, scenario.plant, scenario.sample_time_s, mpc};
  if (scenario.flight.vehicle) {
    const MotorConfig& motor = scenario.flight.vehicle->motor;
    problem.motor_time_constants_s.push_back(motor.spin_up_time_constant_s);
    if (motor.spin_down_time_constant_s != motor.spin_up_time_constant_s)
      problem.motor_time_constants_s.push_back(motor.spin_down_time_constant_s);
  }
  return problem;
}

void add_scenario_notes(StabilityCertificate& c, const Scenario& scenario) {
  const SensorConfig& sensors = scenario.flight.sensors;
  if (!sensors.ideal())
    c.not_covered.emplace_back(fmt::format(
        "the sensor chain (noise, gyro bias, latency {} samples{}): the loops feed back the exact state "
        "at once",
        sensors.latency_samples(scenario.sample_time_s),
        sensors.computation_delay ? ", computation delay" : ""));
  if (scenario.flight.turbulence)
    c.not_covered.emplace_back(
        "the turbulence torque: random, not in d_rate / ||d|| (sampled from the disturbance signal only)");
}

CertificateOptions scenario_certificate_options(const Scenario& scenario, double q_weight,
                                                std::optional<double> disturbance_rate) {
  CertificateOptions options;
  options.q_weight = q_weight;
  options.disturbance_rate = disturbance_rate.value_or(
      disturbance_rate_bound(scenario.disturbance, scenario.sample_time_s, scenario.duration_s));
  options.disturbance_bound =
      disturbance_magnitude_bound(scenario.disturbance, scenario.sample_time_s, scenario.duration_s);
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(e.what());
  }
  return options;
}

}  // namespace afmpc
