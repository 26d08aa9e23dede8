#include "afmpc/mpc/unconstrained_feedback.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/qp/solver.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;
constexpr int kHorizons[] = {3, 6, 10, 20};

/// Uniform in [-scale, scale], mapped from mt19937_64 by hand (portable across standard libraries).
double uniform(std::mt19937_64& rng, double scale) {
  return scale * (2.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1.0);
}

State random_state(std::mt19937_64& rng) {
  State x;
  for (int i = 0; i < kStateDim; ++i) x(i) = uniform(rng, i % 2 == 0 ? 0.6 : 1.5);
  return x;
}

double spectral_radius(const StateMatrix& m) {
  const Eigen::EigenSolver<StateMatrix> es(m, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

/// GIVEN no constraints, zero reference, R = 0 and u_prev = 0 THEN the QP minimiser's first move is K x.
TEST(UnconstrainedFeedback, ReproducesTheUnconstrainedQpFirstMoveForRandomStates) {
  const QuadrotorParams params;
  const MpcConfig config;  // docs/experiments.md weights, Nc = 3
  const FuzzyModel fuzzy(params, kTs, config.fuzzy);
  const FuzzyModel hover = FuzzyModel::hover(params, kTs, config.fuzzy.discretisation);
  const std::vector<Output> zero_reference(1, Output::Zero());
  const ReferencePreview reference{std::span<const Output>(zero_reference)};
  qp::Solver solver(kInputDim * config.control_horizon, kInputDim * config.control_horizon);
  for (const int np : kHorizons) {
    for (int rule = -1; rule < fuzzy.rule_count(); ++rule) {
      DiscreteAffineModel model = rule < 0 ? hover.local_model(0) : fuzzy.local_model(rule);
      Condenser condenser(CondenserConfig::from(config));
      const FeedbackGain k = unconstrained_feedback(condenser, model, np);
      ASSERT_TRUE(k.allFinite());
      model.r.setZero();  // the law is for R = 0
      for (int trial = 0; trial < 20; ++trial) {
        std::mt19937_64 rng(0x5eedULL * 1000003ULL +
                            static_cast<std::uint64_t>(np * 100 + (rule + 1)) * 131ULL +
                            static_cast<std::uint64_t>(trial));
        StepInputs inputs;  // infinite limits, u_prev = 0
        inputs.state = random_state(rng);
        const qp::Problem& problem = condenser.condense(model, np, inputs, reference);
        ASSERT_EQ(solver.solve(problem), qp::Status::optimal);
        ASSERT_EQ(solver.result().active_set_size, 0);
        const Input u_qp = solver.result().x.head<kInputDim>();
        const Input u_k = k * inputs.state;
        EXPECT_LT((u_qp - u_k).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + u_qp.cwiseAbs().maxCoeff()))
            << "Np=" << np << " rule=" << rule << " trial=" << trial;
      }
    }
  }
}

TEST(UnconstrainedFeedback, IgnoresTheAffineTermOfTheModel) {
  const QuadrotorParams params;
  const MpcConfig config;
  const FuzzyModel fuzzy(params, kTs, config.fuzzy);
  DiscreteAffineModel model = fuzzy.local_model(0);
  Condenser condenser(CondenserConfig::from(config));
  DiscreteAffineModel with_r = model;
  with_r.r = State::Constant(0.05);
  model.r.setZero();
  const FeedbackGain a = unconstrained_feedback(condenser, model, 10);
  const FeedbackGain b = unconstrained_feedback(condenser, with_r, 10);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-14);
}

/// The unconstrained law stabilises the hover model: rho(A + B K) < 1 for every horizon of E1.
TEST(UnconstrainedFeedback, ClosedLoopOfTheHoverModelIsSchurStable) {
  const QuadrotorParams params;
  const MpcConfig config;
  const FuzzyModel hover = FuzzyModel::hover(params, kTs, config.fuzzy.discretisation);
  const DiscreteAffineModel& model = hover.local_model(0);
  for (const int np : kHorizons) {
    Condenser condenser(CondenserConfig::from(config));
    const FeedbackGain k = unconstrained_feedback(condenser, model, np);
    const StateMatrix closed = model.a + model.b * k;
    const double rho = spectral_radius(closed);
    std::printf("  [schur] Np=%2d spectral radius of A + B K = %.6f\n", np, rho);
    RecordProperty("rho_Np" + std::to_string(np), std::to_string(rho));
    EXPECT_LT(rho, 1.0) << "Np=" << np;
  }
}

}  // namespace
}  // namespace afmpc
