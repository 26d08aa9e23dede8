// The flight-realistic blocks (docs/scenario-format.md "Flight blocks"): `vehicle` (rotors,
// motors, allocation, collective thrust), `sensors` (gyro, attitude noise, latency, computation
// delay) and `turbulence`. Each is optional; a scenario with none of them is the paper's world.
// The values' ranges are checked by Scenario::validate (sim/flight_setup.hpp), at their keys.
#include <string>

#include "afmpc/model/rotor_geometry.hpp"
#include "block_readers.hpp"
#include "value_readers.hpp"

namespace afmpc::io::detail {
namespace {

constexpr NamedValue<RotorFrame> kRotorFrameNames[] = {{"plus", RotorFrame::plus}, {"x", RotorFrame::x}};

/// vehicle: {frame: plus | x, airmode: bool, motor: {spin_up_time_constant_s, spin_down_time_constant_s},
///           thrust_n: <signal>}
VehicleSetup read_vehicle(const Field& f) {
  f.expect_map({"frame", "airmode", "motor", "thrust_n"});
  VehicleSetup v;
  f.read_enum("frame", v.allocation.frame, kRotorFrameNames);
  f.read_bool("airmode", v.allocation.airmode);
  if (const Field m = f.child("motor"); m.defined()) {
    m.expect_map({"spin_up_time_constant_s", "spin_down_time_constant_s"});
    m.read_number("spin_up_time_constant_s", v.motor.spin_up_time_constant_s);
    m.read_number("spin_down_time_constant_s", v.motor.spin_down_time_constant_s);
  }
  v.thrust_n = read_signal(f.child("thrust_n"));
  return v;
}

/// sensors: {gyro: {noise_density, bias, bias_random_walk}, attitude_noise_rad, latency_s,
///           computation_delay}
SensorConfig read_sensors(const Field& f) {
  f.expect_map({"gyro", "attitude_noise_rad", "latency_s", "computation_delay"});
  SensorConfig s;
  if (const Field g = f.child("gyro"); g.defined()) {
    g.expect_map({"noise_density", "bias", "bias_random_walk"});
    g.read_number("noise_density", s.gyro.noise_density);
    if (const Field b = g.child("bias"); b.defined()) s.gyro.bias = read_vector3(b);
    g.read_number("bias_random_walk", s.gyro.bias_random_walk);
  }
  f.read_number("attitude_noise_rad", s.attitude_noise_rad);
  f.read_number("latency_s", s.latency_s);
  f.read_bool("computation_delay", s.computation_delay);
  return s;
}

/// turbulence: {intensity_nm: <one number or [u1, u2, u3]>, bandwidth_hz}
TurbulenceConfig read_turbulence(const Field& f) {
  f.expect_map({"intensity_nm", "bandwidth_hz"});
  f.require_keys({"intensity_nm", "bandwidth_hz"});
  TurbulenceConfig t;
  t.intensity_nm = read_vector3(f.child("intensity_nm"));
  f.read_number("bandwidth_hz", t.bandwidth_hz);
  return t;
}

}  // namespace

void read_flight(const Field& root, ScenarioDraft& draft) {
  FlightSetup& flight = draft.scenario.flight;
  if (const Field v = root.child("vehicle"); v.defined()) flight.vehicle = read_vehicle(v);
  if (const Field s = root.child("sensors"); s.defined()) flight.sensors = read_sensors(s);
  if (const Field t = root.child("turbulence"); t.defined()) flight.turbulence = read_turbulence(t);
}

}  // namespace afmpc::io::detail
