#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "afmpc/sim/plant.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;

enum class Feedback { none, achieved, command, non_finite };

constexpr double kDisturbance = 0.03;  // constant torque on every axis [N m]

/// DO-AFMPC holding 0.1 rad on every axis against a constant 0.03 N m torque while the actuators
/// deliver only 80 % of every command. Returns the last d̂.
Input final_estimate(Feedback feedback) {
  const QuadrotorParams params;
  MpcController c(params, kTs, mpc_preset("do-afmpc"), "do-afmpc");
  VectorSignal disturbance;
  for (auto& ch : disturbance.channels) ch.terms = {SignalTerm::constant_term(kDisturbance)};
  const Plant plant(params, PlantConfig{}, disturbance);
  std::vector<Output> preview(static_cast<std::size_t>(c.preview_length()), Output::Constant(0.1));
  const ReferencePreview r(preview);
  State x = State::Zero();
  Command command;
  for (int k = 0; k < 150; ++k) {
    command = c.step(x, r);
    const Input achieved = 0.8 * command.torque;
    if (feedback == Feedback::achieved) c.observe_applied(achieved);
    if (feedback == Feedback::command) c.observe_applied(command.torque);
    if (feedback == Feedback::non_finite)
      c.observe_applied(Input::Constant(std::numeric_limits<double>::infinity()));
    x = plant.advance(x, achieved, kTs * k, kTs);
  }
  EXPECT_TRUE(command.diagnostics.disturbance_estimate_valid);
  return command.diagnostics.disturbance_estimate;
}

TEST(MpcAppliedFeedback, TheObserverSeesTheAchievedTorqueNotTheCommand) {
  // Told the achieved torque, the observer finds the true disturbance; told nothing, it adds the
  // 20 % shortfall of the hold torque (about -0.2 x -0.03 / 0.8) to it.
  const Input told = final_estimate(Feedback::achieved);
  const Input untold = final_estimate(Feedback::none);
  EXPECT_LT((told - Input::Constant(kDisturbance)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((untold - Input::Constant(kDisturbance)).cwiseAbs().minCoeff(), 1e-3);
}

TEST(MpcAppliedFeedback, FeedbackOfTheCommandItselfOrNonFiniteIsTheSameAsNone) {
  const Input none = final_estimate(Feedback::none);
  EXPECT_EQ(final_estimate(Feedback::command), none);
  EXPECT_EQ(final_estimate(Feedback::non_finite), none);
}

}  // namespace
}  // namespace afmpc
