#include "afmpc/pid/pid_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/sim/closed_loop.hpp"
#include "afmpc/sim/plant.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

using namespace state_index;

/// Exact ZOH discretisation of J a'' = u via the matrix exponential of [[0 1 0],[0 0 1/J],[0 0 0]] ts
/// (independent of the closed form used in the design).
struct Discrete {
  Eigen::Matrix2d a;
  Eigen::Vector2d b;
};
Discrete zoh_double_integrator(double inertia, double ts) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m(0, 1) = 1.0;
  m(1, 2) = 1.0 / inertia;
  const Eigen::Matrix3d e = (m * ts).exp();
  return {e.topLeftCorner<2, 2>(), e.topRightCorner<2, 1>()};
}

/// Closed-loop matrix on [a, w, I] for u = kp e + ki I - kd w, e = -a (r = 0), I+ = I + ts e.
Eigen::Matrix3d closed_loop_matrix(const Discrete& plant, const PidGains& g, double ts) {
  const Eigen::RowVector3d k(-g.kp, -g.kd, g.ki);  // u = k [a, w, I]
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  m.topLeftCorner<2, 2>() = plant.a;
  m.topRows<2>() += plant.b * k;
  m(2, 0) = -ts;
  m(2, 2) = 1.0;
  return m;
}

/// Coefficients (c2, c1, c0) of det(zI - M) = z^3 + c2 z^2 + c1 z + c0.
Eigen::Vector3d characteristic_polynomial(const Eigen::Matrix3d& m) {
  const double minors = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) + m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0) +
                        m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  return {-m.trace(), minors, -m.determinant()};
}

TEST(PidDesign, ClosedLoopCharacteristicPolynomialIsTheRequestedTriplePole) {
  for (double pole : {0.0, 0.3, 0.6, 0.9}) {
    for (double inertia : {0.029, 0.055, 1.0}) {
      for (double ts : {0.01, 0.2}) {
        const PidGains g = design_pid_gains(inertia, ts, pole);
        const Eigen::Matrix3d m = closed_loop_matrix(zoh_double_integrator(inertia, ts), g, ts);
        const Eigen::Vector3d c = characteristic_polynomial(m);
        EXPECT_NEAR(c(0), -3.0 * pole, 1e-10) << pole << " " << inertia << " " << ts;
        EXPECT_NEAR(c(1), 3.0 * pole * pole, 1e-10) << pole << " " << inertia << " " << ts;
        EXPECT_NEAR(c(2), -pole * pole * pole, 1e-10) << pole << " " << inertia << " " << ts;
        // A triple eigenvalue moves by ~(1e-16)^(1/3) = 5e-6 under rounding: check to 1e-4.
        const Eigen::Vector3cd eig = m.eigenvalues();
        for (int i = 0; i < 3; ++i)
          EXPECT_LT(std::abs(eig(i) - pole), 1e-4) << pole << " " << inertia << " " << ts;
      }
    }
  }
}

TEST(PidDesign, PaperGainsMatchTheHandComputedValues) {
  // p = 0.6: alpha = 0.224, beta = 0.976, gamma = 0.032 (docs/pid-design.md).
  const PidController pid(QuadrotorParams::paper(), 0.2, PidConfig{});
  for (int axis = 0; axis < 2; ++axis) {  // J = 0.029
    EXPECT_NEAR(pid.gains(axis).kp, 0.224 * 2 * 0.029 / 0.04, 1e-12);
    EXPECT_NEAR(pid.gains(axis).kd, 0.976 * 0.029 / 0.2, 1e-12);
    EXPECT_NEAR(pid.gains(axis).ki, 0.032 * 2 * 0.029 / 0.008, 1e-12);
  }
  EXPECT_NEAR(pid.gains(2).kp, 0.616, 1e-12);  // J = 0.055
  EXPECT_NEAR(pid.gains(2).kd, 0.2684, 1e-12);
  EXPECT_NEAR(pid.gains(2).ki, 0.44, 1e-12);
}

TEST(PidController, ImplementedLawProducesTheDesignedClosedLoopOnTheDiscretePlant) {
  // GIVEN the actual controller driving the exact discrete double integrator of each axis
  // THEN the angle sequence obeys a_{k+3} - 3p a_{k+2} + 3p^2 a_{k+1} - p^3 a_k = 0,
  // i.e. the implemented loop (integrator convention included) has the triple pole p.
  const QuadrotorParams params = QuadrotorParams::paper();
  const double ts = 0.2, p = 0.6;
  PidController pid(params, ts, PidConfig{p, true});
  const double inertia[3] = {params.inertia_xx, params.inertia_yy, params.inertia_zz};
  std::vector<Output> preview(1, Output(0.01, -0.02, 0.015));  // small: no saturation
  const ReferencePreview r(preview);
  std::array<Discrete, 3> plant;
  for (int i = 0; i < 3; ++i) plant[static_cast<std::size_t>(i)] = zoh_double_integrator(inertia[i], ts);
  std::array<Eigen::Vector2d, 3> s{Eigen::Vector2d(0.0, 0.01), Eigen::Vector2d(0.005, 0.0),
                                   Eigen::Vector2d(0.0, 0.0)};
  std::vector<Output> errors;
  for (int k = 0; k < 30; ++k) {
    State x;
    x << s[0](0), s[0](1), s[1](0), s[1](1), s[2](0), s[2](1);
    const Command c = pid.step(x, r);
    ASSERT_FALSE(has_flag(c.diagnostics.flags, StepFlag::command_saturated));
    errors.push_back(preview[0] - output_of(x));
    for (std::size_t i = 0; i < 3; ++i) s[i] = plant[i].a * s[i] + plant[i].b * c.torque(static_cast<int>(i));
  }
  for (std::size_t k = 0; k + 3 < errors.size(); ++k) {
    const Output residual =
        errors[k + 3] - 3 * p * errors[k + 2] + 3 * p * p * errors[k + 1] - p * p * p * errors[k];
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12) << "k " << k;
  }
}

ClosedLoopSetup step_setup(int axis, double amplitude, double duration_s = 12.0) {
  ClosedLoopSetup setup;
  setup.sample_time_s = 0.2;
  setup.duration_s = duration_s;
  SignalTerm step;
  step.kind = SignalTerm::Kind::step;
  step.value = amplitude;
  step.time_s = 0.0;
  setup.reference.channels[static_cast<std::size_t>(axis)].terms = {step};
  return setup;
}

TEST(PidController, NonlinearLoopSettlesAPointTwoRadianStepOnEachAxis) {
  const char* names[3] = {"roll", "pitch", "yaw"};
  for (int axis = 0; axis < 3; ++axis) {
    PidController pid(QuadrotorParams::paper(), 0.2, PidConfig{});
    const Trajectory traj = run_closed_loop(step_setup(axis, 0.2), pid);
    const SettlingTime settle = settling_time(traj, SettlingOptions{axis, 0.05});
    const Output final_error = traj.samples.back().reference - output_of(traj.samples.back().x);
    double overshoot = 0.0;
    for (const TrajectorySample& s : traj.samples)
      overshoot = std::max(overshoot, output_of(s.x)(axis) - 0.2);
    std::printf(
        "PID %s: 0.2 rad step settles (0.05 rad band) at %.1f s; overshoot %.4f rad; |e(12 s)| = %.2e\n",
        names[axis], settle.time_s, overshoot, std::abs(final_error(axis)));
    ASSERT_TRUE(settle.settled) << names[axis];
    EXPECT_LE(settle.time_s, 3.0) << names[axis];
    EXPECT_LT(final_error.norm(), 1e-4) << names[axis];
    for (const TrajectorySample& s : traj.samples) {
      EXPECT_FALSE(has_flag(s.diagnostics.flags, StepFlag::command_saturated))
          << "a 0.2 rad step stays linear";
    }
  }
}

TEST(PidController, SingleAxisNonlinearRunMatchesTheDiscreteLinearLoopAtTheSamples) {
  // With one axis moving every coupling term is zero, so the sampled nonlinear loop must equal the
  // discrete design model exactly (up to RK4 rounding): this checks plant, runner timing and law.
  const QuadrotorParams params = QuadrotorParams::paper();
  for (int axis = 0; axis < 3; ++axis) {
    PidController pid(params, 0.2, PidConfig{});
    const Trajectory traj = run_closed_loop(step_setup(axis, 0.2, 6.0), pid);
    const double inertia[3] = {params.inertia_xx, params.inertia_yy, params.inertia_zz};
    const Discrete plant = zoh_double_integrator(inertia[axis], 0.2);
    const Eigen::Matrix3d m = closed_loop_matrix(plant, pid.gains(axis), 0.2);
    // Regulation form in the error coordinates [a - r, w, I].
    Eigen::Vector3d z(-0.2, 0.0, 0.0);
    const int angle[3] = {kPhi, kTheta, kPsi};
    for (const TrajectorySample& s : traj.samples) {
      EXPECT_NEAR(s.x(angle[axis]) - 0.2, z(0), 1e-9) << "t " << s.t_s;
      EXPECT_NEAR(s.x(angle[axis] + 1), z(1), 1e-9) << "t " << s.t_s;
      z = m * z;
    }
  }
}

TEST(PidController, AntiWindupFreezesTheIntegratorWhileSaturatedTowardsTheError) {
  const QuadrotorParams params = QuadrotorParams::paper();
  std::vector<Output> preview(1, Output(10.0, -10.0, 10.0));
  const ReferencePreview r(preview);
  PidController with(params, 0.2, PidConfig{0.6, true});
  PidController without(params, 0.2, PidConfig{0.6, false});
  const InputBounds bounds = input_bounds(params);
  for (int k = 0; k < 20; ++k) {
    const Command c = with.step(State::Zero(), r);
    (void)without.step(State::Zero(), r);
    EXPECT_EQ(c.torque, Input(bounds.upper(0), -bounds.upper(1), bounds.upper(2)));
    EXPECT_TRUE(has_flag(c.diagnostics.flags, StepFlag::command_saturated));
  }
  EXPECT_EQ(with.integrator(), Output::Zero());
  EXPECT_NEAR(without.integrator()(0), 20 * 0.2 * 10.0, 1e-12);
  EXPECT_NEAR(without.integrator()(1), -20 * 0.2 * 10.0, 1e-12);

  // Saturated AGAINST the error (large rate, small error): the integrator keeps integrating.
  PidController braking(params, 0.2, PidConfig{0.6, true});
  State fast = State::Zero();
  fast(kP) = 50.0;  // -kd w << -upper while e = 10 > 0
  (void)braking.step(fast, r);
  EXPECT_NEAR(braking.integrator()(0), 0.2 * 10.0, 1e-12);
}

/// Runs the PID by hand against the plant, recording the largest |I| on every axis.
struct WindupRun {
  Output max_integrator = Output::Zero();
  Output max_overshoot = Output::Zero();
  Trajectory trajectory;
};
WindupRun big_step_run(bool anti_windup, const Output& target) {
  const QuadrotorParams params = QuadrotorParams::paper();
  PidController pid(params, 0.2, PidConfig{0.6, anti_windup});
  const Plant plant(params);
  std::vector<Output> preview(1, target);
  const ReferencePreview r(preview);
  WindupRun run;
  run.trajectory.sample_time_s = 0.2;
  State x = State::Zero();
  for (int k = 0; k <= 200; ++k) {  // 40 s
    const Command c = pid.step(x, r);
    TrajectorySample s;
    s.t_s = 0.2 * k;
    s.x = x;
    s.reference = preview[0];
    run.trajectory.samples.push_back(s);
    run.max_integrator = run.max_integrator.cwiseMax(pid.integrator().cwiseAbs());
    run.max_overshoot = run.max_overshoot.cwiseMax(output_of(x) - preview[0]);
    x = plant.advance(x, c.torque, s.t_s, 0.2);
  }
  return run;
}

TEST(PidController, BigYawStepSaturatesButTheIntegratorStaysBoundedAndTheLoopSettles) {
  // GIVEN a 2 rad yaw step: the first command kp * 2 = 1.23 N m is ~9x the yaw bound 0.131 N m
  // THEN with anti-windup the integrator holds no more than the linear phase needs and the loop
  // settles; without it the integrator winds up by orders of magnitude and the loop oscillates.
  const Output target(0.0, 0.0, 2.0);
  const WindupRun with = big_step_run(true, target);
  const WindupRun without = big_step_run(false, target);
  std::printf("2 rad yaw step: max |I| %.3f with anti-windup, %.3f without; overshoot %.3f vs %.3f rad\n",
              with.max_integrator(2), without.max_integrator(2), with.max_overshoot(2),
              without.max_overshoot(2));
  const SettlingTime settle = settling_time(with.trajectory, SettlingOptions{2, 0.05});
  EXPECT_TRUE(settle.settled);
  EXPECT_LT(with.max_integrator(2), 0.5);  // = 2 * 0.245 margin over the measured value
  EXPECT_GT(without.max_integrator(2), 100.0 * with.max_integrator(2));
  EXPECT_LT(with.max_overshoot(2), 0.5);
  EXPECT_FALSE(settling_time(without.trajectory, SettlingOptions{2, 0.05}).settled);
}

TEST(PidController, SimultaneousHalfRadianStepsOfExperimentOneSettle) {
  // docs/experiments.md E1: step to [0.5, 0.5, 0.5] rad, 12 s (the yaw channel saturates at first).
  const WindupRun with = big_step_run(true, Output::Constant(0.5));
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_TRUE(settling_time(with.trajectory, SettlingOptions{axis, 0.05}).settled) << "axis " << axis;
  }
}

TEST(PidController, NonFiniteMeasurementHoldsTheLastCommandAndFreezesTheIntegrator) {
  PidController pid(QuadrotorParams::paper(), 0.2, PidConfig{});
  std::vector<Output> preview(1, Output(0.1, 0.05, -0.1));
  const ReferencePreview r(preview);
  const Command first = pid.step(State::Zero(), r);
  const Output integrator = pid.integrator();
  State bad = State::Zero();
  bad(kQ) = std::numeric_limits<double>::quiet_NaN();
  const Command held = pid.step(bad, r);
  EXPECT_EQ(held.torque, first.torque);
  EXPECT_TRUE(has_flag(held.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_EQ(pid.integrator(), integrator);

  std::vector<Output> bad_preview(1, Output(std::numeric_limits<double>::infinity(), 0.0, 0.0));
  const Command held2 = pid.step(State::Zero(), ReferencePreview(bad_preview));
  EXPECT_EQ(held2.torque, first.torque);
  EXPECT_TRUE(has_flag(held2.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_TRUE(has_flag(pid.step(State::Zero(), ReferencePreview()).diagnostics.flags,
                       StepFlag::non_finite_measurement));

  // Before any valid step the fallback is zero torque.
  PidController fresh(QuadrotorParams::paper(), 0.2, PidConfig{});
  EXPECT_EQ(fresh.step(bad, r).torque, Input::Zero());
}

TEST(PidController, DiagnosticsSayNoQpAndResetRestoresTheInitialState) {
  PidController pid(QuadrotorParams::paper(), 0.2, PidConfig{});
  EXPECT_EQ(pid.name(), "pid");
  EXPECT_EQ(pid.preview_length(), 1);
  std::vector<Output> preview(1, Output(0.1, 0.0, 0.0));
  const ReferencePreview r(preview);
  const Command c = pid.step(State::Zero(), r);
  EXPECT_EQ(c.diagnostics.solve_status, SolveStatus::not_run);
  EXPECT_EQ(c.diagnostics.horizon, 0);
  EXPECT_EQ(c.diagnostics.flags, StepFlag::none);
  EXPECT_FALSE(c.diagnostics.disturbance_estimate_valid);
  EXPECT_NEAR(c.diagnostics.tracking_error, 0.1, 1e-15);
  EXPECT_NEAR(c.torque(0), pid.gains(0).kp * 0.1, 1e-15);  // I_0 = 0 is used in u_0
  EXPECT_NEAR(pid.integrator()(0), 0.2 * 0.1, 1e-15);
  pid.reset();
  EXPECT_EQ(pid.integrator(), Output::Zero());
  State bad = State::Zero();
  bad(0) = NAN;
  EXPECT_EQ(pid.step(bad, r).torque, Input::Zero()) << "reset forgets the last command";
}

TEST(PidController, StepDoesNotAllocate) {
  PidController pid(QuadrotorParams::paper(), 0.2, PidConfig{});
  std::vector<Output> preview(1, Output(0.5, -0.3, 2.0));
  const ReferencePreview r(preview);
  State x = State::Zero();
  State bad = State::Zero();
  bad(2) = NAN;
  const test::AllocationCounter counter;
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    x(1) = 0.01 * k;
    sink += pid.step(k % 7 == 0 ? bad : x, r).torque.sum();
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(PidConfig, ValidateNamesThePoleAndItsRange) {
  EXPECT_NO_THROW(PidConfig{}.validate());
  EXPECT_NO_THROW((PidConfig{0.0, true}.validate()));
  EXPECT_EQ(error_text([] { PidConfig{1.0, true}.validate(); }), "closed_loop_pole: got 1 (allowed: [0, 1))");
  EXPECT_EQ(error_text([] {
              PidConfig{-0.5, true}.validate();
            }),
            "closed_loop_pole: got -0.5 (allowed: [0, 1))");
  EXPECT_EQ(error_text([] {
              PidConfig{NAN, true}.validate();
            }),
            "closed_loop_pole: got nan (allowed: [0, 1))");
}

TEST(PidController, ConstructorRejectsBadSampleTimeParametersAndConfig) {
  EXPECT_EQ(error_text([] { PidController(QuadrotorParams::paper(), 0.0, PidConfig{}); }),
            "sample_time_s: got 0 (allowed: > 0 and finite)");
  EXPECT_EQ(error_text([] {
              PidController(QuadrotorParams::paper(), 0.2, PidConfig{1.5, true});
            }),
            "closed_loop_pole: got 1.5 (allowed: [0, 1))");
  QuadrotorParams bad;
  bad.inertia_zz = -1.0;
  EXPECT_EQ(error_text([&] { PidController(bad, 0.2, PidConfig{}); }),
            "inertia_zz: got -1 (allowed: > 0 and finite)");
}

}  // namespace
}  // namespace afmpc
