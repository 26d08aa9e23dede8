#include "afmpc/sim/flight_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "afmpc/model/control_allocation.hpp"
#include "afmpc/sim/plant.hpp"
#include "support/allocation_counter.hpp"
#include "support/parameter_error_field.hpp"

namespace afmpc {
namespace {

using namespace state_index;

/// The paper's vehicle with a realistic idle speed (its omega_min = 805 rad/s is the hover speed).
QuadrotorParams flight_params() {
  QuadrotorParams p = QuadrotorParams::paper();
  p.omega_min = 400.0;
  return p;
}

double hover_speed(const QuadrotorParams& p) {
  return std::sqrt(p.mass_kg * p.gravity / (4.0 * p.thrust_coefficient));
}

RotorSpeeds uniform_speeds(double omega) { return RotorSpeeds::Constant(omega); }

/// RK4's amplification of y' = -y / tau over one step h: 1 + z + z^2/2 + z^3/6 + z^4/24, z = -h/tau.
double rk4_factor(double h, double tau) {
  const double z = -h / tau;
  return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
}

TEST(FlightPlant, MotorStepResponsesFollowTheFirstOrderLagWithinTheRk4Bound) {
  // From omega_0 under command c: omega(t) = c + (omega_0 - c) exp(-t / tau). After n RK4 steps the
  // error is |omega_0 - c| |R^n - e^(nz)| <= |omega_0 - c| n |R - e^z| R^(n-1) (R > e^z > 0 here).
  const QuadrotorParams p = flight_params();
  const MotorConfig motor;  // 0.0125 s up, 0.025 s down
  const double h = 1e-3;
  const FlightPlant plant(p, RotorFrame::plus, motor, h);
  const long n = 60;
  const double t = static_cast<double>(n) * h;
  struct Step {
    double from, to, tau;
  };
  for (const Step step : {Step{500.0, 900.0, motor.spin_up_time_constant_s},
                          Step{900.0, 500.0, motor.spin_down_time_constant_s}}) {
    FlightState start;
    start.rotor_speed = uniform_speeds(step.from);
    const FlightStep end = plant.advance(start, uniform_speeds(step.to), 0.0, t);
    const double exact = step.to + (step.from - step.to) * std::exp(-t / step.tau);
    const double r = rk4_factor(h, step.tau);
    const double bound = std::abs(step.from - step.to) * static_cast<double>(n) *
                         std::abs(r - std::exp(-h / step.tau)) * std::pow(r, static_cast<double>(n - 1));
    for (int i = 0; i < 4; ++i) {
      // 1e-9 rad/s of slack covers the rounding of 60 steps at ~900 rad/s (~1e-13 each).
      EXPECT_LE(std::abs(end.state.rotor_speed(i) - exact), bound + 1e-9) << "tau " << step.tau;
      // And the discrete solution is RK4's: (omega_0 - c) R^n, to rounding.
      EXPECT_NEAR(end.state.rotor_speed(i), step.to + (step.from - step.to) * std::pow(r, n), 1e-9);
    }
    EXPECT_LT(bound, 1e-3) << "the bound itself is tight: under 1e-3 rad/s on a 400 rad/s step";
    EXPECT_EQ(end.state.x, State::Zero()) << "equal rotor speeds give no torque";
  }
}

TEST(FlightPlant, HoverRotorSpeedsWithZeroTorqueDemandKeepTheBodyAtRest) {
  const QuadrotorParams p = flight_params();
  for (const RotorFrame frame : {RotorFrame::plus, RotorFrame::x}) {
    const FlightPlant plant(p, frame, MotorConfig{}, 1e-3);
    const ControlAllocator allocator(p, {frame, false});
    const Allocation hover = allocator.allocate(p.mass_kg * p.gravity, Input::Zero());
    EXPECT_NEAR(hover.omega_cmd(0), hover_speed(p), 1e-9);
    FlightState s;
    s.rotor_speed = hover.omega_cmd;
    const FlightStep end = plant.advance(s, hover.omega_cmd, 0.0, 2.0);
    EXPECT_EQ(end.state.x, State::Zero()) << rotor_frame_name(frame);
    EXPECT_EQ(end.state.rotor_speed, hover.omega_cmd);
    EXPECT_NEAR(end.thrust_n, p.mass_kg * p.gravity, 1e-12 * p.mass_kg * p.gravity);
    EXPECT_LT(end.torque_nm.cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(FlightPlant, HeldRotorSpeedsProduceEffectivenessTimesSquaresAndMoveTheBodyAsPlantDoes) {
  // Rotor speeds at their command stay exactly constant, so the body sees the constant torque
  // rows 2-4 of E w and must follow Plant driven by that torque to rounding.
  const QuadrotorParams p = flight_params();
  const RotorSpeeds omega(830.0, 790.0, 815.0, 800.0);
  for (const RotorFrame frame : {RotorFrame::plus, RotorFrame::x}) {
    const FlightPlant flight(p, frame, MotorConfig{}, 1e-3);
    const Eigen::Vector4d expected = effectiveness_matrix(p, frame) * omega.cwiseAbs2();
    EXPECT_EQ(flight.produced(omega), expected);
    FlightState s;
    s.rotor_speed = omega;
    s.x << 0.1, 0.2, -0.1, 0.3, 0.05, -0.2;
    const FlightStep end = flight.advance(s, omega, 0.0, 0.5);
    EXPECT_EQ(end.state.rotor_speed, omega);
    EXPECT_EQ(end.torque_nm, Input(expected.tail<3>()));
    EXPECT_EQ(end.thrust_n, expected(0));
    const Plant plant(p);
    ASSERT_TRUE(plant.bounds().contains(expected.tail<3>()));
    const State reference = plant.advance(s.x, expected.tail<3>(), 0.0, 0.5);
    EXPECT_LT((end.state.x - reference).cwiseAbs().maxCoeff(), 1e-12) << rotor_frame_name(frame);
  }
}

/// Final-state distance between FlightPlant (motor lag tau both ways) and Plant driven by the
/// allocator's achieved torques, over a sequence of changing demands held 20 ms each.
double lag_error(double tau, double h) {
  const QuadrotorParams p = flight_params();
  const ControlAllocator allocator(p, {RotorFrame::plus, false});
  const FlightPlant flight(p, RotorFrame::plus, MotorConfig{tau, tau}, h);
  const Plant plant(p, PlantConfig{h});
  const double hold = 0.02;
  FlightState fs;
  State ps = State::Zero();
  for (int k = 0; k < 20; ++k) {
    const double kk = static_cast<double>(k);
    const Input demand(0.2 * std::sin(kk), 0.15 * std::cos(1.3 * kk), 0.03 * std::sin(0.7 * kk));
    const Allocation a = allocator.allocate(p.mass_kg * p.gravity, demand);
    if (k == 0) fs.rotor_speed = a.omega_cmd;
    fs = flight.advance(fs, a.omega_cmd, kk * hold, hold).state;
    ps = plant.advance(ps, a.torque_nm, kk * hold, hold);
  }
  return (fs.x - ps).cwiseAbs().maxCoeff();
}

TEST(FlightPlant, FastMotorsAgreeWithThePlantDrivenByTheAchievedTorques) {
  // Each command change leaves a torque error decaying with tau, worth about |du| tau of angular
  // impulse: with |du| <= 0.35 N m, 20 changes and J = 0.029 kg m^2 the rates differ by at most
  // ~20 * 0.35 * tau / 0.029 = 241 tau rad/s and the angles by less over 0.4 s. The error is
  // first order in tau: halving tau halves it.
  const double h = 1e-4;
  const double e1 = lag_error(1e-4, h);
  const double e2 = lag_error(2e-4, h);
  EXPECT_LT(e1, 241.0 * 1e-4);
  EXPECT_GT(e1, 0.0);
  EXPECT_GT(e2 / e1, 1.6);
  EXPECT_LT(e2 / e1, 2.4);
}

TEST(FlightPlant, DisturbanceTorqueIsAddedAtTheStageTimes) {
  // Rotors at hover give no torque; d(t) = A sin(w t) about x from rest gives
  // p = A / (J w) (1 - cos w t), as for Plant (tests/sim/plant_test.cpp).
  const QuadrotorParams p = flight_params();
  const FlightPlant plant(p, RotorFrame::x, MotorConfig{}, 1e-3);
  const double amplitude = 0.05, w = 2.0 * std::numbers::pi * 0.5;
  const FlightPlant::DisturbanceTorque d = [&](double t) {
    return Input(amplitude * std::sin(w * t), 0.0, 0.0);
  };
  FlightState s;
  s.rotor_speed = uniform_speeds(hover_speed(p));
  for (int k = 0; k < 10; ++k) s = plant.advance(s, s.rotor_speed, 0.2 * k, 0.2, d).state;
  const double t = 2.0, j = p.inertia_xx;
  EXPECT_NEAR(s.x(kP), amplitude / (j * w) * (1.0 - std::cos(w * t)), 1e-9);
  EXPECT_NEAR(s.x(kPhi), amplitude / (j * w) * (t - std::sin(w * t) / w), 1e-9);
}

TEST(FlightPlant, CommandsAreSaturatedToTheTrueRotorLimits) {
  QuadrotorParams truth = flight_params();
  truth.omega_max = 1000.0;  // the allocator's nominal limit (1100) is above the true one
  const FlightPlant plant(truth, RotorFrame::plus, MotorConfig{}, 1e-3);
  EXPECT_EQ(plant.applied_command(RotorSpeeds(1100.0, 300.0, 700.0, 1000.0)),
            RotorSpeeds(1000.0, 400.0, 700.0, 1000.0));
  FlightState s;
  s.rotor_speed = uniform_speeds(990.0);
  const FlightStep end = plant.advance(s, uniform_speeds(1100.0), 0.0, 1.0);
  EXPECT_LE(end.state.rotor_speed.maxCoeff(), 1000.0);
  EXPECT_NEAR(end.state.rotor_speed.minCoeff(), 1000.0, 1e-9);
}

TEST(FlightPlant, BadConstructionAndCallsThrowNamingTheField) {
  const QuadrotorParams p = flight_params();
  QuadrotorParams bad = p;
  bad.inertia_zz = -1.0;
  EXPECT_EQ(test::thrown_field([&] { (void)FlightPlant(bad, RotorFrame::x, MotorConfig{}, 1e-3); }),
            "true_params.inertia_zz");
  EXPECT_EQ(test::thrown_field([&] {
              (void)FlightPlant(p, RotorFrame::x, MotorConfig{0.0, 0.02}, 1e-3);
            }),
            "spin_up_time_constant_s");
  EXPECT_EQ(test::thrown_field([&] { (void)FlightPlant(p, RotorFrame::x, MotorConfig{}, 0.02); }),
            "integration_step_s");
  EXPECT_EQ(test::thrown_field([&] { (void)FlightPlant(p, RotorFrame::x, MotorConfig{}, 0.0); }),
            "integration_step_s");
  const FlightPlant plant(p, RotorFrame::x, MotorConfig{}, 1e-3);
  const FlightState s;
  EXPECT_EQ(test::thrown_field([&] { (void)plant.advance(s, uniform_speeds(800.0), 0.0, 0.0015); }),
            "duration_s");
  const RotorSpeeds nan_cmd(800.0, std::numeric_limits<double>::quiet_NaN(), 800.0, 800.0);
  EXPECT_EQ(test::thrown_field([&] { (void)plant.advance(s, nan_cmd, 0.0, 0.01); }), "omega_cmd");
}

TEST(FlightPlant, AdvanceDoesNotAllocate) {
  const QuadrotorParams p = flight_params();
  const FlightPlant plant(p, RotorFrame::x, MotorConfig{}, 1e-3);
  const FlightPlant::DisturbanceTorque d = [](double t) { return Input(0.01 * t, 0.0, 0.0); };
  FlightState s;
  s.rotor_speed = uniform_speeds(700.0);
  const test::AllocationCounter counter;
  const FlightStep a = plant.advance(s, uniform_speeds(900.0), 0.0, 0.02, d);
  const FlightStep b = plant.advance(a.state, uniform_speeds(600.0), 0.02, 0.02);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(b.state.x(kP), 0.0);
}

}  // namespace
}  // namespace afmpc
