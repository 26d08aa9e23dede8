#include "afmpc/sim/flight_setup.hpp"

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

double VehicleSetup::thrust_at(double t) const {
  return thrust_n.terms.empty() ? believed.mass_kg * believed.gravity : thrust_n.evaluate(t);
}

bool FlightSetup::any() const { return vehicle.has_value() || !sensors.ideal() || turbulence.has_value(); }

void FlightSetup::validate(double sample_time_s) const {
  if (vehicle) {
    try {
      vehicle->believed.validate();
    } catch (const ParameterError& e) {
      throw e.nested_in("vehicle.believed");
    }
    try {
      vehicle->motor.validate();
    } catch (const ParameterError& e) {
      throw e.nested_in("vehicle.motor");
    }
  }
  try {
    sensors.validate(sample_time_s);
  } catch (const ParameterError& e) {
    throw e.nested_in("sensors");
  }
  if (turbulence) {
    try {
      turbulence->validate();
    } catch (const ParameterError& e) {
      throw e.nested_in("turbulence");
    }
  }
}

}  // namespace afmpc
