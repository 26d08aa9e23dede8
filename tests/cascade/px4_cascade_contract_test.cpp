#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

using namespace state_index;
constexpr double kTs = 0.004;
const Input kAuthority(3.0, 3.0, 0.3);

Command step_towards(Px4CascadeController& c, const State& x, const Output& r) {
  return c.step(x, ReferencePreview(std::span<const Output>(&r, 1)));
}

State sample_state(int k) {
  State x;
  x << 0.3 * std::sin(0.01 * k), std::cos(0.02 * k), -0.2, 0.1 * k / 100.0, 0.5, -0.3;
  return x;
}

TEST(Px4CascadeContract, OwnClampFreezesTheIntegratorInTheDirectionOfSaturation) {
  Px4CascadeConfig config;
  config.roll_rate.p = 1.0;  // 1 * 3.84 rad/s > 1: the first command saturates
  for (double sign : {1.0, -1.0}) {
    Px4CascadeController c(config, QuadrotorParams::paper(), kTs, kAuthority);
    const Command cmd = step_towards(c, State::Zero(), Output(sign, 0, 0));
    EXPECT_TRUE(has_flag(cmd.diagnostics.flags, StepFlag::command_saturated));
    EXPECT_EQ(cmd.torque(0), sign * kAuthority(0));
    EXPECT_EQ(c.rate_loop().integral()(0), 0.0) << sign;
  }
  // Unsaturated: forward Euler with PX4's attenuation, I = (1 - (e/e_att)^2) i e ts.
  Px4CascadeController c(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  (void)step_towards(c, State::Zero(), Output(1.0, 0, 0));
  const double e = 220.0 * kDegToRad, e_att = 400.0 * kDegToRad;
  EXPECT_NEAR(c.rate_loop().integral()(0), (1.0 - (e / e_att) * (e / e_att)) * 0.2 * e * kTs, 1e-16);
}

TEST(Px4CascadeContract, TorqueIsTheAuthorityTimesTheNormalisedRateLoopOutput) {
  Px4CascadeController one(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  Px4CascadeController two(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, 2.0 * kAuthority);
  const State x = sample_state(3);
  const Output r(0.1, 0.05, 0.45);
  const Command a = step_towards(one, x, r), b = step_towards(two, x, r);
  EXPECT_FALSE(has_flag(a.diagnostics.flags, StepFlag::command_saturated));
  EXPECT_EQ(b.torque, 2.0 * a.torque);  // a power of two: exact
  // First sample: no D (no previous rate), no I yet: tau_n = P e (FF = 0).
  const Eigen::Vector3d e = one.rate_setpoint() - Eigen::Vector3d(x(kP), x(kQ), x(kR));
  const Eigen::Vector3d p(0.15, 0.15, 0.2);
  EXPECT_LT((a.torque - kAuthority.cwiseProduct(p.cwiseProduct(e))).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Px4CascadeContract, DTermIsTheFirstOrderLowPassOfTheMeasuredAcceleration) {
  const Px4CascadeConfig config;
  RatePid pid(config, kTs);
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 20.0 * kTs);
  EXPECT_DOUBLE_EQ(pid.filter_alpha(), alpha);
  (void)pid.torque(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_EQ(pid.filtered_acceleration(), Eigen::Vector3d::Zero());
  // A unit step of the measured roll rate: one sample of acceleration 1/ts, then 0.
  for (int k = 1; k <= 20; ++k) {
    const Eigen::Vector3d tau = pid.torque(Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d::Zero());
    const double expected = std::pow(1.0 - alpha, k - 1) * alpha / kTs;
    EXPECT_NEAR(pid.filtered_acceleration()(0), expected, 1e-12 * expected) << k;
    // D acts on the measurement: tau = P (0 - 1) - D f.
    EXPECT_NEAR(tau(0), -0.15 - 0.003 * expected, 1e-12) << k;
  }
}

TEST(Px4CascadeContract, YawRateFeedForwardReadsTheNextReferenceSample) {
  Px4CascadeConfig config;
  config.yaw_rate_feedforward = true;
  Px4CascadeController c(config, QuadrotorParams::paper(), kTs, kAuthority);
  EXPECT_EQ(c.preview_length(), 2);
  const Output r[2] = {Output(0, 0, 0), Output(0, 0, 0.002)};  // 0.5 rad/s
  (void)c.step(State::Zero(), ReferencePreview(std::span<const Output>(r, 2)));
  EXPECT_NEAR(c.rate_setpoint()(2), 0.5, 1e-12);
  EXPECT_EQ(Px4CascadeController(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs).preview_length(), 1);
}

TEST(Px4CascadeContract, NonFiniteMeasurementGivesZeroTorqueThenAFreshStart) {
  Px4CascadeController c(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  Px4CascadeController fresh(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  const Output r(0.2, 0.1, -0.1);
  for (int k = 0; k < 50; ++k) (void)step_towards(c, sample_state(k), r);
  State bad = sample_state(50);
  bad(kQ) = std::numeric_limits<double>::quiet_NaN();
  const Command fault = step_towards(c, bad, r);
  EXPECT_TRUE(has_flag(fault.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_EQ(fault.torque, Input::Zero());
  const Command nan_reference = step_towards(c, sample_state(51), Output(0, std::nan(""), 0));
  EXPECT_TRUE(has_flag(nan_reference.diagnostics.flags, StepFlag::non_finite_measurement));
  // Recovery: the controller starts afresh, exactly as a new one.
  const Command back = step_towards(c, sample_state(52), r);
  EXPECT_TRUE(has_flag(back.diagnostics.flags, StepFlag::recovered));
  EXPECT_EQ(back.torque, step_towards(fresh, sample_state(52), r).torque);
}

TEST(Px4CascadeContract, ResetRestoresTheBehaviourAfterConstruction) {
  Px4CascadeController c(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  const Output r(0.5, -0.3, 1.0);
  std::vector<Input> first;
  for (int k = 0; k < 200; ++k) {
    first.push_back(step_towards(c, sample_state(k), r).torque);
    c.observe_applied(0.5 * first.back());  // saturation reports, reset must clear them too
  }
  c.reset();
  EXPECT_EQ(c.rate_loop().integral(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 200; ++k) {
    EXPECT_EQ(step_towards(c, sample_state(k), r).torque, first[static_cast<std::size_t>(k)]) << k;
    c.observe_applied(0.5 * first[static_cast<std::size_t>(k)]);
  }
}

TEST(Px4CascadeContract, StepAndObserveAppliedAllocateNothing) {
  Px4CascadeController c(Px4CascadeConfig{}, QuadrotorParams::paper(), kTs, kAuthority);
  const Output r(0.5, -0.3, 1.0);
  State bad = State::Zero();
  bad(kPhi) = std::numeric_limits<double>::infinity();
  double sink = 0.0;
  const test::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    const Command cmd = step_towards(c, k % 97 == 0 ? bad : sample_state(k), r);
    c.observe_applied(0.3 * cmd.torque);
    sink += cmd.torque.sum();
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Px4CascadeContract, RefusesBadSettingsNamingTheField) {
  const auto field_of = [](auto build) -> std::string {
    try {
      build();
    } catch (const ParameterError& e) {
      return e.field();
    }
    return "accepted";
  };
  const QuadrotorParams params = QuadrotorParams::paper();
  const auto with = [&](auto edit) {
    Px4CascadeConfig c;
    edit(c);
    return [c, params] { Px4CascadeController(c, params, kTs, kAuthority); };
  };
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.roll_rate.p = -0.1; })), "roll_rate.p");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.yaw_rate.k = 0.0; })), "yaw_rate.k");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.pitch_rate.integrator_limit = std::nan(""); })),
            "pitch_rate.integrator_limit");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.yaw_weight = 1.5; })), "yaw_weight");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.roll_p = 2e6; })), "roll_p");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.yaw_rate_max_rad_s = 0.0; })), "yaw_rate_max_rad_s");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) { c.d_term_cutoff_hz = 0.0; })), "d_term_cutoff_hz");
  EXPECT_EQ(field_of(with([](Px4CascadeConfig& c) {
              c.d_term_cutoff_hz = std::numeric_limits<double>::infinity();  // unfiltered: allowed
            })),
            "accepted");
  EXPECT_EQ(field_of([&] { Px4CascadeController(Px4CascadeConfig{}, params, 0.0, kAuthority); }),
            "sample_time_s");
  EXPECT_EQ(field_of([&] { Px4CascadeController(Px4CascadeConfig{}, params, kTs, Input(1, -1, 1)); }),
            "torque_authority_nm[1]");
  QuadrotorParams bad = params;
  bad.inertia_xx = -1.0;
  EXPECT_EQ(field_of([&] { Px4CascadeController(Px4CascadeConfig{}, bad, kTs); }), "inertia_xx");
}

}  // namespace
}  // namespace afmpc
