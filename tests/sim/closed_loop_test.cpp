#include "afmpc/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "afmpc/model/input_bounds.hpp"
#include "afmpc/sim/plant.hpp"

namespace afmpc {
namespace {

using namespace state_index;

/// A test double: returns a scripted torque for the k-th step since reset and records what it saw.
class ScriptedController final : public Controller {
 public:
  explicit ScriptedController(int preview_length, double last_torque = 0.0)
      : preview_length_(preview_length), last_torque_(last_torque) {
    seen_x.reserve(1000);
    seen_preview.reserve(1000);
  }

  /// Torque of step k: a bounded pattern (within the paper's bounds).
  static Input torque_of(int k) { return Input(0.2 * std::sin(0.9 * k), -0.1 * std::cos(0.4 * k), 0.03); }

  Command step(const State& x, const ReferencePreview& reference) noexcept override {
    Command c;
    seen_x.push_back(x);
    std::vector<Output> preview;
    for (std::size_t j = 0; j < reference.size(); ++j) preview.push_back(reference.at(j));
    seen_preview.push_back(preview);
    c.torque = torque_of(steps_);
    if (steps_ == last_step) c.torque(0) = last_torque_;
    c.diagnostics.qp_iterations = steps_;  // lets the test check that diagnostics are stored per row
    ++steps_;
    return c;
  }
  void reset() noexcept override {
    ++resets;
    steps_ = 0;
    seen_x.clear();
    seen_preview.clear();
  }
  [[nodiscard]] std::string_view name() const noexcept override { return "scripted"; }
  [[nodiscard]] int preview_length() const noexcept override { return preview_length_; }

  int resets = 0;
  int last_step = -1;  ///< the step index whose axis-0 torque is replaced by last_torque
  std::vector<State> seen_x;
  std::vector<std::vector<Output>> seen_preview;

 private:
  int preview_length_;
  double last_torque_;
  int steps_ = 0;
};

ClosedLoopSetup sine_setup() {
  ClosedLoopSetup setup;
  setup.sample_time_s = 0.2;
  setup.duration_s = 1.0;
  setup.initial_state << 0.05, 0.1, -0.02, 0.0, 0.3, -0.1;
  setup.reference.channels[0].terms = {SignalTerm::sine_term(0.3, 0.1)};
  setup.reference.channels[1].terms = {SignalTerm::sine_term(0.3, 0.1, std::numbers::pi / 2)};
  setup.reference.channels[2].terms = {SignalTerm::sine_term(0.3, 0.05)};
  setup.disturbance.channels[1].terms = {SignalTerm::sine_term(0.1, 0.0318)};
  return setup;
}

TEST(ClosedLoop, RecordsSamplesZeroToNInclusiveAtMultiplesOfTheSampleTime) {
  const ClosedLoopSetup setup = sine_setup();
  ScriptedController controller(1);
  const Trajectory traj = run_closed_loop(setup, controller);
  ASSERT_EQ(traj.size(), 6u);  // N = 1.0 / 0.2 = 5
  EXPECT_EQ(traj.controller_name, "scripted");
  EXPECT_EQ(traj.sample_time_s, 0.2);
  for (std::size_t k = 0; k < traj.size(); ++k) {
    EXPECT_EQ(traj[k].t_s, 0.2 * static_cast<double>(k));
    EXPECT_EQ(traj[k].diagnostics.qp_iterations, static_cast<int>(k));
    EXPECT_EQ(traj[k].reference, setup.reference.evaluate(traj[k].t_s));
    EXPECT_EQ(traj[k].disturbance, setup.disturbance.evaluate(traj[k].t_s));
    EXPECT_EQ(traj[k].command, ScriptedController::torque_of(static_cast<int>(k)));
    EXPECT_GE(traj[k].step_wall_time_s, 0.0);
    EXPECT_LT(traj[k].step_wall_time_s, 1.0);
  }
  EXPECT_NEAR(traj.samples.back().t_s, setup.duration_s, 1e-12);
  EXPECT_EQ(controller.resets, 1);
  EXPECT_EQ(controller.seen_x.size(), 6u) << "the controller is stepped at k = N too";
}

TEST(ClosedLoop, PreviewElementJIsTheReferenceJSamplesAhead) {
  const ClosedLoopSetup setup = sine_setup();
  ScriptedController controller(4);
  (void)run_closed_loop(setup, controller);
  ASSERT_EQ(controller.seen_preview.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    ASSERT_EQ(controller.seen_preview[k].size(), 4u);
    for (std::size_t j = 0; j < 4; ++j) {
      const double t = 0.2 * static_cast<double>(k) + 0.2 * static_cast<double>(j);
      EXPECT_LT((controller.seen_preview[k][j] - setup.reference.evaluate(t)).norm(), 1e-15)
          << "k " << k << " j " << j;
    }
  }
}

TEST(ClosedLoop, StatesFollowThePlantUnderTheHeldCommandsAndTheLastCommandIsNotApplied) {
  const ClosedLoopSetup setup = sine_setup();
  ScriptedController controller(1);
  const Trajectory traj = run_closed_loop(setup, controller);

  // Independent chain: the same plant advanced with the commands 0 .. N-1.
  const Plant plant(setup.true_params, PlantConfig{setup.integration_step_s}, setup.disturbance);
  State x = setup.initial_state;
  for (std::size_t k = 0; k < traj.size(); ++k) {
    EXPECT_EQ(traj[k].x, x) << "k " << k;
    EXPECT_EQ(controller.seen_x[k], x) << "the controller measures the exact state";
    if (k + 1 < traj.size()) x = plant.advance(x, traj[k].command, traj[k].t_s, setup.sample_time_s);
  }

  // Changing only the command at k = N changes no state.
  ScriptedController other(1, 0.7);
  other.last_step = 5;
  const Trajectory traj2 = run_closed_loop(setup, other);
  EXPECT_NE(traj2.samples.back().command, traj.samples.back().command);
  for (std::size_t k = 0; k < traj.size(); ++k) EXPECT_EQ(traj2[k].x, traj[k].x);
}

TEST(ClosedLoop, AppliedTorqueIsTheCommandSaturatedToTheTrueBounds) {
  ClosedLoopSetup setup = sine_setup();
  setup.true_params.omega_max = 950.0;  // the truth is weaker than any nominal design
  ScriptedController controller(1, 5.0);
  controller.last_step = 2;  // a contract-violating command at k = 2
  const Trajectory traj = run_closed_loop(setup, controller);
  const InputBounds truth = input_bounds(setup.true_params);
  for (const TrajectorySample& s : traj.samples) EXPECT_EQ(s.applied, truth.saturate(s.command));
  EXPECT_EQ(traj[2].command(0), 5.0);
  EXPECT_EQ(traj[2].applied(0), truth.upper(0));
}

TEST(ClosedLoop, RunsAreRepeatableAndResetTheController) {
  const ClosedLoopSetup setup = sine_setup();
  ScriptedController controller(2);
  const Trajectory a = run_closed_loop(setup, controller);
  const Trajectory b = run_closed_loop(setup, controller);
  EXPECT_EQ(controller.resets, 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x, b[k].x);
    EXPECT_EQ(a[k].command, b[k].command);
  }
}

TEST(ClosedLoop, AcceptsDurationsThatAreMultiplesUpToRounding) {
  ClosedLoopSetup setup;
  setup.duration_s = 12.0;  // 12 / 0.2 = 59.999999999999993
  EXPECT_EQ(setup.sample_count(), 60);
  setup.duration_s = 40.0;
  EXPECT_EQ(setup.sample_count(), 200);
}

/// The field named by the ParameterError validate() throws for `setup`.
std::string failing_field(const ClosedLoopSetup& setup) {
  try {
    setup.validate();
  } catch (const ParameterError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(ClosedLoop, ValidationNamesTheOffendingField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ClosedLoopSetup s;
  EXPECT_EQ(failing_field(s), "<no error>");

  s = {};
  s.sample_time_s = 0.0;
  EXPECT_EQ(failing_field(s), "sample_time_s");
  s = {};
  s.sample_time_s = 0.0015;  // not a multiple of the 1 ms step
  EXPECT_EQ(failing_field(s), "sample_time_s");
  s = {};
  s.duration_s = 1.1;  // 5.5 samples
  EXPECT_EQ(failing_field(s), "duration_s");
  s = {};
  s.duration_s = -1.0;
  EXPECT_EQ(failing_field(s), "duration_s");
  s = {};
  s.integration_step_s = nan;
  EXPECT_EQ(failing_field(s), "integration_step_s");
  s = {};
  s.initial_state(3) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(failing_field(s), "initial_state");
  s = {};
  s.true_params.inertia_xx = 0.0;
  EXPECT_EQ(failing_field(s), "true_params.inertia_xx");
  s = {};
  s.reference.channels[1].terms = {SignalTerm::sine_term(0.1, 0.2), SignalTerm::sine_term(nan, 0.2)};
  EXPECT_EQ(failing_field(s), "reference.channels[1].terms[1].amplitude");
  s = {};
  s.disturbance.channels[2].terms = {SignalTerm::sine_term(0.1, nan)};
  EXPECT_EQ(failing_field(s), "disturbance.channels[2].terms[0].frequency_hz");

  s = {};
  s.duration_s = 1.1;
  ScriptedController controller(1);
  try {
    (void)run_closed_loop(s, controller);
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()),
              "duration_s: got 1.1 (allowed: an integer multiple of "
              "sample_time_s (0.2))");
  }
  EXPECT_EQ(controller.resets, 0) << "nothing runs on a bad setup";
}

}  // namespace
}  // namespace afmpc
