// The certificate of a multi-rate MPC with a move weight (docs/stability.md "Multi-rate and move
// weights"): the gains K_x, K_u are the controller's first move, the loop z = [x; u_prev] is the
// controller iterated on the model at ts, and without a move weight at Tp = ts nothing changes.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <vector>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/mpc/unconstrained_feedback.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;  // 250 Hz
constexpr int kNp = 12;

/// The hover MPC at a fixed Np on Tp = m ts, no observer, with a move weight.
MpcConfig hover_config(int step_samples, double move_weight) {
  MpcConfig c;
  c.model = PredictionModel::hover;
  c.horizon.rule = "fixed";
  c.horizon.initial = kNp;
  c.prediction_step_samples = step_samples;
  c.move_weight = Input::Constant(move_weight);
  c.rate_limit_fraction = 2.0;  // the widest rate limit: far from the small moves below
  return c;
}

/// K_x, K_u condensed on the hover model at Tp, as the certificate computes them.
MoveFeedback hover_gains(const MpcConfig& config) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const FuzzyModel on_tp =
      FuzzyModel::hover(params, kTs * config.prediction_step_samples, Discretisation::zoh);
  Condenser condenser(CondenserConfig::from(resolve_weights(config, input_bounds(params))));
  return unconstrained_move_feedback(condenser, on_tp.local_model(0), kNp, config.prediction_step_samples);
}

/// The certificate's problem of `config` on the paper's parameters at ts (plant = nominal).
CertificateProblem hover_problem(const MpcConfig& config) {
  CertificateProblem problem;
  problem.label = "hover";
  problem.nominal = problem.plant = QuadrotorParams::paper();
  problem.sample_time_s = kTs;
  problem.mpc = config;
  return problem;
}

State random_state(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  State x;
  for (int i = 0; i < kStateDim; ++i) x(i) = u(rng);
  return x;
}

const std::vector<Output>& zero_reference() {
  static const std::vector<Output> r(400, Output::Zero());
  return r;
}

// GIVEN the hover MPC with a move weight at Tp = ts and Tp = 5 ts WHEN it steps from random small
// states (its u_prev the previous command) THEN every command is K_x x + K_u u_prev to 1e-9 N m.
TEST(CertificateMultiRate, TheGainsAreTheControllersFirstMove) {
  std::mt19937 rng(7);
  for (const int m : {1, 5}) {
    const MpcConfig config = hover_config(m, 1.0);
    const MoveFeedback k = hover_gains(config);
    EXPECT_GT(k.previous.norm(), 1e-3) << "m = " << m;  // the move weight acts on u_prev
    MpcController controller(QuadrotorParams::paper(), kTs, config);
    Input previous = Input::Zero();
    for (int step = 0; step < 6; ++step) {
      const State x = random_state(rng, 2e-3);
      const Command command = controller.step(x, ReferencePreview(zero_reference()));
      ASSERT_EQ(command.diagnostics.solve_status, SolveStatus::optimal);
      ASSERT_FALSE(has_flag(command.diagnostics.flags, StepFlag::command_saturated));
      const Input expected = k.state * x + k.previous * previous;
      EXPECT_GT(expected.norm(), 1e-4);
      EXPECT_LT((command.torque - expected).cwiseAbs().maxCoeff(), 1e-9) << "m = " << m << ", step " << step;
      previous = command.torque;
    }
  }
}

// GIVEN the certificate's 9-state loop of the hover MPC on Tp = 5 ts WHEN the controller runs on
// the linear model at ts, x+ = A x + B u THEN z_k = [x_k; u_{k-1}] is M^k z_0 (z_0 = [x_0; 0]).
TEST(CertificateMultiRate, TheNineStateLoopIsTheControllerOnTheSampleModel) {
  const MpcConfig config = hover_config(5, 1.0);
  const CertificateProblem problem = hover_problem(config);
  const StabilityCertificate c = certify(problem, CertificateOptions{});
  ASSERT_EQ(c.nominal.vertices.size(), 1u);
  EXPECT_TRUE(c.previous_input_state);
  const Eigen::MatrixXd& loop = c.nominal.vertices[0].closed_loop;
  ASSERT_EQ(loop.rows(), kStateDim + kInputDim);

  const DiscreteAffineModel ts_model =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  MpcController controller(QuadrotorParams::paper(), kTs, config);
  std::mt19937 rng(11);
  State x = random_state(rng, 2e-3);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(kStateDim + kInputDim);
  z.head<kStateDim>() = x;
  for (int step = 1; step <= 8; ++step) {
    const Command command = controller.step(x, ReferencePreview(zero_reference()));
    ASSERT_FALSE(has_flag(command.diagnostics.flags, StepFlag::command_saturated));
    x = ts_model.a * x + ts_model.b * command.torque;
    z = loop * z;
    EXPECT_LT((z.head<kStateDim>() - x).cwiseAbs().maxCoeff(), 1e-12) << "step " << step;
    EXPECT_LT((z.tail<kInputDim>() - command.torque).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
  }
  EXPECT_GT(x.norm(), 1e-5);  // the comparison is not of two zeros
}

// GIVEN no move weight and Tp = ts THEN the certificate is the 6-state one of certify_vertex()
// (bit for bit), and the 9-state loop [A + B K, 0; K, 0] has the same spectral radius.
TEST(CertificateMultiRate, WithoutMoveWeightAtTsTheCertificateIsTheSixStateOne) {
  const MpcConfig config = hover_config(1, 0.0);
  const CertificateProblem problem = hover_problem(config);
  CertificateOptions options;
  options.disturbance_bound = 0.1;
  const StabilityCertificate c = certify(problem, options);
  EXPECT_FALSE(c.previous_input_state);
  ASSERT_EQ(c.nominal.vertices.size(), 1u);
  const VertexCertificate& v = c.nominal.vertices[0];
  ASSERT_EQ(v.closed_loop.rows(), kStateDim);
  EXPECT_TRUE(v.k_previous.isZero(0.0));

  const MoveFeedback k = hover_gains(config);
  EXPECT_TRUE(k.previous.isZero(0.0));  // W_d = 0: F does not depend on u_prev
  const DiscreteAffineModel ts_model =
      FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
  const VertexCertificate six = certify_vertex(ts_model.a, ts_model.b, k.state, options, std::nullopt);
  EXPECT_EQ(v.spectral_radius, six.spectral_radius);
  EXPECT_EQ(v.ultimate_bound, six.ultimate_bound);
  EXPECT_GT(six.ultimate_bound, 0.0);
  EXPECT_TRUE(v.certified);

  const Eigen::MatrixXd nine = certificate_loop_matrix(ts_model.a, ts_model.b, k, true);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(kStateDim + kInputDim, kInputDim);
  e.topRows<kStateDim>() = ts_model.b;
  const VertexCertificate augmented = certify_loop_vertex(nine, e, e, options, std::nullopt);
  EXPECT_NEAR(augmented.spectral_radius, six.spectral_radius, 1e-12);
  EXPECT_TRUE(augmented.certified);
  EXPECT_GE(augmented.ultimate_bound, 0.0);
}

// GIVEN the hover MPC on Tp = 5 ts with a move weight and an observer, and a plant whose torque
// lags the command (T_m = 20 ms) under a constant disturbance WHEN the controller runs on the
// linear lagged plant at ts THEN z_k = [x; tau + d; u_prev; d - d̂] is M^k z_0 for the
// certificate's motor-lag loop (the constant d is cancelled exactly).
TEST(CertificateMultiRate, TheMotorLagLoopIsTheControllerOnTheLaggedPlant) {
  MpcConfig config = hover_config(5, 1.0);
  config.observer = ObserverConfig{};
  config.observer->lambda = Input::Constant(0.9);
  const QuadrotorParams params = QuadrotorParams::paper();
  constexpr double kTm = 0.02;
  CertificateProblem problem = hover_problem(config);
  problem.motor_time_constants_s = {kTm};
  const StabilityCertificate c = certify(problem, CertificateOptions{});
  ASSERT_TRUE(c.has_motor_lag);
  ASSERT_EQ(c.motor_lag.vertices.size(), 1u);
  const Eigen::MatrixXd& loop = c.motor_lag.vertices[0].closed_loop;
  ASSERT_EQ(loop.rows(), kStateDim + 3 * kInputDim);
  EXPECT_LT(c.motor_lag.vertices[0].spectral_radius, 1.0);

  const AffineModel continuous = linearise(params, State::Zero(), Input::Zero());
  const DiscreteAffineModel plant = discretise(continuous, kTs, Discretisation::zoh);
  const ActuatorLagTerms lag = discretise_actuator_lag(continuous, kTs, kTm);
  const Input d(0.02, -0.01, 0.005);
  MpcController controller(params, kTs, config);
  std::mt19937 rng(5);
  State x = random_state(rng, 2e-3);
  Input tau = Input::Zero();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(loop.rows());
  z << x, tau + d, Input::Zero(), d;  // d̂_0 = 0
  Input previous = Input::Zero();
  Input last_estimate = Input::Zero();
  for (int step = 0; step < 10; ++step) {
    const Command command = controller.step(x, ReferencePreview(zero_reference()));
    ASSERT_TRUE(command.diagnostics.disturbance_estimate_valid);
    ASSERT_FALSE(has_flag(command.diagnostics.flags, StepFlag::command_saturated));
    const Input d_hat = command.diagnostics.disturbance_estimate;
    last_estimate = d_hat;
    EXPECT_LT((z.segment<kInputDim>(kStateDim + 2 * kInputDim) - (d - d_hat)).cwiseAbs().maxCoeff(), 1e-9)
        << "step " << step;
    EXPECT_LT((z.segment<kInputDim>(kStateDim + kInputDim) - previous).cwiseAbs().maxCoeff(), 1e-9)
        << "step " << step;
    controller.observe_applied(command.torque);
    previous = command.diagnostics.optimiser_command;
    const Input u = command.torque;
    x = plant.a * x + lag.b_torque * tau + (plant.b - lag.b_torque) * u + plant.b * d;
    tau = lag.pole.asDiagonal() * tau + (Input::Ones() - lag.pole).asDiagonal() * u;
    z = loop * z;
    EXPECT_LT((z.head<kStateDim>() - x).cwiseAbs().maxCoeff(), 1e-12) << "step " << step;
    EXPECT_LT((z.segment<kInputDim>(kStateDim) - (tau + d)).cwiseAbs().maxCoeff(), 1e-9) << "step " << step;
  }
  EXPECT_GT(last_estimate.norm(), 1e-3);  // the observer did move: e is not compared at d - 0 only
}

TEST(CertificateMultiRate, MismatchedLoopShapesAreRefused) {
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(9, 9) * 0.5;
  EXPECT_THROW((void)certify_loop_vertex(m, Eigen::MatrixXd::Zero(6, 3), Eigen::MatrixXd::Zero(6, 3),
                                         CertificateOptions{}, std::nullopt),
               std::invalid_argument);
  EXPECT_THROW((void)certify_loop_vertex(m, Eigen::MatrixXd::Zero(9, 3), Eigen::MatrixXd::Zero(6, 6),
                                         CertificateOptions{}, std::nullopt),
               std::invalid_argument);
  // E and the literal E may differ in width: [B; 0] is 9 x 3, [B K_x; K_x] 9 x 6.
  EXPECT_NO_THROW((void)certify_loop_vertex(m, Eigen::MatrixXd::Zero(9, 3), Eigen::MatrixXd::Zero(9, 6),
                                            CertificateOptions{}, std::nullopt));
}

}  // namespace
}  // namespace afmpc
