// The scenario file's flight blocks `vehicle`, `sensors`, `turbulence`, the gust term and the
// Monte Carlo k_T range (docs/scenario-format.md "Flight blocks"): values, defaults, located
// errors, --set, and the resolved-scenario round trip.
#include <gtest/gtest.h>

#include <string>

#include "afmpc/io/scenario_file.hpp"
#include "scenario_error.hpp"

namespace afmpc::io {
namespace {

const std::string kMinimal =
    "name: t\nsample_time_s: 0.004\nintegration_step_s: 0.0005\nduration_s: 1\ncontrollers: [pid]\n"
    "nominal: {omega_min: 300}\n";
const std::string kFlight = kMinimal +
                            "vehicle:\n"
                            "  frame: x\n"
                            "  airmode: true\n"
                            "  motor: {spin_up_time_constant_s: 0.01, spin_down_time_constant_s: 0.03}\n"
                            "  thrust_n: {sine: {amplitude: 1, frequency_hz: 0.5, offset: 15}}\n"
                            "sensors:\n"
                            "  gyro: {noise_density: 0.001, bias: [0.01, 0, -0.01], bias_random_walk: 1e-4}\n"
                            "  attitude_noise_rad: 0.002\n"
                            "  latency_s: 0.008\n"
                            "  computation_delay: true\n"
                            "turbulence: {intensity_nm: 0.02, bandwidth_hz: 3}\n"
                            "disturbance: {u1: {gust: {amplitude: 0.4, time_s: 0.2, duration_s: 0.3}}}\n";

TEST(FlightBlocks, WithoutThemAScenarioIsThePapersWorld) {
  const Scenario s = parse_scenario(kMinimal, "test.yaml");
  EXPECT_FALSE(s.flight.any());
}

TEST(FlightBlocks, EveryValueIsRead) {
  const Scenario s = parse_scenario(kFlight, "test.yaml");
  ASSERT_TRUE(s.flight.vehicle.has_value());
  EXPECT_EQ(s.flight.vehicle->allocation.frame, RotorFrame::x);
  EXPECT_TRUE(s.flight.vehicle->allocation.airmode);
  EXPECT_EQ(s.flight.vehicle->motor.spin_up_time_constant_s, 0.01);
  EXPECT_EQ(s.flight.vehicle->motor.spin_down_time_constant_s, 0.03);
  EXPECT_EQ(s.flight.vehicle->thrust_at(0.5), 15.0 + std::sin(2.0 * 3.141592653589793 * 0.5 * 0.5));
  EXPECT_EQ(s.flight.sensors.gyro.noise_density, 0.001);
  EXPECT_EQ(s.flight.sensors.gyro.bias, Eigen::Vector3d(0.01, 0.0, -0.01));
  EXPECT_EQ(s.flight.sensors.gyro.bias_random_walk, 1e-4);
  EXPECT_EQ(s.flight.sensors.attitude_noise_rad, 0.002);
  EXPECT_EQ(s.flight.sensors.latency_s, 0.008);
  EXPECT_TRUE(s.flight.sensors.computation_delay);
  ASSERT_TRUE(s.flight.turbulence.has_value());
  EXPECT_EQ(s.flight.turbulence->intensity_nm, Eigen::Vector3d::Constant(0.02));
  EXPECT_EQ(s.flight.turbulence->bandwidth_hz, 3.0);
  ASSERT_EQ(s.disturbance.channels[0].terms.size(), 1u);
  EXPECT_EQ(s.disturbance.channels[0].terms[0].kind, SignalTerm::Kind::gust);
  EXPECT_EQ(s.disturbance.channels[0].evaluate(0.35), 0.4);  // the middle of the gust
}

TEST(FlightBlocks, DefaultsArePx4sMotorsThePlusFrameAndHover) {
  const Scenario s = parse_scenario(kMinimal + "vehicle: {}\n", "test.yaml");
  ASSERT_TRUE(s.flight.vehicle.has_value());
  EXPECT_EQ(s.flight.vehicle->allocation.frame, RotorFrame::plus);
  EXPECT_FALSE(s.flight.vehicle->allocation.airmode);
  EXPECT_EQ(s.flight.vehicle->motor.spin_up_time_constant_s, 0.0125);
  EXPECT_EQ(s.flight.vehicle->motor.spin_down_time_constant_s, 0.025);
  EXPECT_TRUE(s.flight.vehicle->thrust_n.terms.empty());
  EXPECT_TRUE(s.flight.sensors.ideal());
}

TEST(FlightBlocks, BadValuesAreLocatedErrorsNamingTheKeyAndRange) {
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const Case cases[] = {
      {"vehicle: {frame: hexa}\n", "vehicle.frame: unknown value 'hexa'"},
      {"vehicle: {fram: x}\n", "did you mean 'frame'"},
      {"vehicle: {motor: {spin_up_time_constant_s: 0}}\n", "vehicle.motor.spin_up_time_constant_s"},
      {"vehicle: {motor: {spin_up_time_constant_s: 0.0001}}\n",
       "integration_step_s: got 5e-04 (allowed: <= the fastest motor time constant (1e-04 s))"},
      {"vehicle: {thrust_n: 100}\n", "vehicle.thrust_n: is 100 N at t = 0 s (allowed: within the rotors'"},
      {"sensors: {latency_s: 0.005}\n", "sensors.latency_s"},
      {"sensors: {attitude_noise_rad: -1}\n", "sensors.attitude_noise_rad"},
      {"sensors: {gyro: {noise_densty: 1}}\n", "did you mean 'noise_density'"},
      {"sensors: {computation_delay: 3}\n", "sensors.computation_delay"},
      {"turbulence: {intensity_nm: 0.1}\n", "turbulence.bandwidth_hz: missing required key"},
      {"turbulence: {intensity_nm: 0.1, bandwidth_hz: 2000}\n",
       "turbulence.bandwidth_hz: got 2000 (allowed: <= 1 / (2 integration_step_s) = 1000 Hz)"},
      {"disturbance: {u1: {gust: {amplitude: 1, time_s: 0}}}\n",
       "disturbance.u1.gust.duration_s: missing required key"},
      {"disturbance: {u1: {gust: {amplitude: 1, time_s: 0, duration_s: -1}}}\n", "duration_s"},
      {"monte_carlo: {thrust_coefficient_scale: {min: 0.001, max: 1}}\n",
       "monte_carlo.thrust_coefficient_scale.min"},
  };
  for (const Case& c : cases) {
    const std::string error = error_of(kMinimal + c.yaml);
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.yaml << " gave: " << error;
    EXPECT_NE(error.find("test.yaml:"), std::string::npos) << c.yaml << " gave: " << error;
  }
  EXPECT_NE(error_of(kFlight, {parse_override("sensors.latency_s=0.003")}).find("--set sensors.latency_s"),
            std::string::npos);
}

TEST(FlightBlocks, SetReachesEveryFlightKey) {
  const Scenario s =
      parse_scenario(kFlight, "test.yaml",
                     {parse_override("vehicle.frame=plus"), parse_override("sensors.latency_s=0.012"),
                      parse_override("turbulence.bandwidth_hz=5")});
  EXPECT_EQ(s.flight.vehicle->allocation.frame, RotorFrame::plus);
  EXPECT_EQ(s.flight.sensors.latency_s, 0.012);
  EXPECT_EQ(s.flight.turbulence->bandwidth_hz, 5.0);
}

TEST(FlightBlocks, TheResolvedScenarioReadsBackEqual) {
  const Scenario s = parse_scenario(
      kFlight + "monte_carlo: {draws: 3, thrust_coefficient_scale: {min: 0.9, max: 1}}\n", "test.yaml");
  const std::string yaml = scenario_to_yaml(s);
  for (const char* key : {"vehicle:", "sensors:", "turbulence:", "gust:", "thrust_coefficient_scale:"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
  const Scenario back = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(back), yaml);
  EXPECT_EQ(back.flight.sensors.gyro.bias, s.flight.sensors.gyro.bias);
  EXPECT_EQ(back.flight.vehicle->thrust_at(0.3), s.flight.vehicle->thrust_at(0.3));
  ASSERT_TRUE(back.monte_carlo.thrust_coefficient_scale.has_value());
  EXPECT_EQ(back.monte_carlo.thrust_coefficient_scale->min, 0.9);
  // Without flight blocks the resolved file has none.
  const std::string plain = scenario_to_yaml(parse_scenario(kMinimal, "test.yaml"));
  for (const char* key : {"vehicle:", "sensors:", "turbulence:"})
    EXPECT_EQ(plain.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace afmpc::io
