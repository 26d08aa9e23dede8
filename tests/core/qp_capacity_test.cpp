// The QP's configured capacity and block split (CMake AFMPC_QP_MAX_VARIABLES,
// AFMPC_QP_MAX_CONSTRAINTS, AFMPC_QP_BLOCK_SPLIT; docs/embedded.md "The QP in the firmware"): the
// MPC's largest control horizon follows the capacity, and a build without the split refuses
// to be asked for it. The default build runs this with 48 / 192 and the split; the float build
// (tests/scripts/float_core_test.sh) with the firmware's 9 / 9 and no split, without exceptions
// (so the refusal is checked there, by the fault handler).
#include <gtest/gtest.h>

#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/qp/solver.hpp"

namespace afmpc {
namespace {

TEST(QpCapacity, TheLargestControlHorizonIsWhatTheCapacityHolds) {
  // The MPC's QP has 3 Nc variables and 3 Nc rate rows.
  EXPECT_EQ(kMaxControlHorizon, std::min(qp::kMaxVariables, qp::kMaxConstraints) / kInputDim);
  EXPECT_LE(kInputDim * kMaxControlHorizon, qp::kMaxVariables);
  EXPECT_LE(kInputDim * kMaxControlHorizon, qp::kMaxConstraints);
  // and a solver of the largest MPC problem can be built
  const qp::Solver solver(kInputDim * kMaxControlHorizon, kInputDim * kMaxControlHorizon);
  EXPECT_EQ(solver.settings().decompose, qp::kHasBlockSplit);
  MpcConfig config;
  config.control_horizon = kMaxControlHorizon;
  config.validate();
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
