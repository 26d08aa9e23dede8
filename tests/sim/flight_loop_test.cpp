#include "afmpc/sim/flight_loop.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "afmpc/model/control_allocation.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/pid/pid_controller.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/turbulence.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;

/// A proportional-derivative law on roll only that records what the loop hands it.
class Recorder final : public Controller {
 public:
  Command step(const State& x, const ReferencePreview& reference) noexcept override {
    seen.push_back(x);
    Command c;
    c.torque(0) = 2.0 * (reference.current()(0) - x(state_index::kPhi)) - 0.3 * x(state_index::kP);
    c.torque(1) = 0.05 * static_cast<double>(seen.size() % 3);  // a varying pitch command
    return c;
  }
  void observe_applied(const Input& achieved) noexcept override { told.push_back(achieved); }
  void reset() noexcept override {
    seen.clear();
    told.clear();
  }
  [[nodiscard]] std::string_view name() const noexcept override { return "recorder"; }
  [[nodiscard]] int preview_length() const noexcept override { return 1; }

  std::vector<State> seen;
  std::vector<Input> told;
};

ClosedLoopSetup roll_step_setup() {
  ClosedLoopSetup s;
  s.sample_time_s = kTs;
  s.integration_step_s = 0.0005;
  s.duration_s = 0.4;
  s.reference.channels[0].terms = {SignalTerm::step_term(0.02, 0.2)};
  s.disturbance.channels[2].terms = {SignalTerm::gust_term(0.05, 0.1, 0.1)};
  return s;
}

VehicleSetup x_vehicle() {
  VehicleSetup v;
  v.believed.omega_min = 300.0;
  v.allocation.frame = RotorFrame::x;
  return v;
}

TEST(FlightLoop, WithNoFlightPartItIsThePaperLoopBitForBit) {
  const ClosedLoopSetup setup = roll_step_setup();
  PidController a(QuadrotorParams{}, kTs), b(QuadrotorParams{}, kTs);
  const Trajectory paper = run_closed_loop(setup, a);
  const Trajectory flight = run_flight_loop(setup, b);
  ASSERT_EQ(paper.size(), flight.size());
  for (std::size_t k = 0; k < paper.size(); ++k) {
    EXPECT_EQ(paper[k].x, flight[k].x) << k;
    EXPECT_EQ(paper[k].applied, flight[k].applied) << k;
    EXPECT_EQ(paper[k].disturbance, flight[k].disturbance) << k;
    EXPECT_EQ(flight.flight[k].measured, flight[k].x) << k;
  }
  EXPECT_TRUE(paper.flight.empty());
}

TEST(FlightLoop, TheControllerSeesTheMeasurementExactlyTheLatencyLate) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.flight.sensors.latency_s = 3 * kTs;
  Recorder c;
  const Trajectory t = run_closed_loop(setup, c);
  ASSERT_EQ(c.seen.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::size_t source = k >= 3 ? k - 3 : 0;
    EXPECT_EQ(c.seen[k], t[source].x) << k;
    EXPECT_EQ(t.flight[k].measured, c.seen[k]) << k;
  }
}

TEST(FlightLoop, AComputationDelayAppliesEachCommandOneSampleLate) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.flight.sensors.computation_delay = true;
  Recorder c;
  const Trajectory t = run_closed_loop(setup, c);
  const InputBounds bounds = input_bounds(setup.true_params);
  EXPECT_EQ(t[0].applied, Input::Zero());
  for (std::size_t k = 1; k < t.size(); ++k) EXPECT_EQ(t[k].applied, bounds.saturate(t[k - 1].command)) << k;
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(c.told[k], t[k].applied) << k;
}

TEST(FlightLoop, TheRotorVehicleAppliesTheAllocationAndFeedsItsAchievedTorqueBack) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.true_params.omega_min = 300.0;
  setup.flight.vehicle = x_vehicle();
  Recorder c;
  const Trajectory t = run_closed_loop(setup, c);
  const ControlAllocator allocator(setup.flight.vehicle->believed, setup.flight.vehicle->allocation);
  const double hover = setup.flight.vehicle->thrust_at(0.0);
  // The rotors start at the hover allocation; every sample applies the allocation of its command.
  EXPECT_EQ(t.flight[0].rotor_speed, allocator.allocate(hover, Input::Zero()).omega_cmd);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Allocation a = allocator.allocate(hover, t[k].command);
    EXPECT_EQ(t.flight[k].rotor_command, a.omega_cmd) << k;
    EXPECT_EQ(t[k].applied, a.torque_nm) << k;
    EXPECT_EQ(c.told[k], a.torque_nm) << k;
    EXPECT_EQ(t.flight[k].thrust_n, a.thrust_n) << k;
  }
  // The rotors lag: the torque they make trails the command, and the roll still follows the step.
  EXPECT_LT(t.flight[6].rotor_torque(0), t[5].applied(0));
  EXPECT_NEAR(t.samples.back().x(state_index::kPhi), 0.2, 0.05);
}

TEST(FlightLoop, HoverWithNothingToDoStaysAtRest) {
  ClosedLoopSetup setup;
  setup.sample_time_s = kTs;
  setup.integration_step_s = 0.0005;
  setup.duration_s = 1.0;
  setup.true_params.omega_min = 300.0;
  setup.flight.vehicle = x_vehicle();
  PidController pid(setup.flight.vehicle->believed, kTs);
  const Trajectory t = run_closed_loop(setup, pid);
  for (const TrajectorySample& s : t.samples) EXPECT_LT(s.x.cwiseAbs().maxCoeff(), 1e-9);
  for (const FlightSample& f : t.flight) EXPECT_FALSE(f.rotor_saturated);
}

/// Asks for a constant torque, whatever it measures.
class ConstantTorque final : public Controller {
 public:
  explicit ConstantTorque(const Input& u) : u_(u) {}
  Command step(const State& /*x*/, const ReferencePreview& /*reference*/) noexcept override {
    return {u_, {}};
  }
  void reset() noexcept override {}
  [[nodiscard]] std::string_view name() const noexcept override { return "constant"; }
  [[nodiscard]] int preview_length() const noexcept override { return 1; }

 private:
  Input u_;
};

TEST(FlightLoop, ARollDemandBeyondTheAuthoritySaturatesTheRotorsAndIsCut) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.true_params.omega_min = 300.0;
  setup.flight.vehicle = x_vehicle();
  ConstantTorque c(Input(10.0, 0.0, 0.0));  // the X frame's roll authority at hover is about 2.4 N m
  const Trajectory t = run_closed_loop(setup, c);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_TRUE(t.flight[k].rotor_saturated) << k;
    EXPECT_LT(t[k].applied(0), 2.5) << k;
    EXPECT_GT(t[k].applied(0), 2.0) << k;
  }
}

TEST(FlightLoop, NoiseAndTurbulenceAreReproduciblePerSeedAndDifferBetweenSeeds) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.flight.sensors.gyro.noise_density = 1e-3;
  setup.flight.sensors.attitude_noise_rad = 1e-3;
  setup.flight.turbulence = TurbulenceConfig{Eigen::Vector3d(0.01, 0.01, 0.002), 2.0};
  setup.flight.seed = 7;
  Recorder a, b, c;
  const Trajectory first = run_closed_loop(setup, a);
  const Trajectory again = run_closed_loop(setup, b);
  setup.flight.seed = 8;
  const Trajectory other = run_closed_loop(setup, c);
  bool any_difference = false;
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].x, again[k].x) << k;
    EXPECT_EQ(first.flight[k].measured, again.flight[k].measured) << k;
    any_difference = any_difference || first.flight[k].measured != other.flight[k].measured;
  }
  EXPECT_TRUE(any_difference);
}

TEST(FlightLoop, TheRecordedDisturbanceIsTheSignalPlusTheTurbulence) {
  ClosedLoopSetup setup = roll_step_setup();
  const TurbulenceConfig config{Eigen::Vector3d(0.01, 0.02, 0.0), 5.0};
  setup.flight.turbulence = config;
  Recorder c;
  const Trajectory t = run_closed_loop(setup, c);
  const TurbulenceTorque turbulence(config, setup.integration_step_s, setup.duration_s, setup.flight.seed);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(t[k].disturbance, setup.disturbance.evaluate(t[k].t_s) + turbulence.at(t[k].t_s)) << k;
  }
}

TEST(FlightLoop, ABadFlightPartIsNamedWithItsField) {
  ClosedLoopSetup setup = roll_step_setup();
  setup.flight.sensors.latency_s = 0.005;  // not a multiple of 4 ms
  Recorder c;
  try {
    (void)run_closed_loop(setup, c);
    FAIL() << "a latency of 1.25 samples was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "flight.sensors.latency_s");
  }
}

}  // namespace
}  // namespace afmpc
