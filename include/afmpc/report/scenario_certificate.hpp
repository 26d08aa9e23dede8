#pragma once
/// What `afmpc certify` and the Python module's certify derive from a scenario before
/// analysis/certificate.hpp's certify(): the controller check and the options.
#include <optional>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

/// Throws io::ConfigError "--controller: '<label>' is a PID controller; certify applies to the
/// MPC family" (or "is a px4-cascade controller") unless `spec` is of the MPC family.
void require_certifiable(const ControllerSpec& spec);

/// The sample-count settings of a certifiable spec at the scenario's ts (resolve_timing). Throws
/// io::ConfigError "--controller: '<label>' predicts on Tp = <m> ts (a prediction step of m
/// samples); certify covers single-rate MPC (Tp = ts) only" for a multi-rate prediction: the
/// certificate's closed loop is the model at ts under the feedback on that same step.
MpcConfig certifiable_mpc(const ControllerSpec& spec, double sample_time_s);

/// Q = q_weight I; d̄ = disturbance_rate, or when not given disturbance_rate_bound of the
/// scenario's disturbance; the disturbance bound its disturbance_magnitude_bound. Throws
/// io::ConfigError with CertificateOptions::validate's message when an option is invalid.
CertificateOptions scenario_certificate_options(const Scenario& scenario, double q_weight,
                                                std::optional<double> disturbance_rate);

}  // namespace afmpc
