#include "afmpc/report/scenario_certificate.hpp"

#include <stdexcept>

#include "afmpc/io/config_error.hpp"

namespace afmpc {

void require_certifiable(const ControllerSpec& spec) {
  if (is_mpc_kind(spec.kind)) return;
  throw io::ConfigError("--controller: '" + spec.label + "' is a " +
                        (spec.kind == ControllerKind::pid ? "PID" : controller_kind_name(spec.kind)) +
                        " controller; certify applies to the MPC family");
}

MpcConfig certifiable_mpc(const ControllerSpec& spec, double sample_time_s) {
  require_certifiable(spec);
  return resolve_timing(spec.mpc, sample_time_s);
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
