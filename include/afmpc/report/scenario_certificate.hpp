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

/// The sample-count settings of a certifiable spec at the scenario's ts (resolve_timing), after
/// require_certifiable(). A multi-rate prediction (Tp = m ts) is certified as the controller runs
/// it: the QP's gains on the model at Tp close the loop of the model at ts (docs/stability.md
/// "Multi-rate and move weights").
MpcConfig certifiable_mpc(const ControllerSpec& spec, double sample_time_s);

/// The problem of one controller of a scenario: its label and `mpc` (certifiable_mpc's), the
/// scenario's nominal and true plant at its ts, and a flight vehicle's motor time constants
/// (spin-up, and spin-down when it differs; none for the paper's plant, whose torques act at once).
CertificateProblem scenario_certificate_problem(const Scenario& scenario, const ControllerSpec& spec,
                                                const MpcConfig& mpc);

/// Adds to c.not_covered what a flight scenario has that the loops do not: its sensor chain
/// (noise, bias, latency, computation delay: the loops feed back the exact state at once) and
/// turbulence (d̄ is sampled from the disturbance signal only).
void add_scenario_notes(StabilityCertificate& c, const Scenario& scenario);

/// Q = q_weight I; d̄ = disturbance_rate, or when not given disturbance_rate_bound of the
/// scenario's disturbance; the disturbance bound its disturbance_magnitude_bound. Throws
/// io::ConfigError with CertificateOptions::validate's message when an option is invalid.
CertificateOptions scenario_certificate_options(const Scenario& scenario, double q_weight,
                                                std::optional<double> disturbance_rate);

}  // namespace afmpc
