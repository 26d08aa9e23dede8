#pragma once
// Internal to sim: the checks of a scenario's flight-realistic parts (Scenario::validate).
#include "afmpc/sim/scenario.hpp"

namespace afmpc::detail {

/// Throws ParameterError naming the scenario key: the parts' own ranges (FlightSetup::validate:
/// "vehicle.motor.<field>", "sensors.<field>", "turbulence.<field>"), "integration_step_s" (at most
/// the fastest motor time constant, for the rotor plant's RK4), "vehicle.thrust_n" (finite terms,
/// within the nominal rotors' collective range [4 k_T omega_min², 4 k_T omega_max²] at every
/// sample t_k) and "turbulence.bandwidth_hz" (at most the integration grid's Nyquist frequency).
void validate_flight(const Scenario& s);

}  // namespace afmpc::detail
