#include "afmpc/control/flight_stack_interface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/pid/pid_controller.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

using namespace state_index;
constexpr double kPi = std::numbers::pi;

/// Records what the adapter hands over; returns a settable torque.
class Recorder final : public Controller {
 public:
  explicit Recorder(int preview_length) : preview_length_(preview_length) {}
  Command step(const State& x, const ReferencePreview& reference) noexcept override {
    state = x;
    preview_size = reference.size();
    preview_constant = true;
    for (std::size_t j = 0; j < reference.size(); ++j) {
      preview_constant = preview_constant && (reference.at(j).array() == reference.at(0).array()).all();
    }
    current = reference.at(0);
    Command c;
    c.torque = torque;
    return c;
  }
  void observe_applied(const Input& achieved) noexcept override { observed = achieved; }
  void reset() noexcept override { ++resets; }
  [[nodiscard]] std::string_view name() const noexcept override { return "recorder"; }
  [[nodiscard]] int preview_length() const noexcept override { return preview_length_; }

  State state = State::Zero();
  Output current = Output::Zero();
  std::size_t preview_size = 0;
  bool preview_constant = false;
  Input torque = Input::Zero();
  Input observed = Input::Zero();
  int resets = 0;

 private:
  int preview_length_;
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// A random Euler state away from the singularity (|theta| <= 1.2) with |psi| < 3.
State random_state(std::mt19937_64& rng) {
  State x;
  x << uniform(rng, -1.2, 1.2), uniform(rng, -2, 2), uniform(rng, -1.2, 1.2), uniform(rng, -2, 2),
      uniform(rng, -3, 3), uniform(rng, -2, 2);
  return x;
}

AttitudeMeasurement measurement_of(const State& x) {
  return {quaternion_from_euler(output_of(x)), Eigen::Vector3d(x(kP), x(kQ), x(kR))};
}

TEST(FlightStackAdapter, HandsTheControllerTheEulerStateOfTheQuaternionAndAConstantPreview) {
  Recorder recorder(7);
  FlightStackAdapter adapter(recorder, Input::Ones());
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    adapter.reset();  // each trial its own first sample (no yaw unwrapping across trials)
    const State x = random_state(rng);
    const Output r(uniform(rng, -1, 1), uniform(rng, -1, 1), x(kPsi) + uniform(rng, -3, 3));
    const ActuatorSetpoint out =
        adapter.step(measurement_of(x), AttitudeSetpoint::from_quaternion(quaternion_from_euler(r)));
    EXPECT_LT((recorder.state - x).cwiseAbs().maxCoeff(), 1e-14) << trial;
    EXPECT_LT((recorder.current - r).cwiseAbs().maxCoeff(), 1e-14) << trial;
    EXPECT_EQ(recorder.preview_size, 7u);
    EXPECT_TRUE(recorder.preview_constant);
    EXPECT_FALSE(out.events.any());
  }
}

/// Runs the same random sequence through a controller directly and through a twin behind the
/// adapter; returns the largest torque difference [N m].
double largest_gap_through_adapter(Controller& direct, Controller& twin, const Input& authority,
                                   bool euler_form) {
  FlightStackAdapter adapter(twin, authority);
  std::mt19937_64 rng(42);
  const Output r(0.3, -0.2, 0.5);
  std::vector<Output> preview(static_cast<std::size_t>(direct.preview_length()), r);
  const ReferencePreview view{std::span<const Output>(preview)};
  const AttitudeSetpoint setpoint = euler_form ? AttitudeSetpoint::from_euler(r)
                                               : AttitudeSetpoint::from_quaternion(quaternion_from_euler(r));
  State x = State::Zero();
  double gap = 0.0;
  for (int k = 0; k < 200; ++k) {
    // A slowly moving state (small increments, so the yaw stays within pi of the reference).
    x += 0.02 * (random_state(rng) - x);
    const Command a = direct.step(x, view);
    const ActuatorSetpoint b = adapter.step(measurement_of(x), setpoint);
    gap = std::max(gap, (a.torque - b.torque_nm).cwiseAbs().maxCoeff());
    EXPECT_EQ(a.diagnostics.flags, b.diagnostics.flags) << k;
  }
  return gap;
}

TEST(FlightStackAdapter, GivesTheControllersOwnCommandForTheSameEulerState) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const Input box = input_bounds(params).upper;
  for (bool euler_form : {false, true}) {
    PidController pid_a(params, 0.2), pid_b(params, 0.2);
    // The only difference is the Euler round trip of x (<= 1e-15 rad) times the gains: to 1e-12 N m
    // (measured: <= 7e-16 N m for all three, not bitwise).
    EXPECT_LT(largest_gap_through_adapter(pid_a, pid_b, box, euler_form), 1e-12);
    Px4CascadeController px4_a(Px4CascadeConfig{}, params, 0.004), px4_b(Px4CascadeConfig{}, params, 0.004);
    EXPECT_LT(largest_gap_through_adapter(px4_a, px4_b, box, euler_form), 1e-12);
    MpcController mpc_a(params, 0.2, mpc_preset("do-afmpc"), "do-afmpc");
    MpcController mpc_b(params, 0.2, mpc_preset("do-afmpc"), "do-afmpc");
    EXPECT_LT(largest_gap_through_adapter(mpc_a, mpc_b, box, euler_form), 1e-12);
  }
}

TEST(FlightStackAdapter, NormalisedAndPhysicalTorquesAreInverse) {
  Recorder recorder(1);
  const Input authority(0.83689, 0.5, 0.131277);
  FlightStackAdapter adapter(recorder, authority);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d n(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    EXPECT_LT((adapter.normalised_torque(adapter.physical_torque(n)) - n).cwiseAbs().maxCoeff(), 1e-15);
    recorder.torque = adapter.physical_torque(n);
    const ActuatorSetpoint out = adapter.step({}, {});
    EXPECT_EQ(out.torque_nm, recorder.torque);  // the controller's torque itself
    EXPECT_LT((out.torque_normalised.cwiseProduct(authority) - out.torque_nm).cwiseAbs().maxCoeff(), 1e-16);
    EXPECT_LE(out.torque_normalised.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST(FlightStackAdapter, ClampsATorqueBeyondTheAuthorityAndSaysSo) {
  Recorder recorder(1);
  FlightStackAdapter adapter(recorder, Input(1.0, 2.0, 0.5));
  recorder.torque = Input(3.0, -1.0, -0.6);
  const ActuatorSetpoint out = adapter.step({}, {});
  EXPECT_TRUE(out.events.torque_beyond_authority);
  EXPECT_EQ(out.torque_normalised, Eigen::Vector3d(1.0, -0.5, -1.0));
  EXPECT_EQ(out.torque_nm, Input(1.0, -1.0, -0.5));
}

TEST(FlightStackAdapter, HoldsTheLastValidAnglesNearTheSingularityWithLiveRates) {
  Recorder recorder(1);
  FlightStackAdapter adapter(recorder, Input::Ones());
  const AttitudeMeasurement valid{quaternion_from_euler(0.2, 1.4, -0.3), Eigen::Vector3d(0.1, 0.2, 0.3)};
  (void)adapter.step(valid, {});
  const State before = recorder.state;
  for (double theta : {kPi / 2 - 0.01, kPi / 2, -kPi / 2 + 1e-9}) {
    const AttitudeMeasurement singular{quaternion_from_euler(1.0, theta, 2.0), Eigen::Vector3d(-1, 2, -3)};
    const ActuatorSetpoint out = adapter.step(singular, {});
    EXPECT_TRUE(out.events.euler_singularity) << theta;
    EXPECT_EQ(output_of(recorder.state), output_of(before)) << theta;
    EXPECT_EQ(recorder.state(kP), -1.0);
    EXPECT_EQ(recorder.state(kQ), 2.0);
    EXPECT_EQ(recorder.state(kR), -3.0);
  }
  // Without any valid sample: the convention's angles with the pitch clamped to the margin.
  adapter.reset();
  (void)adapter.step({quaternion_from_euler(0.0, kPi / 2, 0.7), Eigen::Vector3d::Zero()}, {});
  EXPECT_DOUBLE_EQ(recorder.state(kTheta), std::acos(kEulerSingularityCos));
}

TEST(FlightStackAdapter, KeepsThePx4CascadeFiniteAndBoundedThroughTheSingularity) {
  const QuadrotorParams params = QuadrotorParams::paper();
  Px4CascadeController px4(Px4CascadeConfig{}, params, 0.004);
  FlightStackAdapter adapter(px4, px4.torque_authority());
  for (double theta = 1.3; theta <= kPi / 2 + 0.2; theta += 0.01) {
    const ActuatorSetpoint out =
        adapter.step({quaternion_from_euler(0.1, theta, 0.2), Eigen::Vector3d(0.5, 1.0, -0.5)},
                     AttitudeSetpoint::from_quaternion(quaternion_from_euler(0.0, kPi / 2, 0.0)));
    EXPECT_TRUE(out.torque_nm.allFinite()) << theta;
    EXPECT_LE(out.torque_normalised.cwiseAbs().maxCoeff(), 1.0) << theta;
    EXPECT_TRUE(out.events.setpoint_euler_singularity);
    EXPECT_EQ(out.events.euler_singularity, std::abs(std::cos(theta)) < kEulerSingularityCos) << theta;
  }
}

TEST(FlightStackAdapter, UnwrapsTheMeasuredYawAndTakesTheSetpointYawTheShortWay) {
  Recorder recorder(1);
  FlightStackAdapter adapter(recorder, Input::Ones());
  const auto yawed = [](double psi) { return AttitudeMeasurement{quaternion_from_euler(0, 0, psi), {}}; };
  (void)adapter.step(yawed(3.1), AttitudeSetpoint::from_euler(Output(0, 0, -3.0)));
  EXPECT_NEAR(recorder.current(2), 2 * kPi - 3.0, 1e-15);  // 0.183 rad ahead, not 6.1 rad back
  (void)adapter.step(yawed(-3.1), AttitudeSetpoint::from_euler(Output(0, 0, -3.0)));
  EXPECT_NEAR(recorder.state(kPsi), 2 * kPi - 3.1, 1e-14);  // crossed +pi: continuous
  EXPECT_NEAR(recorder.current(2), 2 * kPi - 3.0, 1e-14);
}

TEST(FlightStackAdapter, NonFiniteInputsRunTheControllersFallback) {
  PidController pid(QuadrotorParams::paper(), 0.2);
  FlightStackAdapter adapter(pid, pid.bounds().upper);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ActuatorSetpoint zero_q = adapter.step({Eigen::Quaterniond(0, 0, 0, 0), {}}, {});
  EXPECT_TRUE(has_flag(zero_q.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_TRUE(zero_q.torque_nm.allFinite());
  const ActuatorSetpoint bad_rate = adapter.step({Eigen::Quaterniond::Identity(), {nan, 0, 0}}, {});
  EXPECT_TRUE(has_flag(bad_rate.diagnostics.flags, StepFlag::non_finite_measurement));
  const ActuatorSetpoint bad_setpoint =
      adapter.step({}, AttitudeSetpoint::from_quaternion(Eigen::Quaterniond(nan, 0, 0, 0)));
  EXPECT_TRUE(has_flag(bad_setpoint.diagnostics.flags, StepFlag::non_finite_measurement));
  EXPECT_TRUE(bad_setpoint.torque_normalised.allFinite());
}

TEST(FlightStackAdapter, PassesTheThrustThroughAndHoldsItWhenNonFinite) {
  Recorder recorder(1);
  FlightStackAdapter adapter(recorder, Input::Ones());
  const ActuatorSetpoint a =
      adapter.step({}, AttitudeSetpoint::from_euler(Output::Zero(), 15.2, ThrustUnit::newton));
  EXPECT_EQ(a.thrust, 15.2);
  EXPECT_EQ(a.thrust_unit, ThrustUnit::newton);
  const ActuatorSetpoint b =
      adapter.step({}, AttitudeSetpoint::from_euler(Output::Zero(), std::numeric_limits<double>::infinity(),
                                                    ThrustUnit::newton));
  EXPECT_EQ(b.thrust, 15.2);
  EXPECT_TRUE(b.events.non_finite_thrust);
}

TEST(FlightStackAdapter, ForwardsTheAchievedTorqueInNewtonMetres) {
  Recorder recorder(1);
  FlightStackAdapter adapter(recorder, Input(2.0, 4.0, 0.5));
  adapter.observe_applied_normalised(Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_EQ(recorder.observed, Input(1.0, -1.0, 0.5));
}

TEST(FlightStackAdapter, StepAllocatesNothing) {
  const QuadrotorParams params = QuadrotorParams::paper();
  Px4CascadeController px4(Px4CascadeConfig{}, params, 0.004);
  MpcController mpc(params, 0.2, mpc_preset("do-afmpc"), "do-afmpc");
  for (Controller* c : {static_cast<Controller*>(&px4), static_cast<Controller*>(&mpc)}) {
    FlightStackAdapter adapter(*c, input_bounds(params).upper);
    std::mt19937_64 rng(5);
    double sink = 0.0;
    const test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) {
      const ActuatorSetpoint out =
          adapter.step(measurement_of(random_state(rng)),
                       AttitudeSetpoint::from_quaternion(quaternion_from_euler(0.1, 0.2, 0.3)));
      adapter.observe_applied(0.5 * out.torque_nm);
      sink += out.torque_nm.sum();
    }
    EXPECT_EQ(counter.allocations(), 0u) << c->name();
    EXPECT_TRUE(std::isfinite(sink));
  }
}

TEST(FlightStackAdapter, RefusesANonPositiveAuthorityOrAThresholdOutsideTheOpenUnitInterval) {
  Recorder recorder(1);
  try {
    FlightStackAdapter bad(recorder, Input(1.0, 0.0, 1.0));
    FAIL() << "accepted a zero authority";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "torque_authority_nm[1]");
  }
  for (double t : {0.0, 1.0, std::nan("")}) {
    try {
      FlightStackAdapter bad(recorder, Input::Ones(), FlightStackOptions{t});
      FAIL() << "accepted threshold " << t;
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.field(), "singularity_cos_threshold");
    }
  }
}

}  // namespace
}  // namespace afmpc
