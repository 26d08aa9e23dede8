#include "afmpc/mpc/horizon_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "mpc/run_policy.hpp"

namespace afmpc {
namespace {

std::string field_of(const HorizonConfig& c) {
  try {
    c.validate();
  } catch (const ParameterError& e) {
    return e.field();
  }
  return "<none>";
}

TEST(HorizonPolicy, FirstLargeErrorOfARunShortensTheInitialHorizonByAlpha) {
  // docs/experiments.md: starting at Np = 10 with a large error, the first QP uses Np = 9.
  const auto policy = make_horizon_policy(HorizonConfig{});
  EXPECT_EQ(policy->current(), 10);
  EXPECT_EQ(policy->update(0.5), 9);
  EXPECT_EQ(policy->current(), 9);
}

TEST(HorizonPolicy, BoundedRuleFollowsThePapersSequenceWithinItsBounds) {
  const auto policy = make_horizon_policy(HorizonConfig{});  // [3, 20], alpha 1, threshold 0.01
  std::vector<double> errors(10, 1.0);                       // 10 large errors: 9, 8, .., 3, 3, 3, 3
  const std::vector<int> down = run(*policy, errors);
  EXPECT_EQ(down, (std::vector<int>{9, 8, 7, 6, 5, 4, 3, 3, 3, 3}));
  const std::vector<int> up = run(*policy, std::vector<double>(20, 0.01));  // e <= threshold grows
  EXPECT_EQ(up.front(), 4);
  EXPECT_EQ(up[16], 20);
  EXPECT_EQ(up.back(), 20);
  EXPECT_FALSE(policy->cap_reached());  // a configured maximum is a bound, not a cap
  EXPECT_EQ(policy->capacity(), 20);
  policy->reset();
  EXPECT_EQ(policy->current(), 10);
}

TEST(HorizonPolicy, ThresholdIsStrictForShortening) {
  HorizonConfig c;
  c.alpha = 2;
  const auto policy = make_horizon_policy(c);
  EXPECT_EQ(policy->update(0.01), 12);                       // e == threshold: grow
  EXPECT_EQ(policy->update(std::nextafter(0.01, 1.0)), 10);  // just above: shrink
  EXPECT_EQ(policy->update(std::nan("")), 10);               // no information: unchanged
}

TEST(HorizonPolicy, FixedNeverChanges) {
  HorizonConfig c;
  c.rule = "fixed";
  c.initial = 6;
  const auto policy = make_horizon_policy(c);
  EXPECT_EQ(run(*policy, {1.0, 0.0, 1.0}), (std::vector<int>{6, 6, 6}));
  EXPECT_EQ(policy->capacity(), 6);
  EXPECT_EQ(c.capacity(), 6);
}

TEST(HorizonPolicy, UnboundedRuleGoesDownToOneAndReportsTheAllocationCap) {
  HorizonConfig c;
  c.rule = "adaptive_unbounded";
  c.initial = 3;
  c.minimum = 3;  // ignored by the literal rule
  c.maximum = 4;  // ignored by the literal rule
  c.allocation_cap = 6;
  const auto policy = make_horizon_policy(c);
  EXPECT_EQ(policy->capacity(), 6);
  EXPECT_EQ(c.capacity(), 6);
  EXPECT_EQ(run(*policy, {1.0, 1.0, 1.0, 1.0}), (std::vector<int>{2, 1, 1, 1}));
  EXPECT_EQ(run(*policy, {0.0, 0.0, 0.0, 0.0, 0.0}), (std::vector<int>{2, 3, 4, 5, 6}));
  EXPECT_FALSE(policy->cap_reached());  // 6 was reached without clipping
  EXPECT_EQ(policy->update(0.0), 6);
  EXPECT_TRUE(policy->cap_reached());  // wanted 7
  EXPECT_EQ(policy->update(1.0), 5);
  EXPECT_FALSE(policy->cap_reached());
}

TEST(HorizonConfig, ValidateNamesTheOffendingField) {
  HorizonConfig c;
  EXPECT_EQ(field_of(c), "<none>");
  c.minimum = 21;
  EXPECT_EQ(field_of(c), "maximum");  // Np_min > Np_max
  c = {};
  c.minimum = 0;
  EXPECT_EQ(field_of(c), "minimum");
  c = {};
  c.alpha = 0;
  EXPECT_EQ(field_of(c), "alpha");
  c = {};
  c.threshold_rad = 0.0;
  EXPECT_EQ(field_of(c), "threshold_rad");
  c.threshold_rad = -1.0;
  EXPECT_EQ(field_of(c), "threshold_rad");
  c = {};
  c.initial = 2;
  EXPECT_EQ(field_of(c), "initial");  // below minimum 3
  c.initial = 21;
  EXPECT_EQ(field_of(c), "initial");
  c = {};
  c.rule = "fixed";
  c.initial = 0;
  EXPECT_EQ(field_of(c), "initial");
  c = {};
  c.rule = "adaptive_unbounded";
  c.allocation_cap = 5;  // below initial 10
  EXPECT_EQ(field_of(c), "initial");
  c.allocation_cap = 0;
  EXPECT_EQ(field_of(c), "allocation_cap");
  EXPECT_THROW(make_horizon_policy(c), ParameterError);
  EXPECT_THROW(FixedHorizon(0), ParameterError);
}

TEST(HorizonPolicy, UpdateIsNoexcept) {
  AdaptiveHorizon policy(10, 3, 20, 0.01, 1, false);
  static_assert(noexcept(policy.update(0.0)));
  static_assert(noexcept(policy.reset()));
}

}  // namespace
}  // namespace afmpc
