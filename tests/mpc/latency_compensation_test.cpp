// Latency compensation (MpcConfig::measurement_latency_samples, LatencyPredictor,
// docs/flight-rates.md "Measurement latency"): the history returns the torque of the measured
// sample, the prediction is the model driven by the recorded torques, and on a plant that is the
// controller's own model a controller fed L-samples-old measurements commands what an undelayed
// one commands.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/latency_predictor.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/mpc/mpc_timing.hpp"
#include "hover_mpc.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;

Input torque(int k) { return Input(0.01 * k, -0.02 + 0.003 * k, 0.001 * k * k); }

DiscreteAffineModel hover_model() {
  return FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
}

// GIVEN torques u_0, u_1, ... recorded one per sample THEN each record returns u_{k-L} (zero
// before the first), and L = 0 returns the torque itself.
TEST(LatencyPredictor, RecordReturnsTheTorqueOfTheMeasuredSample) {
  for (const int latency : {0, 1, 3}) {
    LatencyPredictor history(latency);
    EXPECT_EQ(history.latency_samples(), latency);
    for (int k = 0; k < 10; ++k) {
      const Input expected = k >= latency ? torque(k - latency) : Input::Zero();
      EXPECT_EQ(history.record_applied(torque(k)), expected) << "L " << latency << " k " << k;
    }
    history.reset();
    if (latency > 0) {
      EXPECT_EQ(history.record_applied(torque(7)), Input::Zero());
    }
  }
}

// GIVEN y_k = x_{k-L} and the torques applied since THEN the prediction is the closed form
// x_k = A^L y + sum_{i<L} A^{L-1-i} (B (u_{k-L+i} + d) + R), an independent computation.
TEST(LatencyPredictor, PredictionIsTheModelDrivenByTheRecordedTorques) {
  const DiscreteAffineModel model = [] {
    DiscreteAffineModel m = hover_model();
    m.r << 0.001, -0.002, 0.0005, 0.0, 0.0003, 0.001;  // an affine term, so R is exercised
    return m;
  }();
  const int latency = 4;
  LatencyPredictor history(latency);
  const int k = 9;  // records u_0 .. u_{k-1}; the step of sample k predicts with u_{k-L} .. u_{k-1}
  for (int j = 0; j < k; ++j) (void)history.record_applied(torque(j));
  State y;
  y << 0.1, -0.4, 0.05, 0.2, -0.02, 0.3;
  const Input d(0.002, -0.001, 0.0005);
  State expected = State::Zero();
  StateMatrix power = StateMatrix::Identity();  // A^{L-1-i}, from i = L-1 down
  for (int i = latency - 1; i >= 0; --i) {
    expected += power * (model.b * (torque(k - latency + i) + d) + model.r);
    power = model.a * power;
  }
  expected += power * y;
  const State predicted = history.predict(y, model, d);
  EXPECT_LE((predicted - expected).cwiseAbs().maxCoeff(), 1e-12) << predicted.transpose();
  EXPECT_EQ(LatencyPredictor(0).predict(y, model, d), y);
}

TEST(LatencyPredictor, RefusesLatenciesOutsideItsRange) {
  for (const int latency : {-1, kMaxLatencySamples + 1}) {
    try {
      LatencyPredictor history(latency);
      FAIL() << "accepted " << latency;
    } catch (const ParameterError& e) {
      EXPECT_EQ(std::string(e.what()),
                "measurement_latency_samples: got " + std::to_string(latency) + " (allowed: 0 .. 1000)");
    }
  }
}

MpcConfig hover_mpc(int latency, bool observer) {
  MpcConfig c = test::hover_mpc_on_tp(observer);
  c.measurement_latency_samples = latency;
  return c;
}

struct LoopRun {
  std::vector<Input> commands;
  std::vector<State> states;
};

/// The controller on the plant x_{k+1} = A x_k + B (u_k + d) + R of its own model, fed
/// y_k = x_{k-L} (x_0 before the start, where the plant rests at 0 with zero torque).
LoopRun run_on_own_model(MpcController& controller, int latency, const Input& d, int samples) {
  const DiscreteAffineModel plant = hover_model();
  const std::vector<Output> reference(200, Output(0.2, -0.1, 0.3));
  LoopRun run;
  State x = State::Zero();
  for (int k = 0; k < samples; ++k) {
    run.states.push_back(x);
    const State y = k >= latency ? run.states[static_cast<std::size_t>(k - latency)] : run.states.front();
    const Command c = controller.step(y, ReferencePreview(reference));
    controller.observe_applied(c.torque);
    run.commands.push_back(c.torque);
    x = plant.step(x, c.torque + d);
  }
  return run;
}

// GIVEN the plant is the hover MPC's own model and starts at rest THEN fed 5-samples-old
// measurements, the compensating controller commands what the undelayed one commands (its
// prediction is the true state), and one that ignores the latency does not.
TEST(LatencyCompensation, OnItsOwnModelTheDelayedLoopEqualsTheUndelayedOne) {
  const int latency = 5;
  MpcController undelayed(QuadrotorParams::paper(), kTs, hover_mpc(0, false));
  MpcController compensating(QuadrotorParams::paper(), kTs, hover_mpc(latency, false));
  MpcController ignoring(QuadrotorParams::paper(), kTs, hover_mpc(0, false));
  const LoopRun a = run_on_own_model(undelayed, 0, Input::Zero(), 150);
  const LoopRun b = run_on_own_model(compensating, latency, Input::Zero(), 150);
  const LoopRun c = run_on_own_model(ignoring, latency, Input::Zero(), 150);
  double gap_compensated = 0.0;
  double gap_ignored = 0.0;
  for (std::size_t k = 0; k < a.commands.size(); ++k) {
    gap_compensated = std::max(gap_compensated, (a.commands[k] - b.commands[k]).cwiseAbs().maxCoeff());
    gap_ignored = std::max(gap_ignored, (a.commands[k] - c.commands[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(gap_compensated, 1e-9);
  EXPECT_GE(gap_ignored, 1e-3);
}

// GIVEN a constant matched disturbance and a 5-sample latency THEN the observer, which follows
// the measurements' time, converges to d, and the loop then commands what the undelayed one does.
TEST(LatencyCompensation, WithAnObserverTheEstimateConvergesAndTheLoopsAgree) {
  const int latency = 5;
  const Input d(0.02, -0.015, 0.01);
  MpcController undelayed(QuadrotorParams::paper(), kTs, hover_mpc(0, true));
  MpcController compensating(QuadrotorParams::paper(), kTs, hover_mpc(latency, true));
  const LoopRun a = run_on_own_model(undelayed, 0, d, 1200);
  const LoopRun b = run_on_own_model(compensating, latency, d, 1200);
  EXPECT_LE((a.commands.back() - b.commands.back()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(b.states.back()(state_index::kPhi), 0.2, 1e-6);  // d compensated: no offset
}

TEST(LatencyCompensation, StepIsAllocationFree) {
  MpcController controller(QuadrotorParams::paper(), kTs, hover_mpc(8, true));
  EXPECT_EQ(test::allocations_of_steps(controller), 0U);
}

// GIVEN the latency in seconds THEN it resolves to whole samples of ts (not of Tp), 0 allowed,
// and a latency that is not a whole number of samples is refused with the nearest valid ones.
TEST(LatencyCompensation, LatencyInSecondsResolvesToSamples) {
  MpcConfig c;
  c.timing.prediction_step_s = 0.04;
  c.timing.measurement_latency_s = 0.008;
  EXPECT_EQ(resolve_timing(c, 0.004).measurement_latency_samples, 2);
  EXPECT_EQ(resolve_timing(c, 0.001).measurement_latency_samples, 8);
  c.timing.measurement_latency_s = 0.0;
  EXPECT_EQ(resolve_timing(c, 0.004).measurement_latency_samples, 0);
  c.timing.measurement_latency_s = 0.009;
  try {
    (void)resolve_timing(c, 0.004);
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "timing.measurement_latency_s: got 0.009 s (2.25 ts) (allowed: an integer multiple of ts = "
              "0.004 s, e.g. 0.008 or 0.012)");
  }
  c.timing.measurement_latency_s = -0.004;
  try {
    (void)resolve_timing(c, 0.004);
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "timing.measurement_latency_s: got -0.004 (allowed: >= 0 and finite [s])");
  }
}

}  // namespace
}  // namespace afmpc
