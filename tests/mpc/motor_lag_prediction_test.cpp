// The motor lag in the prediction model (MpcConfig::actuator_time_constant_s, Condenser with
// ActuatorLagTerms; docs/flight-rates.md "Motor lag in the prediction"): the condensed prediction
// is the augmented model [x; tau] simulated directly, the QP's E and F are the cost's quadratic
// form, a vanishing lag is the lag-free controller, and the observer converges on a lagged plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "hover_mpc.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;
constexpr double kLag = 0.02;

struct LaggedModel {
  DiscreteAffineModel model;
  ActuatorLagTerms lag;
};

/// The T-S blend at a tilted state on Tp = 0.04 s, with its lag terms.
LaggedModel tilted_model() {
  const QuadrotorParams p = QuadrotorParams::paper();
  FuzzyModelConfig config;
  config.discretisation = Discretisation::zoh;
  const FuzzyModel fuzzy(p, 0.04, config);
  const ActuatorLagModel lag_model(p, fuzzy, kLag);
  State x = State::Zero();
  x(state_index::kPhi) = 0.3;
  x(state_index::kTheta) = -0.2;
  LaggedModel out;
  std::vector<Real> mu(static_cast<std::size_t>(fuzzy.rule_count()));
  EXPECT_TRUE(fuzzy.blend(x, out.model, mu));
  lag_model.blend(mu, out.lag);
  return out;
}

StepInputs step_inputs() {
  StepInputs in;
  in.state << 0.3, 0.1, -0.2, 0.05, 0.1, -0.2;
  in.actuator_torque = Input(0.04, -0.02, 0.01);
  in.offset << 0.0, 0.002, 0.0, -0.001, 0.0, 0.0005;
  return in;
}

Eigen::VectorX<Real> some_moves(int nu) {
  Eigen::VectorX<Real> u(3 * nu);
  for (int i = 0; i < 3 * nu; ++i) u(i) = 0.03 * std::sin(1.7 * i + 0.4);
  return u;
}

// GIVEN the lagged model, tau_0 and moves U THEN Y_free + H U is the augmented model driven by the
// held moves: x+ = A x + B_tau tau + (B - B_tau) u + c, tau+ = a tau + (1 - a) u.
TEST(MotorLagPrediction, CondensedPredictionIsTheAugmentedModelSimulated) {
  const LaggedModel m = tilted_model();
  CondenserConfig config;
  config.max_prediction_horizon = 15;
  Condenser condenser(config);
  const std::vector<Output> reference(200, Output(0.1, 0.0, 0.2));
  const StepInputs in = step_inputs();
  condenser.prepare(m.model, 12, &m.lag);
  (void)condenser.update(in, ReferencePreview(reference));
  const int nu = condenser.control_horizon();
  const Eigen::VectorX<Real> moves = some_moves(nu);
  Eigen::VectorX<Real> predicted(3 * 12);
  condenser.predict_outputs(moves, predicted);

  State x = in.state;
  Input tau = in.actuator_torque;
  const State c = m.model.r + in.offset;
  double worst = 0.0;
  for (int j = 0; j < 12; ++j) {
    const Input u = moves.segment<3>(3 * std::min(j, nu - 1));
    x = m.model.a * x + m.lag.b_torque * tau + (m.model.b - m.lag.b_torque) * u + c;
    tau = m.lag.pole.cwiseProduct(tau) + (Input::Ones() - m.lag.pole).cwiseProduct(u);
    worst = std::max(worst, (output_of(x) - predicted.segment<3>(3 * j)).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-13);
}

// GIVEN the lagged QP THEN J(U) - J(0) = 1/2 U'EU + F'U for the cost evaluated directly, and the
// model without the lag gives a different problem from the same condenser (no stale cache).
TEST(MotorLagPrediction, QpIsTheCostsQuadraticForm) {
  const LaggedModel m = tilted_model();
  CondenserConfig config;
  config.max_prediction_horizon = 15;
  config.move_weight = Input::Constant(0.5);
  Condenser condenser(config);
  const std::vector<Output> reference(200, Output(0.1, 0.0, 0.2));
  condenser.prepare(m.model, 10, &m.lag);
  const qp::Problem lagged = condenser.update(step_inputs(), ReferencePreview(reference));
  const int nu = condenser.control_horizon();
  const Eigen::VectorX<Real> u = some_moves(nu);
  const Eigen::VectorX<Real> zero = Eigen::VectorX<Real>::Zero(3 * nu);
  const double quadratic = 0.5 * u.dot(lagged.hessian * u) + lagged.gradient.dot(u);
  const double direct = condenser.cost(u) - condenser.cost(zero);
  EXPECT_NEAR(direct, quadratic, 1e-12 * std::max(1.0, std::abs(direct)));

  condenser.prepare(m.model, 10, nullptr);
  const qp::Problem plain = condenser.update(step_inputs(), ReferencePreview(reference));
  EXPECT_GT((plain.hessian - lagged.hessian).cwiseAbs().maxCoeff(), 1e-6);
  condenser.prepare(m.model, 10, &m.lag);
  EXPECT_EQ(condenser.update(step_inputs(), ReferencePreview(reference)).hessian, lagged.hessian);
}

MpcConfig hover_mpc(double lag_s, bool observer) {
  MpcConfig c = test::hover_mpc_on_tp(observer);
  c.actuator_time_constant_s = lag_s;
  return c;
}

struct LoopRun {
  std::vector<Input> commands;
  std::vector<State> states;
  std::vector<Input> estimates;
};

/// The controller on the hover model at ts whose torque lags the command by T_a
/// (the exact ZOH step of [x; tau]), from rest, tracking a constant reference.
LoopRun run_on_lagged_plant(MpcController& controller, double plant_lag_s, const Input& d, int samples) {
  const AffineModel continuous = linearise(QuadrotorParams::paper(), State::Zero(), Input::Zero());
  const DiscreteAffineModel plant = discretise(continuous, kTs, Discretisation::zoh);
  const ActuatorLagTerms lag = discretise_actuator_lag(continuous, kTs, plant_lag_s);
  const std::vector<Output> reference(400, Output(0.2, -0.1, 0.3));
  LoopRun run;
  controller.reset();
  State x = State::Zero();
  Input tau = Input::Zero();
  for (int k = 0; k < samples; ++k) {
    run.states.push_back(x);
    const Command c = controller.step(x, ReferencePreview(reference));
    controller.observe_applied(c.torque);
    run.commands.push_back(c.torque);
    run.estimates.push_back(c.diagnostics.disturbance_estimate);
    x = plant.a * x + lag.b_torque * (tau + d) + (plant.b - lag.b_torque) * (c.torque + d) + plant.r;
    tau = lag.pole.cwiseProduct(tau) + (Input::Ones() - lag.pole).cwiseProduct(c.torque);
  }
  return run;
}

/// The largest command difference between a controller modelling a lag of T_a and the lag-free
/// one, both on the plant with that lag.
double command_gap_to_lag_free(double lag_s) {
  MpcController lagged(QuadrotorParams::paper(), kTs, hover_mpc(lag_s, false));
  MpcController lag_free(QuadrotorParams::paper(), kTs, hover_mpc(0.0, false));
  const LoopRun a = run_on_lagged_plant(lagged, lag_s, Input::Zero(), 150);
  const LoopRun b = run_on_lagged_plant(lag_free, lag_s, Input::Zero(), 150);
  double gap = 0.0;
  for (std::size_t k = 0; k < a.commands.size(); ++k) {
    gap = std::max(gap, (a.commands[k] - b.commands[k]).cwiseAbs().maxCoeff());
  }
  return gap;
}

// GIVEN lags far below the sample time THEN the controller tends to the lag-free one, at first
// order in T_a (B_tau, a and the recorded mean's correction all vanish as T_a / ts): 100 times
// smaller a lag gives a 100 times smaller command difference.
TEST(MotorLagPrediction, AVanishingLagGivesTheLagFreeController) {
  const double small = command_gap_to_lag_free(1e-6);
  const double smaller = command_gap_to_lag_free(1e-8);
  EXPECT_LE(smaller, 1e-7);
  EXPECT_NEAR(small / smaller, 100.0, 5.0) << small << " " << smaller;
}

// GIVEN a constant matched disturbance on the lagged plant THEN the observer, told the modelled
// mean torque, converges to d (at steady state the motor torque equals the command) and the loop
// settles on the reference.
TEST(MotorLagPrediction, ObserverConvergesOnTheLaggedPlant) {
  const Input d(0.02, -0.015, 0.01);
  MpcController controller(QuadrotorParams::paper(), kTs, hover_mpc(kLag, true));
  const LoopRun run = run_on_lagged_plant(controller, kLag, d, 2500);
  EXPECT_LE((run.estimates.back() - d).cwiseAbs().maxCoeff(), 1e-6) << run.estimates.back().transpose();
  EXPECT_NEAR(run.states.back()(state_index::kPhi), 0.2, 1e-6);
  EXPECT_NEAR(run.states.back()(state_index::kPsi), 0.3, 1e-6);
}

TEST(MotorLagPrediction, StepIsAllocationFree) {
  MpcConfig c = hover_mpc(kLag, true);
  c.model = PredictionModel::fuzzy;
  MpcController controller(QuadrotorParams::paper(), kTs, c);
  EXPECT_EQ(test::allocations_of_steps(controller), 0U);
}

TEST(MotorLagPrediction, RefusesALagWithTheEulerModel) {
  MpcConfig c = hover_mpc(kLag, false);
  c.fuzzy.discretisation = Discretisation::euler;
  try {
    MpcController controller(QuadrotorParams::paper(), kTs, c);
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "actuator_time_constant_s: got 0.02 with euler (allowed: 0 unless fuzzy.discretisation is zoh)");
  }
}

}  // namespace
}  // namespace afmpc
