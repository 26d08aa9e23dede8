#include "afmpc/model/input_bounds.hpp"

#include <gtest/gtest.h>

namespace afmpc {
namespace {

TEST(InputBounds, PaperTableGivesTheBoundsOfScenarios) {
  const InputBounds bounds = input_bounds(QuadrotorParams::paper());
  // SCENARIOS.md: k_T l (w_max^2 - w_min^2) = 0.83689 N m; 2 k_D (w_max^2 - w_min^2) = 0.131277 N m.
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
