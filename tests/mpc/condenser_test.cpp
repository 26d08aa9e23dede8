#include "afmpc/mpc/condenser.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <random>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

/// A realistic frozen model: the T-S blend (ZOH, ts = 0.2 s) at a non-hover attitude, with a
/// non-zero affine term added so that the affine path is exercised.
DiscreteAffineModel test_model() {
  const FuzzyModel fuzzy(QuadrotorParams::paper(), 0.2, FuzzyModelConfig{});
  State x = State::Zero();
  x(state_index::kPhi) = 0.3;
  x(state_index::kTheta) = -0.2;
  DiscreteAffineModel m;
  fuzzy.blend(x, m);
  m.r << 0.01, -0.02, 0.003, 0.01, -0.004, 0.02;
  return m;
}

struct Case {
  int np, nc;
  bool move_weight;
};

CondenserConfig config_for(const Case& c) {
  CondenserConfig config;
  config.max_prediction_horizon = 25;
  config.control_horizon = c.nc;
  config.output_weight = Output(1.0, 2.0, 0.5);
  config.input_weight = Input(0.1, 0.2, 0.05);
  if (c.move_weight) config.move_weight = Input(0.3, 0.1, 0.2);
  return config;
}

StepInputs random_inputs(std::mt19937_64& g) {
  StepInputs in;
  for (int i = 0; i < kStateDim; ++i) in.state(i) = uniform(g, -0.5, 0.5);
  for (int i = 0; i < kStateDim; ++i) in.offset(i) = uniform(g, -0.01, 0.01);
  for (int i = 0; i < kInputDim; ++i) in.previous_input(i) = uniform(g, -0.3, 0.3);
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  in.lower = bounds.lower();
  in.upper = bounds.upper;
  in.rate_limit = 0.5 * bounds.upper;
  return in;
}

std::vector<Output> random_reference(std::mt19937_64& g, int n) {
  std::vector<Output> r(n);
  for (auto& v : r) v = Output(uniform(g, -0.5, 0.5), uniform(g, -0.5, 0.5), uniform(g, -0.5, 0.5));
  return r;
}

/// Step-by-step simulation of the frozen model with the moves held after Nu:
/// returns [y_1 .. y_Np] for decision U (3 Nu).
Eigen::VectorXd simulate(const DiscreteAffineModel& m, const StepInputs& in, const Eigen::VectorXd& u,
                         int np) {
  const int nu = static_cast<int>(u.size()) / 3;
  Eigen::VectorXd y(3 * np);
  State x = in.state;
  for (int j = 0; j < np; ++j) {
    const Input uj = u.segment<3>(3 * std::min(j, nu - 1));
    x = m.a * x + m.b * uj + m.r + in.offset;
    y.segment<3>(3 * j) = output_of(x);
  }
  return y;
}

TEST(Condenser, UnconstrainedMinimiserEqualsBruteForceLeastSquaresOfTheStackedPrediction) {
  const DiscreteAffineModel m = test_model();
  std::mt19937_64 g(42);
  for (const Case c : {Case{10, 3, false}, Case{10, 3, true}, Case{2, 3, false}, Case{2, 3, true},
                       Case{1, 1, false}, Case{25, 5, true}, Case{3, 3, false}, Case{7, 1, true}}) {
    Condenser condenser(config_for(c));
    const StepInputs in = random_inputs(g);
    const std::vector<Output> ref = random_reference(g, c.np + 1);
    const qp::Problem& p = condenser.condense(m, c.np, in, ReferencePreview(ref));
    const int nu = std::min(c.np, c.nc);
    ASSERT_EQ(p.num_variables(), 3 * nu);
    ASSERT_EQ(p.num_constraints(), 3 * nu);
    ASSERT_EQ(condenser.control_horizon(), nu);

    // GIVEN the stacked prediction built naively from unit-input simulations
    const Eigen::VectorXd y0 = simulate(m, in, Eigen::VectorXd::Zero(3 * nu), c.np);
    Eigen::MatrixXd h(3 * c.np, 3 * nu);
    for (int k = 0; k < 3 * nu; ++k) {
      h.col(k) = simulate(m, in, Eigen::VectorXd::Unit(3 * nu, k), c.np) - y0;
    }
    Eigen::VectorXd rref(3 * c.np);
    for (int j = 0; j < c.np; ++j) rref.segment<3>(3 * j) = ref[j + 1];
    // ... and the cost as one least-squares problem || [sqrtQ H; sqrtW; sqrtWd D] U - rhs ||^2
    const CondenserConfig cfg = config_for(c);
    const int rows = 3 * c.np + 6 * nu;
    Eigen::MatrixXd ls = Eigen::MatrixXd::Zero(rows, 3 * nu);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(rows);
    for (int j = 0; j < c.np; ++j) {
      const Eigen::Matrix3d sq = cfg.output_weight.cwiseSqrt().asDiagonal();
      ls.block(3 * j, 0, 3, 3 * nu) = sq * h.block(3 * j, 0, 3, 3 * nu);
      rhs.segment<3>(3 * j) = sq * (rref - y0).segment<3>(3 * j);
    }
    for (int i = 0; i < nu; ++i) {
      ls.block<3, 3>(3 * c.np + 3 * i, 3 * i) = cfg.input_weight.cwiseSqrt().asDiagonal();
      const Eigen::Matrix3d sd = cfg.move_weight.cwiseSqrt().asDiagonal();
      const int r0 = 3 * c.np + 3 * nu + 3 * i;
      ls.block<3, 3>(r0, 3 * i) = sd;
      if (i > 0) {
        ls.block<3, 3>(r0, 3 * (i - 1)) = -sd;
      } else {
        rhs.segment<3>(r0) = sd * in.previous_input;
      }
    }
    const Eigen::VectorXd brute = ls.colPivHouseholderQr().solve(rhs);

    // WHEN the condensed QP is minimised without constraints: U = -E^{-1} F
    const Eigen::LLT<Eigen::MatrixXd> llt(p.hessian);
    ASSERT_EQ(llt.info(), Eigen::Success);
    const Eigen::VectorXd u = llt.solve(-p.gradient);

    // THEN both agree (relative to the size of the solution), and H is the naive one.
    EXPECT_LE((u - brute).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + brute.cwiseAbs().maxCoeff()))
        << "np " << c.np << " nc " << c.nc << " move " << c.move_weight;
    Eigen::MatrixXd h_condensed;
    condenser.prediction_matrix(h_condensed);
    EXPECT_LE((h_condensed - h).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + h.cwiseAbs().maxCoeff()));
    EXPECT_LE((p.hessian - p.hessian.transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Condenser, PredictedTrajectoryMatchesStepByStepSimulationIncludingHeldMoves) {
  const DiscreteAffineModel m = test_model();
  std::mt19937_64 g(5);
  for (const Case c : {Case{10, 3, false}, Case{2, 3, false}, Case{20, 4, false}, Case{1, 2, false}}) {
    Condenser condenser(config_for(c));
    const StepInputs in = random_inputs(g);
    const std::vector<Output> ref = random_reference(g, 1);  // a preview of one sample is held
    condenser.condense(m, c.np, in, ReferencePreview(ref));
    const int nu = condenser.control_horizon();
    Eigen::VectorXd u(3 * nu);
    for (int i = 0; i < u.size(); ++i) u(i) = uniform(g, -0.8, 0.8);
    Eigen::VectorXd y(3 * c.np);
    condenser.predict_outputs(u, y);
    const Eigen::VectorXd expected = simulate(m, in, u, c.np);
    EXPECT_LE((y - expected).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()))
        << "np " << c.np << " nc " << c.nc;
    EXPECT_LE((condenser.free_response() - simulate(m, in, Eigen::VectorXd::Zero(3 * nu), c.np))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-13);
  }
}

TEST(Condenser, HeldLastMoveUsesTheCumulativeMarkovParameters) {
  const DiscreteAffineModel m = test_model();
  Condenser condenser(config_for({10, 3, false}));
  std::mt19937_64 g(9);
  const std::vector<Output> ref = random_reference(g, 11);
  condenser.condense(m, 10, random_inputs(g), ReferencePreview(ref));
  // y_{k+j} sees U_2 through sum_{l=0}^{j-3} C A^l B.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  StateMatrix power = StateMatrix::Identity();
  for (int j = 3; j <= 10; ++j) {
    sum += output_matrix() * power * m.b;
    power = power * m.a;
    EXPECT_LE((condenser.prediction_block(j, 2) - sum).cwiseAbs().maxCoeff(), 1e-12) << "j " << j;
  }
  EXPECT_EQ(condenser.prediction_block(2, 2), Eigen::Matrix3d::Zero());
}

TEST(Condenser, QuadraticFormReproducesTheCostUpToAConstant) {
  // J(U) - J(0) = 1/2 U'EU + F'U for any U: E and F are exactly the cost's Hessian and gradient.
  const DiscreteAffineModel m = test_model();
  std::mt19937_64 g(11);
  for (const Case c : {Case{10, 3, true}, Case{2, 3, true}, Case{15, 2, false}}) {
    Condenser condenser(config_for(c));
    const std::vector<Output> ref = random_reference(g, c.np + 1);
    const qp::Problem& p = condenser.condense(m, c.np, random_inputs(g), ReferencePreview(ref));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p.num_variables());
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd u(p.num_variables());
      for (int i = 0; i < u.size(); ++i) u(i) = uniform(g, -1.0, 1.0);
      const double quadratic = 0.5 * u.dot(p.hessian * u) + p.gradient.dot(u);
      const double direct = condenser.cost(u) - condenser.cost(zero);
      EXPECT_NEAR(direct, quadratic, 1e-10 * (1.0 + std::abs(direct)));
    }
  }
}

TEST(Condenser, ShortHorizonShrinksTheEffectiveControlHorizonAndTheQp) {
  Condenser condenser(config_for({2, 3, false}));
  std::mt19937_64 g(3);
  const std::vector<Output> ref = random_reference(g, 30);
  const DiscreteAffineModel m = test_model();
  for (int np = 1; np <= 6; ++np) {
    const qp::Problem& p = condenser.condense(m, np, random_inputs(g), ReferencePreview(ref));
    EXPECT_EQ(condenser.prediction_horizon(), np);
    EXPECT_EQ(p.num_variables(), 3 * std::min(np, 3));
    EXPECT_EQ(&p, &condenser.problem());
  }
  condenser.condense(m, 1000, random_inputs(g), ReferencePreview(ref));  // clamped to the capacity
  EXPECT_EQ(condenser.prediction_horizon(), 25);
  condenser.condense(m, 0, random_inputs(g), ReferencePreview(ref));
  EXPECT_EQ(condenser.prediction_horizon(), 1);
}

TEST(Condenser, ASmallestHorizonKeepsOnlyTheProblemsItCanReachAndGivesTheSameProblems) {
  // GIVEN a condenser for every Np from 1 and one told that Np >= 2 (a policy's minimum)
  Condenser every(config_for({0, 3, true}));
  CondenserConfig from_two = config_for({0, 3, true});
  from_two.min_prediction_horizon = 2;
  Condenser reachable(from_two);
  EXPECT_EQ(reachable.problem().num_variables(), 6);  // before any prepare(): the smallest it keeps
  std::mt19937_64 g(5);
  const std::vector<Output> ref = random_reference(g, 30);
  const DiscreteAffineModel m = test_model();
  // WHEN both condense the same QPs for Np in [2, 6]
  for (int np = 2; np <= 6; ++np) {
    const StepInputs in = random_inputs(g);
    const qp::Problem& a = every.condense(m, np, in, ReferencePreview(ref));
    const qp::Problem& b = reachable.condense(m, np, in, ReferencePreview(ref));
    // THEN the problems are the same, bit for bit
    EXPECT_EQ(b.hessian, a.hessian) << np;
    EXPECT_EQ(b.gradient, a.gradient) << np;
    EXPECT_EQ(b.constraint_matrix, a.constraint_matrix) << np;
    EXPECT_EQ(b.constraint_lower, a.constraint_lower) << np;
    EXPECT_EQ(b.variable_upper, a.variable_upper) << np;
  }
  // and an Np below the smallest is clamped to it (Nu = 2: the smallest problem it keeps)
  reachable.condense(m, 1, random_inputs(g), ReferencePreview(ref));
  EXPECT_EQ(reachable.prediction_horizon(), 2);
  EXPECT_EQ(reachable.problem().num_variables(), 6);
}

TEST(Condenser, OffsetEntersThePredictionLikeTheAffineTerm) {
  const DiscreteAffineModel m = test_model();
  std::mt19937_64 g(13);
  StepInputs in = random_inputs(g);
  const std::vector<Output> ref = random_reference(g, 11);
  Condenser a(config_for({10, 3, true})), b(config_for({10, 3, true}));
  const qp::Problem& pa = a.condense(m, 10, in, ReferencePreview(ref));
  DiscreteAffineModel shifted = m;
  shifted.r += in.offset;
  in.offset.setZero();
  const qp::Problem& pb = b.condense(shifted, 10, in, ReferencePreview(ref));
  EXPECT_LE((pa.gradient - pb.gradient).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(pa.hessian, pb.hessian);
}

TEST(Condenser, ConstraintRowsEncodeExactlyTheRateLimits) {
  const DiscreteAffineModel m = test_model();
  std::mt19937_64 g(17);
  for (const int np : {10, 2}) {
    Condenser condenser(config_for({np, 3, false}));
    const std::vector<Output> ref = random_reference(g, 1);
    const StepInputs in = random_inputs(g);
    const qp::Problem& p = condenser.condense(m, np, in, ReferencePreview(ref));
    const int nu = condenser.control_horizon();
    int inside = 0, outside = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      // Moves near the rate limit so that both outcomes occur.
      Eigen::VectorXd u(3 * nu);
      Input previous = in.previous_input;
      for (int i = 0; i < nu; ++i) {
        for (int c = 0; c < 3; ++c) {
          u(3 * i + c) = previous(c) + uniform(g, -1.15, 1.15) * in.rate_limit(c);
        }
        previous = u.segment<3>(3 * i);
      }
      bool within_limits = true;
      for (int i = 0; i < nu; ++i) {
        const Input du =
            u.segment<3>(3 * i) - (i == 0 ? in.previous_input : Input(u.segment<3>(3 * (i - 1))));
        within_limits = within_limits && (du.cwiseAbs().array() <= in.rate_limit.array()).all();
      }
      const Eigen::VectorXd au = p.constraint_matrix * u;
      const bool rows_satisfied = (au.array() >= p.constraint_lower.array()).all() &&
                                  (au.array() <= p.constraint_upper.array()).all();
      EXPECT_EQ(rows_satisfied, within_limits);
      (within_limits ? inside : outside) += 1;
    }
    EXPECT_GT(inside, 50);
    EXPECT_GT(outside, 50);
    // Amplitude limits are the variable bounds of every move.
    for (int i = 0; i < nu; ++i) {
      EXPECT_EQ(Input(p.variable_lower.segment<3>(3 * i)), in.lower);
      EXPECT_EQ(Input(p.variable_upper.segment<3>(3 * i)), in.upper);
    }
  }
}

TEST(Condenser, CondensingAStepIsAllocationFree) {
  CondenserConfig config = config_for({20, 3, true});
  config.max_prediction_horizon = 200;
  Condenser condenser(config);
  std::mt19937_64 g(19);
  const std::vector<Output> ref = random_reference(g, 201);
  const StepInputs in = random_inputs(g);
  const FuzzyModel fuzzy(QuadrotorParams::paper(), 0.2, FuzzyModelConfig{});
  DiscreteAffineModel m;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(9), y = Eigen::VectorXd::Zero(3 * 200);
  const ReferencePreview preview(ref);
  test::AllocationCounter counter;
  double sink = 0.0;
  for (const int np : {10, 9, 1, 2, 3, 200, 57}) {
    fuzzy.blend(in.state, m);
    const qp::Problem& p = condenser.condense(m, np, in, preview);
    sink += p.gradient(0);
    if (condenser.control_horizon() == 3) {
      condenser.predict_outputs(u, y.head(3 * np));
      sink += condenser.cost(u);
    }
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
  static_assert(noexcept(condenser.condense(m, 10, in, preview)));
}

TEST(CondenserConfig, ValidateNamesTheOffendingField) {
  const auto field_of = [](const CondenserConfig& c) {
    try {
      c.validate();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("<none>");
  };
  CondenserConfig c;
  EXPECT_EQ(field_of(c), "<none>");
  c.control_horizon = 0;
  EXPECT_EQ(field_of(c), "control_horizon");
  c = {};
  c.max_prediction_horizon = 0;
  EXPECT_EQ(field_of(c), "max_prediction_horizon");
  c = {};
  c.min_prediction_horizon = 0;
  EXPECT_EQ(field_of(c), "min_prediction_horizon");
  c.min_prediction_horizon = c.max_prediction_horizon + 1;
  EXPECT_EQ(field_of(c), "min_prediction_horizon");
  try {
    c.validate();
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "min_prediction_horizon: got 21 (allowed: 1 .. max_prediction_horizon (20))");
  }
  c = {};
  c.output_weight(1) = -1.0;
  EXPECT_EQ(field_of(c), "output_weight[1]");
  c = {};
  c.input_weight(2) = 0.0;
  EXPECT_EQ(field_of(c), "input_weight[2]");
  c.move_weight(2) = 0.1;  // a move weight alone keeps E positive definite
  EXPECT_EQ(field_of(c), "<none>");
}

TEST(MpcConfig, ValidateNamesNestedFields) {
  const auto field_of = [](const MpcConfig& c) {
    try {
      c.validate();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return std::string("<none>");
  };
  MpcConfig c;
  EXPECT_EQ(field_of(c), "<none>");
  c.fuzzy.sigma_rad = -1.0;
  EXPECT_EQ(field_of(c), "fuzzy.sigma_rad");
  c = {};
  c.horizon.alpha = 0;
  EXPECT_EQ(field_of(c), "horizon.alpha");
  c = {};
  c.observer = ObserverConfig{};
  EXPECT_EQ(field_of(c), "<none>");
  c.observer->lambda(1) = 1.0;
  EXPECT_EQ(field_of(c), "observer.lambda[1]");
  c = {};
  c.control_horizon = 0;
  EXPECT_EQ(field_of(c), "control_horizon");
  c = {};
  c.rate_limit_fraction = 0.0;
  EXPECT_EQ(field_of(c), "rate_limit_fraction");
  c = {};
  c.input_weight(0) = -0.1;
  EXPECT_EQ(field_of(c), "input_weight[0]");
  c = {};
  c.max_qp_iterations = -1;
  EXPECT_EQ(field_of(c), "max_qp_iterations");
}

}  // namespace
}  // namespace afmpc
