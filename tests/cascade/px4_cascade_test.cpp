#include "afmpc/cascade/px4_cascade.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "afmpc/model/input_bounds.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

using namespace state_index;

constexpr double kTs = 0.004;       // 250 Hz, the flight suite's rate
constexpr double kInertia = 0.029;  // J_xx of the paper [kg m^2]
constexpr double kAuthority = 3.0;  // roll authority [N m], of an iris-like vehicle
const Input kAuthorities(kAuthority, kAuthority, 0.3);

/// The roll channel of the linearised model, J phi'' = u, under a zero-order hold (exact):
/// phi+ = phi + ts p + ts^2/(2J) u,  p+ = p + ts/J u.
void advance_roll(State& x, double u) {
  x(kPhi) += kTs * x(kP) + kTs * kTs / (2.0 * kInertia) * u;
  x(kP) += kTs / kInertia * u;
}

Px4CascadeConfig linear_config() {
  Px4CascadeConfig c;
  c.integrator_attenuation_rate_rad_s = std::numeric_limits<double>::infinity();  // exactly linear
  return c;
}

/// Runs the controller on the roll channel from rest towards roll `step`, for n samples.
/// `achieved` maps the command to the torque applied; with `feedback` it is reported back.
struct RollRun {
  std::vector<double> phi, rate_setpoint, integral, command, applied;  // roll, per sample
};
template <class Achieved>
RollRun run_roll(Px4CascadeController& c, double step, int n, Achieved achieved, bool feedback) {
  State x = State::Zero();
  const Output r(step, 0.0, 0.0);
  const ReferencePreview preview(std::span<const Output>(&r, 1));
  RollRun run;
  for (int k = 0; k < n; ++k) {
    run.phi.push_back(x(kPhi));
    const Command cmd = c.step(x, preview);
    run.rate_setpoint.push_back(c.rate_setpoint()(0));
    run.integral.push_back(c.rate_loop().integral()(0));
    const Input applied = achieved(cmd.torque);
    run.command.push_back(cmd.torque(0));
    run.applied.push_back(applied(0));
    if (feedback) c.observe_applied(applied);
    advance_roll(x, applied(0));
  }
  return run;
}

const auto kIdeal = [](const Input& u) { return u; };

/// The same linear cascade as a state-space model s+ = M s + N r on s = [phi, p, I, f, p_prev],
/// written from the equations of the headers (rate P on e = K_att (r - phi) - p, D on the
/// low-passed (p - p_prev)/ts, forward-Euler I), with 2 sin(e/2) replaced by e.
struct CascadeModel {
  Eigen::Matrix<double, 5, 5> m;
  Eigen::Matrix<double, 5, 1> n;
};
CascadeModel linear_cascade_model(const Px4CascadeConfig& c, double alpha) {
  const double ka = c.roll_p, kp = c.roll_rate.p, ki = c.roll_rate.i, kd = c.roll_rate.d;
  using Row = Eigen::Matrix<double, 1, 5>;
  const Row e_row(-ka, -1.0, 0.0, 0.0, 0.0);  // e = ka (r - phi) - p  (+ ka r)
  const Row f_next = Row(0.0, alpha / kTs, 0.0, 1.0 - alpha, -alpha / kTs);
  const Row tau = kp * e_row + Row(0.0, 0.0, 1.0, 0.0, 0.0) - kd * f_next;  // (+ kp ka r)
  const Row u = kAuthority * tau;
  CascadeModel model;
  model.m.setZero();
  model.m.row(0) = Row(1.0, kTs, 0.0, 0.0, 0.0) + kTs * kTs / (2.0 * kInertia) * u;
  model.m.row(1) = Row(0.0, 1.0, 0.0, 0.0, 0.0) + kTs / kInertia * u;
  model.m.row(2) = Row(0.0, 0.0, 1.0, 0.0, 0.0) + ki * kTs * e_row;
  model.m.row(3) = f_next;
  model.m(4, 1) = 1.0;
  const double u_r = kAuthority * kp * ka;
  model.n << kTs * kTs / (2.0 * kInertia) * u_r, kTs / kInertia * u_r, ki * kTs * ka, 0.0, 0.0;
  return model;
}

TEST(Px4Cascade, SmallRollStepFollowsTheLinearCascadeStateSpaceModel) {
  const Px4CascadeConfig config = linear_config();
  for (double step : {0.01, 0.001}) {
    Px4CascadeController c(config, QuadrotorParams::paper(), kTs, kAuthorities);
    const int n = 1500;  // 6 s
    const RollRun run = run_roll(c, step, n, kIdeal, false);

    const CascadeModel model = linear_cascade_model(config, c.rate_loop().filter_alpha());
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(model.m).eigenvalues();
    for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(std::abs(poles(i)), 1.0) << poles(i);
    // The model's fixed point is phi = r, p = 0: the integrator removes the steady-state error.
    const Eigen::Matrix<double, 5, 1> fixed =
        (Eigen::Matrix<double, 5, 5>::Identity() - model.m).lu().solve(model.n * step);
    EXPECT_NEAR(fixed(0), step, 1e-12 * step);
    EXPECT_NEAR(fixed(1), 0.0, 1e-12 * step);

    Eigen::Matrix<double, 5, 1> s = Eigen::Matrix<double, 5, 1>::Zero();
    double largest_gap = 0.0;
    for (int k = 0; k < n; ++k) {
      largest_gap = std::max(largest_gap, std::abs(run.phi[static_cast<std::size_t>(k)] - s(0)));
      s = model.m * s + model.n * step;
    }
    // The controller's error 2 sin(e/2) = e (1 - e^2/24 + ...): relative gap within step^2 / 24.
    EXPECT_LT(largest_gap, step * step * step / 24.0) << step;
    EXPECT_NEAR(run.phi.back(), step, 1e-4 * step) << step;
  }
}

TEST(Px4Cascade, RateSetpointNeverExceedsTheRollRateLimitForALargeStep) {
  const Px4CascadeConfig config;
  Px4CascadeController c(config, QuadrotorParams::paper(), kTs, kAuthorities);
  const RollRun run = run_roll(c, 1.2, 1000, kIdeal, false);
  const double limit = config.roll_rate_max_rad_s;
  EXPECT_DOUBLE_EQ(run.rate_setpoint.front(), limit);  // 6.5 * 2 sin(0.6) = 7.3 > 3.84 rad/s
  for (double w : run.rate_setpoint) EXPECT_LE(std::abs(w), limit);
  EXPECT_NEAR(run.phi.back(), 1.2, 1e-3);
}

/// The actuator saturates at a tenth of the controller's authority (rotors at their limits, which
/// the controller's own clamp does not know).
const auto kWeakActuator = [](const Input& u) -> Input {
  return u.cwiseMax(-0.1 * kAuthorities).cwiseMin(0.1 * kAuthorities);
};

double overshoot(const RollRun& run, double step) {
  return *std::max_element(run.phi.begin(), run.phi.end()) - step;
}

TEST(Px4Cascade, AchievedTorqueFeedbackStopsWindupAndReducesTheOvershoot) {
  // GIVEN a 0.5 rad roll step on a vehicle that delivers only 10 % of the nominal authority
  const Px4CascadeConfig config;
  const double step = 0.5;
  const int n = 2500;  // 10 s
  Px4CascadeController with(config, QuadrotorParams::paper(), kTs, kAuthorities);
  Px4CascadeController without(config, QuadrotorParams::paper(), kTs, kAuthorities);
  // WHEN one controller is told the achieved torque and the other is not
  const RollRun fed = run_roll(with, step, n, kWeakActuator, true);
  const RollRun blind = run_roll(without, step, n, kWeakActuator, false);
  // THEN while the actuator is saturated upwards the fed integrator never grows (the report of
  // sample k-1 freezes the update of sample k)
  std::size_t saturated_samples = 0;
  for (std::size_t k = 1; k < fed.integral.size(); ++k) {
    if (fed.command[k - 1] > fed.applied[k - 1] + 1e-9) {
      ++saturated_samples;
      EXPECT_LE(fed.integral[k], fed.integral[k - 1]) << k;
    }
  }
  EXPECT_GT(saturated_samples, 20u);  // about 0.16 s of the run
  // AND it stays far below the blind one, which winds up (both within MC_RR_INT_LIM)
  const auto largest = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  EXPECT_LT(largest(fed.integral), 0.25 * largest(blind.integral));
  EXPECT_LE(largest(blind.integral), config.roll_rate.integrator_limit);
  // AND the overshoot after the saturation ends is smaller with the feedback (measured: 0.015
  // against 0.063 rad)
  EXPECT_LT(overshoot(fed, step), 0.5 * overshoot(blind, step));
  EXPECT_NEAR(fed.phi.back(), step, 1e-3);
}

}  // namespace
}  // namespace afmpc
