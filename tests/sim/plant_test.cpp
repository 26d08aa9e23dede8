#include "afmpc/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "afmpc/model/input_bounds.hpp"
#include "support/test_params.hpp"

namespace afmpc {
namespace {

using namespace state_index;

TEST(Plant, ConstantTorqueFromRestGivesTheQuadraticAngleOnEachAxis) {
  // With only one body rate non-zero every coupling term vanishes and angle'' = u / J exactly;
  // RK4 integrates the resulting polynomial exactly, so only rounding remains.
  const QuadrotorParams params = QuadrotorParams::paper();
  const Plant plant(params);
  const double inertia[3] = {params.inertia_xx, params.inertia_yy, params.inertia_zz};
  const int angle[3] = {kPhi, kTheta, kPsi};
  const int rate[3] = {kP, kQ, kR};
  const double torque = 0.1, t_end = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    Input u = Input::Zero();
    u(axis) = torque;
    const State x = plant.advance(State::Zero(), u, 0.0, t_end);
    EXPECT_NEAR(x(angle[axis]), torque * t_end * t_end / (2.0 * inertia[axis]), 1e-9) << "axis " << axis;
    EXPECT_NEAR(x(rate[axis]), torque * t_end / inertia[axis], 1e-9) << "axis " << axis;
    EXPECT_EQ((x.array() != 0.0).count(), 2) << "the other axes stay exactly at rest";
  }
}

TEST(Plant, AppliedTorqueIsSaturatedToTheTrueBoundsAndTheDisturbanceIsAddedAfter) {
  QuadrotorParams truth = QuadrotorParams::paper();
  truth.omega_max = 1000.0;  // true bounds smaller than the paper's
  truth.inertia_xx = 1.1 * 0.029;
  VectorSignal disturbance;
  disturbance.channels[0].terms = {SignalTerm::constant_term(0.1)};
  const Plant plant(truth, PlantConfig{}, disturbance);
  const InputBounds true_bounds = input_bounds(truth);
  EXPECT_EQ(plant.applied(Input(10.0, -10.0, 0.01)),
            Input(true_bounds.upper(0), -true_bounds.upper(1), 0.01));

  const double t_end = 0.5;
  const State x = plant.advance(State::Zero(), Input(10.0, 0.0, 0.0), 0.0, t_end);
  EXPECT_NEAR(x(kPhi), (true_bounds.upper(0) + 0.1) * t_end * t_end / (2.0 * truth.inertia_xx), 1e-9);
}

TEST(Plant, DisturbanceIsEvaluatedAtTheStageTimes) {
  // d(t) = A sin(w t) about x from rest: p = A/(J w) (1 - cos w t), phi = A/(J w) (t - sin(w t)/w).
  // Holding d over each 1 ms step instead would leave an error of order A h t / (2 J) ~ 1e-3 rad.
  const QuadrotorParams params = QuadrotorParams::paper();
  const double amplitude = 0.05, frequency_hz = 0.5, w = 2.0 * std::numbers::pi * frequency_hz;
  VectorSignal disturbance;
  disturbance.channels[0].terms = {SignalTerm::sine_term(amplitude, frequency_hz)};
  const Plant plant(params, PlantConfig{}, disturbance);
  State x = State::Zero();
  for (int k = 0; k < 10; ++k) x = plant.advance(x, Input::Zero(), 0.2 * k, 0.2);  // across hold intervals
  const double t = 2.0, j = params.inertia_xx;
  EXPECT_NEAR(x(kP), amplitude / (j * w) * (1.0 - std::cos(w * t)), 1e-9);
  EXPECT_NEAR(x(kPhi), amplitude / (j * w) * (t - std::sin(w * t) / w), 1e-9);
  EXPECT_NEAR(plant.disturbance(0.5)(0), amplitude, 1e-15);
}

struct Invariants {
  double energy;    // 1/2 w' J w
  double momentum;  // |J w|
};
Invariants invariants(const QuadrotorParams& p, const State& x) {
  const Eigen::Vector3d w(x(kP), x(kQ), x(kR));
  const Eigen::Vector3d jw(p.inertia_xx * w(0), p.inertia_yy * w(1), p.inertia_zz * w(2));
  return {0.5 * w.dot(jw), jw.norm()};
}

TEST(Plant, TorqueFreeTumblingConservesEnergyAndAngularMomentumMagnitude) {
  // The body rates obey Euler's equations, which do not involve the angles, so the two invariants
  // hold whatever the angles do. The initial rates are a fast spin about the body z axis (the major
  // axis, a stable spin) plus transverse rates, so the body z axis cones about the angular momentum
  // at a small half-angle and theta stays far from +-pi/2 (checked: |theta| < 0.5), which keeps
  // the Euler-angle integration regular.
  const struct {
    QuadrotorParams params;
    State x0;
  } cases[] = {
      {QuadrotorParams::paper(), (State() << 0.0, 0.3, 0.0, -0.2, 0.0, 2.0).finished()},
      {test::asymmetric_params(), (State() << 0.1, 0.4, -0.05, 0.3, 0.2, 2.5).finished()},
  };
  for (const auto& c : cases) {
    const Plant plant(c.params);
    const Invariants start = invariants(c.params, c.x0);
    State x = c.x0;
    double worst_energy = 0.0, worst_momentum = 0.0, max_theta = 0.0;
    for (int k = 0; k < 100; ++k) {  // 10 s in 0.1 s chunks
      x = plant.advance(x, Input::Zero(), 0.1 * k, 0.1);
      const Invariants now = invariants(c.params, x);
      worst_energy = std::max(worst_energy, std::abs(now.energy - start.energy) / start.energy);
      worst_momentum = std::max(worst_momentum, std::abs(now.momentum - start.momentum) / start.momentum);
      max_theta = std::max(max_theta, std::abs(x(kTheta)));
    }
    EXPECT_LT(worst_energy, 1e-8);
    EXPECT_LT(worst_momentum, 1e-8);
    EXPECT_LT(max_theta, 0.5);
    RecordProperty("energy_drift", std::to_string(worst_energy));
    RecordProperty("momentum_drift", std::to_string(worst_momentum));
    std::printf("tumbling: relative energy drift %.3g, momentum drift %.3g, max |theta| %.3f rad\n",
                worst_energy, worst_momentum, max_theta);
  }
}

/// A nonlinear 1 s run: tumbling start, a command that changes every 0.1 s (zero-order hold) and a
/// smooth disturbance on every axis, integrated with step h.
State nonlinear_run(double h) {
  QuadrotorParams params = test::asymmetric_params();
  VectorSignal disturbance;
  disturbance.channels[0].terms = {SignalTerm::sine_term(0.05, 1.3)};
  disturbance.channels[1].terms = {SignalTerm::sine_term(0.03, 0.7, 0.4)};
  disturbance.channels[2].terms = {SignalTerm::sine_term(0.02, 2.1, 1.0)};
  const Plant plant(params, PlantConfig{h}, disturbance);
  State x;
  x << 0.3, 1.0, -0.2, -0.8, 0.1, 1.5;
  for (int k = 0; k < 10; ++k) {
    const Input u(0.3 * std::sin(0.7 * k), -0.2 * std::cos(1.1 * k), 0.05 * (k % 3 - 1));
    x = plant.advance(x, u, 0.1 * k, 0.1);
  }
  return x;
}

TEST(Plant, Rk4ErrorDropsSixteenfoldWhenTheStepIsHalved) {
  const State reference = nonlinear_run(1e-5);
  const double e_coarse = (nonlinear_run(1e-2) - reference).norm();
  const double e_fine = (nonlinear_run(5e-3) - reference).norm();
  const double ratio = e_coarse / e_fine;
  std::printf("RK4: error(h = 10 ms) = %.3e, error(h = 5 ms) = %.3e, ratio %.2f\n", e_coarse, e_fine, ratio);
  RecordProperty("rk4_ratio", std::to_string(ratio));
  EXPECT_GT(e_fine, 1e-12) << "the fine error must be well above the reference's own error";
  EXPECT_GE(ratio, 12.0);
  EXPECT_LE(ratio, 20.0);
}

TEST(Plant, RejectsAStepThatIsNotPositiveAndDurationsThatAreNotMultiplesOfIt) {
  try {
    const Plant plant(QuadrotorParams::paper(), PlantConfig{0.0});
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "integration_step_s: got 0 (allowed: > 0 and finite)");
  }
  const Plant plant(QuadrotorParams::paper());
  try {
    (void)plant.advance(State::Zero(), Input::Zero(), 0.0, 0.0105);
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "duration_s");
    EXPECT_EQ(e.allowed(), "a positive integer multiple of the integration step (0.001 s)");
  }
  EXPECT_THROW((void)plant.steps_in(0.0), ParameterError);
  EXPECT_THROW((void)plant.steps_in(-0.2), ParameterError);
  EXPECT_EQ(plant.steps_in(0.2), 200);  // 0.2 / 0.001 = 200.00000000000003: within the slack
  EXPECT_EQ(plant.steps_in(0.001), 1);
}

TEST(Plant, RejectsInvalidTrueParametersWithTheNestedFieldName) {
  QuadrotorParams bad = QuadrotorParams::paper();
  bad.inertia_yy = -1.0;
  try {
    const Plant plant(bad);
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "true_params.inertia_yy");
  }
}

}  // namespace
}  // namespace afmpc
