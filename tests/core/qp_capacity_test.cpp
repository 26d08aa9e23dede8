// The QP's configured capacity and block split (CMake AFMPC_QP_MAX_VARIABLES,
// AFMPC_QP_MAX_CONSTRAINTS, AFMPC_QP_BLOCK_SPLIT; docs/embedded.md "The QP in the firmware"): the
// MPC's largest control horizon follows the capacity, and a build without the split refuses
// to be asked for it. The default build runs this with 48 / 192 and the split; the float build
// (tests/scripts/float_core_test.sh) with the firmware's 9 / 9 and no split, without exceptions
// (so the refusal is checked there, by the fault handler).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/qp/solver.hpp"

namespace afmpc {
namespace {

TEST(QpCapacity, AControllerAtTheLargestControlHorizonSolvesItsQpWithinTheCapacity) {
  // GIVEN DO-AFMPC with Nc = kMaxControlHorizon (16 by default, 3 in the firmware's 9 x 9)
  MpcConfig config;
  config.control_horizon = kMaxControlHorizon;
  config.horizon.initial = config.horizon.minimum = config.horizon.maximum = 20;  // Np >= Nc: Nu = Nc
  MpcController controller(QuadrotorParams::paper(), 0.2, config, "do-afmpc");
  // WHEN it steps towards a 0.1 rad roll reference
  const std::vector<Output> reference(static_cast<std::size_t>(controller.preview_length()),
                                      Output(0.1, 0.0, 0.0));
  const Command command = controller.step(State::Zero(), ReferencePreview(reference));
  // THEN its QP of 3 Nc variables and rows was solved, with the split as the build has it
  EXPECT_EQ(command.diagnostics.control_horizon, kMaxControlHorizon);
  EXPECT_EQ(command.diagnostics.solve_status, SolveStatus::optimal);
  EXPECT_GT(command.torque(0), 0.0);
  EXPECT_EQ(qp::Settings{}.decompose, qp::kHasBlockSplit);
}

#if AFMPC_TEST_CORE_HAS_EXCEPTIONS

TEST(QpCapacity, AControlHorizonBeyondTheCapacityIsRefusedWithTheRange) {
  MpcConfig config;
  config.control_horizon = kMaxControlHorizon + 1;
  try {
    config.validate();
    FAIL() << "validate() returned";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "control_horizon: got " + std::to_string(kMaxControlHorizon + 1) +
                                         " (allowed: 1 .. " + std::to_string(kMaxControlHorizon) +
                                         " (QP solver capacity))");
  }
}

#else

TEST(QpCapacityDeathTest, AControlHorizonBeyondTheCapacityReachesTheHandlerFromItsCheck) {
  MpcConfig config;
  config.control_horizon = kMaxControlHorizon + 1;
  EXPECT_EXIT(config.validate(), testing::ExitedWithCode(3),
              "afmpc_fault mpc_config.cpp:[0-9]+: ParameterError\\(\"control_horizon\"");
}

TEST(QpCapacityDeathTest, ABuildWithoutTheSplitRefusesToBeAskedForIt) {
  if constexpr (qp::kHasBlockSplit) GTEST_SKIP() << "this build has the block split";
  qp::Settings settings;
  settings.decompose = true;
  EXPECT_EXIT(qp::Solver(3, 3, settings), testing::ExitedWithCode(3),
              "afmpc_fault solver.cpp:[0-9]+: std::invalid_argument\\( *\"qp::Settings::decompose");
}

#endif

}  // namespace
}  // namespace afmpc
