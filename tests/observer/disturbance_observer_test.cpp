#include "afmpc/observer/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;

double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

ObserverConfig config_with(ObserverForm form, const Input& lambda = Input(0.5, 0.2, -0.3)) {
  ObserverConfig c;
  c.form = form;
  c.lambda = lambda;
  return c;
}

Input disturbance(int k) {  // a varying torque [N m]: the law holds for any sequence d_k
  return Input(0.1 * std::sin(0.3 * k), -0.05 + 0.02 * std::cos(0.7 * k), 0.03);
}

TEST(DisturbanceObserver, NoEstimateBeforeTheFirstMeasurementAndZeroAtIt) {
  const DiscreteAffineModel m =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  for (const ObserverForm form : {ObserverForm::literal, ObserverForm::increment}) {
    DisturbanceObserver observer(config_with(form));
    EXPECT_FALSE(observer.initialised());
    EXPECT_FALSE(observer.current().has_value());
    EXPECT_FALSE(observer.record_applied_input(Input::Ones()));  // nothing pending
    const State x = State::Constant(0.3);
    const std::optional<Input> d0 = observer.estimate(x, m);
    ASSERT_TRUE(d0.has_value());
    EXPECT_EQ(*d0, Input::Zero());  // z_0 = K x_0
    EXPECT_TRUE(observer.initialised());
    observer.reset();
    EXPECT_FALSE(observer.current().has_value());
  }
}

TEST(DisturbanceObserver, ConstantModelFollowsTheFirstOrderErrorLawForBothForms) {
  // GIVEN plant = model (hover, ZOH): x_{k+1} = A x + B u + R + B d_k, with an affine term
  DiscreteAffineModel m =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  m.r << 0.001, -0.002, 0.0005, 0.001, 0.0, -0.001;
  const Input lambda(0.5, 0.2, -0.3);
  for (const ObserverForm form : {ObserverForm::literal, ObserverForm::increment}) {
    DisturbanceObserver observer(config_with(form, lambda));
    std::mt19937_64 g(99);
    State x = State::Zero();
    x(0) = 0.1;
    Input expected = Input::Zero();  // d̂_0 = 0
    double worst = 0.0;
    for (int k = 0; k < 60; ++k) {
      const std::optional<Input> d_hat = observer.estimate(x, m);
      ASSERT_TRUE(d_hat.has_value());
      worst = std::max(worst, (*d_hat - expected).cwiseAbs().maxCoeff());
      const Input u(uniform(g, -0.05, 0.05), uniform(g, -0.05, 0.05), uniform(g, -0.01, 0.01));
      ASSERT_TRUE(observer.record_applied_input(u));
      // THEN d̂_{k+1} = Lambda d̂_k + (I - Lambda) d_k
      expected = lambda.asDiagonal() * expected + (Input::Ones() - lambda).asDiagonal() * disturbance(k);
      x = m.a * x + m.b * (u + disturbance(k)) + m.r;
    }
    EXPECT_LE(worst, 1e-12) << (form == ObserverForm::literal ? "literal" : "increment");
  }
}

/// Per-axis feedback u = F x placing both poles of each discretised double integrator at `pole`.
Eigen::Matrix<double, 3, 6> axis_feedback(const DiscreteAffineModel& hover, double pole) {
  Eigen::Matrix<double, 3, 6> f = Eigen::Matrix<double, 3, 6>::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const double b1 = hover.b(2 * axis, axis), b2 = hover.b(2 * axis + 1, axis);
    const double k1 = (1.0 - pole) * (1.0 - pole) / (b2 * kTs);
    const double k2 = (2.0 - 2.0 * pole - b1 * k1) / b2;
    f(axis, 2 * axis) = -k1;
    f(axis, 2 * axis + 1) = -k2;
  }
  return f;
}

/// Runs both forms on the fuzzy model (plant = the T-S blend at x_k, so the model is exact) and
/// returns the largest deviation from the error law, for each form.
struct Deviation {
  double literal = 0.0;
  double increment = 0.0;
  double literal_mean = 0.0;
  double max_angle = 0.0;  // largest |phi|, |theta|, |psi| of the manoeuvre [rad]
};

Deviation fuzzy_deviation(Discretisation method) {
  FuzzyModelConfig fc;
  fc.discretisation = method;
  const FuzzyModel fuzzy(QuadrotorParams::paper(), kTs, fc);
  const Input lambda = Input::Constant(0.5);  // docs/experiments.md
  const DiscreteAffineModel hover = FuzzyModel::hover(QuadrotorParams::paper(), kTs, method).local_model(0);
  const Eigen::Matrix<double, 3, 6> feedback = axis_feedback(hover, 0.6);
  Deviation out;
  for (const ObserverForm form : {ObserverForm::literal, ObserverForm::increment}) {
    DisturbanceObserver observer(config_with(form, lambda));
    State x = State::Zero();
    Input expected = Input::Zero();
    double worst = 0.0, sum = 0.0;
    for (int k = 0; k < 100; ++k) {
      DiscreteAffineModel m;
      fuzzy.blend(x, m);
      const std::optional<Input> d_hat = observer.estimate(x, m);
      const double deviation = (*d_hat - expected).cwiseAbs().maxCoeff();
      worst = std::max(worst, deviation);
      sum += deviation / 100.0;
      out.max_angle = std::max(out.max_angle, output_of(x).cwiseAbs().maxCoeff());
      // A manoeuvre through the grid: a PD law tracking roll/pitch swings of +-0.5 rad.
      State target = State::Zero();
      target(0) = 0.5 * std::sin(0.3 * k);
      target(2) = 0.5 * std::cos(0.2 * k);
      target(4) = 0.3 * std::sin(0.1 * k);
      const Input u = feedback * (x - target);
      observer.record_applied_input(u);
      expected = lambda.asDiagonal() * expected + (Input::Ones() - lambda).asDiagonal() * disturbance(k);
      x = m.a * x + m.b * (u + disturbance(k)) + m.r;
    }
    (form == ObserverForm::literal ? out.literal : out.increment) = worst;
    if (form == ObserverForm::literal) out.literal_mean = sum;
  }
  return out;
}

TEST(DisturbanceObserver, WithABlendedModelTheIncrementFormIsExactAndTheLiteralFormDrifts) {
  const Deviation zoh = fuzzy_deviation(Discretisation::zoh);
  const Deviation euler = fuzzy_deviation(Discretisation::euler);
  std::printf(
      "[ figures  ] |d_hat - law| [N m], 100 steps, angles up to %.2f rad: zoh literal max %.3e mean %.3e, "
      "increment max %.3e; euler literal max %.3e, increment max %.3e\n",
      zoh.max_angle, zoh.literal, zoh.literal_mean, zoh.increment, euler.literal, euler.increment);
  EXPECT_LE(zoh.increment, 1e-12);
  EXPECT_GT(zoh.literal, 1e-6);  // (K_{k+1} - K_k) x_{k+1}: B_d changes with the memberships
  // Euler's B = B_c ts is the same in every rule, so K is constant and both forms are exact.
  EXPECT_LE(euler.increment, 1e-12);
  EXPECT_LE(euler.literal, 1e-12);
}

TEST(DisturbanceObserver, SkippedInputRecordReinitialisesInsteadOfUsingAStaleZ) {
  const DiscreteAffineModel m =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  DisturbanceObserver observer(config_with(ObserverForm::increment));
  State x = State::Zero();
  observer.estimate(x, m);
  observer.record_applied_input(Input::Zero());
  x = m.a * x + m.b * Input(0.1, 0.1, 0.1);  // a disturbance of 0.1 N m acted
  EXPECT_GT(observer.estimate(x, m)->norm(), 0.01);
  // no record_applied_input(): the next estimate starts over
  EXPECT_EQ(*observer.estimate(x, m), Input::Zero());
}

TEST(DisturbanceObserver, NonFiniteInputsAreRejectedWithoutChangingTheState) {
  const DiscreteAffineModel m =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  DisturbanceObserver observer(config_with(ObserverForm::literal));
  State x = State::Zero();
  x(1) = NAN;
  EXPECT_FALSE(observer.estimate(x, m).has_value());
  EXPECT_FALSE(observer.initialised());
  DiscreteAffineModel bad = m;
  bad.b.setZero();  // G = B rank-deficient: no pseudo-inverse
  EXPECT_FALSE(observer.estimate(State::Zero(), bad).has_value());
  ASSERT_TRUE(observer.estimate(State::Zero(), m).has_value());
  EXPECT_FALSE(observer.record_applied_input(Input(NAN, 0.0, 0.0)));
}

TEST(DisturbanceObserver, GainIsLambdaWeightedPseudoInverse) {
  const DiscreteAffineModel m =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  ObserverGain k;
  const Input lambda(0.5, 0.2, -0.3);
  ASSERT_TRUE(observer_gain(lambda, m.b, k));
  // K G = I - Lambda (defining property of the left inverse).
  const Eigen::Matrix3d kg = k * m.b;
  EXPECT_LE((kg - Eigen::Matrix3d((Input::Ones() - lambda).asDiagonal())).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(DisturbanceObserver, StepIsAllocationFreeAndNoexcept) {
  const FuzzyModel fuzzy(QuadrotorParams::paper(), kTs, FuzzyModelConfig{});
  DisturbanceObserver literal(config_with(ObserverForm::literal)),
      increment(config_with(ObserverForm::increment));
  State x = State::Constant(0.1);
  DiscreteAffineModel m;
  test::AllocationCounter counter;
  double sink = 0.0;
  for (int k = 0; k < 20; ++k) {
    fuzzy.blend(x, m);
    sink += (*literal.estimate(x, m))(0) + (*increment.estimate(x, m))(0);
    literal.record_applied_input(Input::Constant(0.01));
    increment.record_applied_input(Input::Constant(0.01));
    x = m.step(x, Input::Constant(0.01));
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
  static_assert(noexcept(literal.estimate(x, m)));
  const Input u = Input::Zero();
  static_assert(noexcept(literal.record_applied_input(u)));
}

TEST(ObserverConfig, ValidateRejectsLambdaOutsideTheUnitInterval) {
  const auto field_of = [](const ObserverConfig& c) {
    try {
      c.validate();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("<none>");
  };
  ObserverConfig c;
  EXPECT_EQ(field_of(c), "<none>");
  c.lambda(0) = 1.0;
  EXPECT_EQ(field_of(c), "lambda[0]");
  c.lambda(0) = -0.999;
  EXPECT_EQ(field_of(c), "<none>");
  c.lambda(2) = -1.0;
  EXPECT_EQ(field_of(c), "lambda[2]");
  c.lambda(2) = NAN;
  EXPECT_EQ(field_of(c), "lambda[2]");
  EXPECT_THROW(DisturbanceObserver{c}, ParameterError);
}

TEST(CompensationGain, IsMinusIdentityForAMatchedDisturbance) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const DiscreteAffineModel hover = FuzzyModel::hover(params, kTs, Discretisation::zoh).local_model(0);
  const Eigen::Matrix<double, 3, 6> f = axis_feedback(hover, 0.6);
  const StateMatrix closed = hover.a + hover.b * f;
  ASSERT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 1.0);  // the feedback is stabilising
  EXPECT_LE((compensation_gain(hover, hover.b, f) + Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
            1e-12);
  // ... also for a blended (coupled) model of the grid and another feedback
  const FuzzyModel fuzzy(params, kTs, FuzzyModelConfig{});
  State x = State::Zero();
  x(0) = 0.4;
  x(2) = -0.3;
  DiscreteAffineModel m;
  fuzzy.blend(x, m);
  EXPECT_LE((compensation_gain(m, m.b, axis_feedback(hover, 0.3)) + Eigen::Matrix3d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-10);
}

TEST(CompensationGain, SatisfiesTheSteadyStateConditionForAnUnmatchedDisturbance) {
  const DiscreteAffineModel hover =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  const Eigen::Matrix<double, 3, 6> f = axis_feedback(hover, 0.6);
  std::mt19937_64 gen(3);
  InputMatrix g;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 3; ++j) g(i, j) = uniform(gen, -1.0, 1.0);
  }
  const Eigen::Matrix3d kd = compensation_gain(hover, g, f);
  // Residual of C Phi (B K_d + G) = 0 with Phi = (I - A - B F)^{-1}.
  const StateMatrix phi = (StateMatrix::Identity() - hover.a - hover.b * f).inverse();
  const Eigen::Matrix3d residual = output_matrix() * phi * (hover.b * kd + g);
  EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-10);
  // And the closed loop settles with zero output for a constant d: simulate to steady state.
  const Input d(0.05, -0.02, 0.01);
  State x = State::Zero();
  for (int k = 0; k < 400; ++k) x = hover.a * x + hover.b * (f * x + kd * d) + g * d;
  EXPECT_LE(output_of(x).cwiseAbs().maxCoeff(), 1e-10);
  // Without a stabilising feedback the double integrator has no steady state: reported.
  EXPECT_THROW(compensation_gain(hover, hover.b, Eigen::Matrix<double, 3, 6>::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace afmpc
