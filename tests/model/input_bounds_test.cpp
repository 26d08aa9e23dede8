#include "afmpc/model/input_bounds.hpp"

#include <gtest/gtest.h>

namespace afmpc {
namespace {

TEST(InputBounds, PaperTableGivesTheBoundsOfScenarios) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  // docs/experiments.md: k_T l (w_max^2 - w_min^2) = 0.83689 N m; 2 k_D (w_max^2 - w_min^2) = 0.131277 N m.
  EXPECT_NEAR(bounds.upper(0), 0.83689, 5e-6);
  EXPECT_NEAR(bounds.upper(1), 0.83689, 5e-6);
  EXPECT_NEAR(bounds.upper(2), 0.131277, 5e-7);
}

TEST(InputBounds, SaturateClampsEachChannelAndMapsNanToZero) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  const Input u = bounds.saturate(Input(5.0, -5.0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(u(0), bounds.upper(0));
  EXPECT_EQ(u(1), -bounds.upper(1));
  EXPECT_EQ(u(2), 0.0);
  EXPECT_TRUE(bounds.contains(u));
  EXPECT_FALSE(bounds.contains(Input(1.0, 0.0, 0.0)));
}

}  // namespace
}  // namespace afmpc

namespace afmpc {
namespace {

TEST(InputBounds, FollowThePapersFormulaForOtherRotorLimits) {
  QuadrotorParams p;
  p.omega_min = 300.0;
  p.omega_max = 500.0;
  const InputBounds bounds = input_bounds(p);
  const double span = 500.0 * 500.0 - 300.0 * 300.0;  // 160000 (rad/s)^2
  EXPECT_DOUBLE_EQ(bounds.upper(0), p.thrust_coefficient * p.arm_length_m * span);
  EXPECT_DOUBLE_EQ(bounds.upper(1), p.thrust_coefficient * p.arm_length_m * span);
  EXPECT_DOUBLE_EQ(bounds.upper(2), 2.0 * p.drag_coefficient * span);
  EXPECT_EQ(bounds.lower(), -bounds.upper);
}

TEST(InputBounds, SaturateIsIdentityInsideTheBoxAndIdempotent) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  const Input inside(0.3, -0.8, 0.1);
  EXPECT_EQ(bounds.saturate(inside), inside);
  const Input outside(3.0, -0.2, -1.0);
  const Input once = bounds.saturate(outside);
  EXPECT_EQ(bounds.saturate(once), once);
  EXPECT_EQ(once, Input(bounds.upper(0), -0.2, -bounds.upper(2)));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bounds.saturate(Input(inf, -inf, 0.0)), Input(bounds.upper(0), -bounds.upper(1), 0.0));
}

TEST(InputBounds, ContainsHonoursTheToleranceAndRejectsNan) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  const Input just_out(bounds.upper(0) + 1e-9, 0.0, 0.0);
  EXPECT_FALSE(bounds.contains(just_out));
  EXPECT_TRUE(bounds.contains(just_out, 1e-8));
  EXPECT_FALSE(bounds.contains(Input(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), 1.0));
}

}  // namespace
}  // namespace afmpc
