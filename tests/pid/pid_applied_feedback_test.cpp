#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "afmpc/control/reference_preview.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/pid/pid_controller.hpp"

namespace afmpc {
namespace {

// A small positive roll error: the command stays inside the bounds, so only the feedback of the
// applied torque can stop the integrator.
const std::vector<Output> kPreview(1, Output(0.01, 0.0, 0.0));

TEST(PidAppliedFeedback, AnAllocationCutStopsIntegratingTowardsTheCut) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const ReferencePreview r(kPreview);
  PidController told(params, 0.2);
  PidController untold(params, 0.2);
  for (int k = 0; k < 10; ++k) {
    const Command c = told.step(State::Zero(), r);
    ASSERT_GT(c.torque(0), 0.0);
    ASSERT_LT(c.torque(0), told.bounds().upper(0));
    told.observe_applied(Input(0.5 * c.torque(0), c.torque(1), c.torque(2)));  // roll cut from above
    (void)untold.step(State::Zero(), r);
  }
  // The first step integrates (no feedback yet); every later one is frozen on roll.
  EXPECT_DOUBLE_EQ(told.integrator()(0), 0.2 * 0.01);
  EXPECT_DOUBLE_EQ(untold.integrator()(0), 10 * 0.2 * 0.01);
}

TEST(PidAppliedFeedback, AnErrorAgainstTheCutStillIntegrates) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const ReferencePreview r(kPreview);
  PidController pid(params, 0.2);
  const Command c = pid.step(State::Zero(), r);
  pid.observe_applied(Input(c.torque(0) + 0.1, c.torque(1), c.torque(2)));  // more than asked: cut from below
  (void)pid.step(State::Zero(), r);
  EXPECT_DOUBLE_EQ(pid.integrator()(0), 2 * 0.2 * 0.01);
}

TEST(PidAppliedFeedback, FeedbackEqualToTheCommandOrNonFiniteChangesNothing) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const ReferencePreview r(kPreview);
  PidController exact(params, 0.2);
  PidController nan_fed(params, 0.2);
  PidController plain(params, 0.2);
  for (int k = 0; k < 10; ++k) {
    const Command a = exact.step(State::Zero(), r);
    exact.observe_applied(a.torque);
    (void)nan_fed.step(State::Zero(), r);
    nan_fed.observe_applied(Input::Constant(std::numeric_limits<double>::quiet_NaN()));
    const Command b = plain.step(State::Zero(), r);
    EXPECT_EQ(a.torque, b.torque);
  }
  EXPECT_EQ(exact.integrator(), plain.integrator());
  EXPECT_EQ(nan_fed.integrator(), plain.integrator());
}

TEST(PidAppliedFeedback, ResetForgetsTheCut) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const ReferencePreview r(kPreview);
  PidController pid(params, 0.2);
  const Command c = pid.step(State::Zero(), r);
  pid.observe_applied(Input::Zero() * c.torque(0));
  pid.reset();
  (void)pid.step(State::Zero(), r);
  EXPECT_DOUBLE_EQ(pid.integrator()(0), 0.2 * 0.01);
}

}  // namespace
}  // namespace afmpc
