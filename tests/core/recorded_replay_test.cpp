// The core follows the host double build's closed-loop runs (tests/data/embedded/README.md), in
// the build's scalar: double (the default build) and float (the core-only float build,
// compiled as the firmware). The same replay and tolerance as the firmware under QEMU.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "afmpc/cascade/px4_cascade.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "recordings.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc::embedded {
namespace {

std::string scientific(Real v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", static_cast<double>(v));
  return text;
}

MpcController recorded_do_afmpc() {
  const Recording run = recorded::do_afmpc();
  return MpcController(QuadrotorParams::paper(), static_cast<Real>(run.sample_time_s), do_afmpc_config(),
                       "do-afmpc");
}

/// Replays `run` through `controller`: every step ran, every command is finite and within the
/// tolerance of the recorded double command; the worst deviation goes to the test's properties.
void expect_replay_within_tolerance(Controller& controller, const Recording& run) {
  const ReplayResult result = replay(controller, run);
  EXPECT_EQ(result.steps, static_cast<int>(run.samples.size()));
  EXPECT_TRUE(result.finite);
  EXPECT_LE(result.max_error, kCommandTolerance)
      << "worst at step " << result.worst_step << ", axis " << result.worst_axis;
  testing::Test::RecordProperty("max_error_n_m", scientific(result.max_error));
}

TEST(RecordedReplay, DoAfmpcGivesTheHostDoubleCommandsWithinTheScalarsTolerance) {
  // GIVEN DO-AFMPC with the paper's settings and its recorded run (E2 references, E3 disturbance)
  MpcController controller = recorded_do_afmpc();
  // WHEN the recorded measurements are replayed through it
  // THEN every command is finite and within the tolerance of the recorded double command
  expect_replay_within_tolerance(controller, recorded::do_afmpc());
}

TEST(RecordedReplay, Px4CascadeGivesTheHostDoubleCommandsWithinTheScalarsTolerance) {
  const Recording run = recorded::px4_cascade();
  Px4CascadeController controller(Px4CascadeConfig{}, QuadrotorParams::paper(),
                                  static_cast<Real>(run.sample_time_s));
  expect_replay_within_tolerance(controller, run);
}

TEST(RecordedReplay, AControllerWithoutTheObserverIsFarOutsideTheTolerance) {
  // The comparison has teeth: AFMPC (DO-AFMPC without its observer) on DO-AFMPC's recording,
  // which has a 0.1 N m disturbance to compensate, differs by far more than the tolerance.
  const Recording run = recorded::do_afmpc();
  MpcConfig config = do_afmpc_config();
  config.observer.reset();
  MpcController afmpc(QuadrotorParams::paper(), static_cast<Real>(run.sample_time_s), config, "afmpc");
  const ReplayResult result = replay(afmpc, run);
  EXPECT_GT(result.max_error, 100 * kCommandTolerance);
  EXPECT_GT(result.max_error, static_cast<Real>(0.01));  // [N m]
}

TEST(RecordedReplay, TheStepsOfAReplayAllocateNothing) {
  MpcController controller = recorded_do_afmpc();
  const Recording run = recorded::do_afmpc();
  replay(controller, run);  // warm: the first run may size nothing, but be sure
  const test::AllocationCounter counter;
  const ReplayResult result = replay(controller, run);
  EXPECT_EQ(counter.allocations(), 0U);
  EXPECT_EQ(result.steps, static_cast<int>(run.samples.size()));
}

}  // namespace
}  // namespace afmpc::embedded
