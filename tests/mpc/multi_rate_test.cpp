// Multi-rate prediction (MpcConfig::prediction_step_samples, docs/flight-rates.md): the model on
// the prediction step Tp = m ts is the exact ZOH of m sample steps, the condenser reads the
// reference every m samples and widens the later rate rows by m, and the controller's QP is the
// one an independent condenser builds from the Tp model.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;
constexpr int kSteps = 10;  // m: Tp = 0.04 s

State tilted_state() {
  State x = State::Zero();
  x << 0.2, 0.5, -0.1, -0.3, 0.05, 0.2;
  return x;
}

// GIVEN the rule models at ts and at m ts THEN one Tp step with a constant input is m ts steps:
// A_Tp = A_ts^m, B_Tp = sum_i A_ts^i B_ts, R_Tp = sum_i A_ts^i R_ts (exact ZOH, to rounding).
TEST(MultiRate, ThePredictionStepModelIsMSampleStepsOfTheSampleModel) {
  const FuzzyModel fine(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  const FuzzyModel coarse(QuadrotorParams::paper(), kTs * kSteps, FuzzyModelConfig{});
  DiscreteAffineModel a;
  DiscreteAffineModel b;
  ASSERT_TRUE(fine.blend(tilted_state(), a));
  ASSERT_TRUE(coarse.blend(tilted_state(), b));
  // The blend is of exact discretisations of each rule, so compare rule by rule.
  for (int rule = 0; rule < fine.rule_count(); ++rule) {
    const DiscreteAffineModel& f = fine.local_model(rule);
    const DiscreteAffineModel& c = coarse.local_model(rule);
    StateMatrix power = StateMatrix::Identity();
    InputMatrix b_sum = InputMatrix::Zero();
    State r_sum = State::Zero();
    for (int i = 0; i < kSteps; ++i) {
      b_sum += power * f.b;
      r_sum += power * f.r;
      power = f.a * power;
    }
    EXPECT_LE((power - c.a).cwiseAbs().maxCoeff(), 1e-12) << "rule " << rule;
    EXPECT_LE((b_sum - c.b).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + c.b.cwiseAbs().maxCoeff()))
        << "rule " << rule;
    EXPECT_LE((r_sum - c.r).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + c.r.cwiseAbs().maxCoeff()))
        << "rule " << rule;
  }
}

// GIVEN a reference sampled at ts THEN a stride of m gives the QP of the same reference decimated
// to Tp with stride 1, bit for bit, and the rate rows after the first are m times as wide.
TEST(MultiRate, TheCondenserReadsEveryMthSampleAndWidensTheLaterRateRows) {
  const FuzzyModel coarse(QuadrotorParams::paper(), kTs * kSteps, FuzzyModelConfig{});
  DiscreteAffineModel model;
  ASSERT_TRUE(coarse.blend(tilted_state(), model));
  CondenserConfig config;
  config.max_prediction_horizon = 20;
  config.control_horizon = 3;
  const int np = 15;
  std::vector<Output> fine_reference(np * kSteps + 1);
  for (std::size_t k = 0; k < fine_reference.size(); ++k) {
    const double t = kTs * static_cast<double>(k);
    fine_reference[k] = Output(0.3 * std::sin(6.0 * t), 0.2 * std::cos(4.0 * t), 0.1 * t);
  }
  std::vector<Output> decimated;
  for (int j = 0; j <= np; ++j) decimated.push_back(fine_reference[static_cast<std::size_t>(j * kSteps)]);
  StepInputs inputs;
  inputs.state = tilted_state();
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  inputs.lower = bounds.lower();
  inputs.upper = bounds.upper;
  inputs.rate_limit = 0.5 * bounds.upper;
  inputs.previous_input = Input(0.1, -0.2, 0.01);

  Condenser strided(config);
  inputs.step_samples = kSteps;
  const qp::Problem a = strided.condense(model, np, inputs, ReferencePreview(fine_reference));
  Condenser plain(config);
  inputs.step_samples = 1;
  const qp::Problem b = plain.condense(model, np, inputs, ReferencePreview(decimated));

  EXPECT_EQ(a.hessian, b.hessian);
  EXPECT_EQ(a.gradient, b.gradient);
  EXPECT_EQ(a.variable_lower, b.variable_lower);
  EXPECT_EQ(a.variable_upper, b.variable_upper);
  EXPECT_EQ(a.constraint_lower.head<3>(), b.constraint_lower.head<3>());  // |U_0 - u_prev| <= l over ts
  EXPECT_EQ(a.constraint_upper.head<3>(), b.constraint_upper.head<3>());
  for (int i = 3; i < a.num_constraints(); ++i) {
    EXPECT_EQ(a.constraint_upper[i], kSteps * b.constraint_upper[i]) << "row " << i;
    EXPECT_EQ(a.constraint_lower[i], kSteps * b.constraint_lower[i]) << "row " << i;
  }
}

class CapturingSink final : public QpSink {
 public:
  void on_qp(const qp::Problem& problem) noexcept override { last = problem; }
  qp::Problem last;
};

// GIVEN DO-AFMPC with a prediction step of m samples THEN its QP is the one an independent
// condenser builds from the model discretised at Tp (the observer's model stays at ts), and it
// reads Np_max m samples of preview.
TEST(MultiRate, TheControllersQpIsTheCondensedProblemOfThePredictionStepModel) {
  MpcConfig config;
  config.prediction_step_samples = kSteps;
  config.horizon.rule = "fixed";
  config.horizon.initial = 20;
  config.observer = ObserverConfig{};
  MpcController controller(QuadrotorParams::paper(), kTs, config);
  EXPECT_EQ(controller.preview_length(), 1 + 20 * kSteps);
  CapturingSink sink;
  controller.set_qp_sink(&sink);
  std::vector<Output> reference(static_cast<std::size_t>(controller.preview_length()));
  for (std::size_t k = 0; k < reference.size(); ++k)
    reference[k] = Output(0.2, 0.1 * kTs * static_cast<double>(k), -0.1);
  const Command command = controller.step(tilted_state(), ReferencePreview(reference));
  ASSERT_EQ(command.diagnostics.solve_status, SolveStatus::optimal);

  const FuzzyModel coarse(QuadrotorParams::paper(), kTs * kSteps, config.fuzzy);
  DiscreteAffineModel model;
  ASSERT_TRUE(coarse.blend(tilted_state(), model));
  Condenser condenser(CondenserConfig::from(config));
  StepInputs inputs;
  inputs.state = tilted_state();
  inputs.lower = controller.bounds().lower();
  inputs.upper = controller.bounds().upper;
  inputs.rate_limit = controller.rate_limit();
  inputs.step_samples = kSteps;
  const qp::Problem& expected = condenser.condense(model, 20, inputs, ReferencePreview(reference));
  EXPECT_EQ(sink.last.hessian, expected.hessian);
  EXPECT_EQ(sink.last.gradient, expected.gradient);
  EXPECT_EQ(sink.last.constraint_lower, expected.constraint_lower);
  EXPECT_EQ(sink.last.constraint_upper, expected.constraint_upper);
}

// GIVEN the flight preset's shape (Tp = 10 ts, adaptive Np in [10, 20], observer) THEN a hundred
// steps along a moving reference allocate nothing and every QP is solved.
TEST(MultiRate, AMultiRateStepAllocatesNothing) {
  MpcConfig config;
  config.prediction_step_samples = kSteps;
  config.horizon.initial = 20;
  config.horizon.minimum = 10;
  config.horizon.maximum = 20;
  config.move_weight = Input::Ones();
  config.observer = ObserverConfig{};
  MpcController controller(QuadrotorParams::paper(), kTs, config);
  std::vector<Output> reference(static_cast<std::size_t>(controller.preview_length()));
  State x = tilted_state();
  const test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    for (std::size_t j = 0; j < reference.size(); ++j) {
      reference[j] = Output(0.3 * std::sin(0.05 * static_cast<double>(k + static_cast<int>(j))), 0.1, -0.1);
    }
    const Command c = controller.step(x, ReferencePreview(reference));
    ASSERT_EQ(c.diagnostics.solve_status, SolveStatus::optimal) << k;
    x(state_index::kPhi) += 0.001;
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
}  // namespace afmpc
