#include "scenario_flight_checks.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/control_allocation.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/plant.hpp"
#include "afmpc/sim/ranges.hpp"

namespace afmpc::detail {
namespace {

void check_vehicle(const Scenario& s, const VehicleSetup& v) {
  const double fastest = v.motor.fastest_time_constant_s();
  if (s.integration_step_s > fastest) {
    throw ParameterError("integration_step_s",
                         "<= the fastest motor time constant (" + format_number(fastest) + " s)",
                         "got " + format_number(s.integration_step_s));
  }
  if (v.thrust_n.terms.empty()) return;  // hover, m g: inside the range whenever the rotors can hover
  ranges::check_terms("vehicle.thrust_n", v.thrust_n, 0.5 / s.sample_time_s);
  const ControlAllocator allocator(s.nominal, v.allocation);  // nominal is valid: checked before
  const double lowest = allocator.min_thrust_n();
  const double highest = allocator.max_thrust_n();
  const long n = integer_multiple(s.duration_s, s.sample_time_s);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * s.sample_time_s;
    const double thrust = v.thrust_n.evaluate(t);
    if (!(thrust >= lowest && thrust <= highest)) {
      throw ParameterError("vehicle.thrust_n",
                           "within the rotors' collective range [" + format_number(lowest) + ", " +
                               format_number(highest) + "] N",
                           "is " + format_number(thrust) + " N at t = " + format_number(t) + " s");
    }
  }
}

}  // namespace

void validate_flight(const Scenario& s) {
  const FlightSetup& f = s.flight;
  f.validate(s.sample_time_s);
  if (f.vehicle) check_vehicle(s, *f.vehicle);
  if (f.turbulence) {
    const double nyquist = 0.5 / s.integration_step_s;
    if (f.turbulence->bandwidth_hz > nyquist) {
      throw ParameterError("turbulence.bandwidth_hz",
                           "<= 1 / (2 integration_step_s) = " + format_number(nyquist) + " Hz",
                           "got " + format_number(f.turbulence->bandwidth_hz));
    }
  }
}

}  // namespace afmpc::detail
