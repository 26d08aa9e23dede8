// The improved built-in rules (docs/horizon-policies.md): each one's defining property, on
// error sequences built to test it, and over seeded random sequences.
#include "afmpc/mpc/horizon_rules.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "afmpc/analysis/horizon_metrics.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "mpc/run_policy.hpp"

namespace afmpc {
namespace {

/// Seeded errors in [0, scale) [rad], mapped from mt19937_64 directly (STYLE.md 8).
std::vector<double> random_errors(std::uint64_t seed, int n, double scale) {
  std::mt19937_64 rng(seed);
  std::vector<double> e;
  for (int k = 0; k < n; ++k) e.push_back(scale * static_cast<double>(rng() >> 11) * 0x1.0p-53);
  return e;
}

/// "<field>: <allowed>" of the ParameterError validate() throws ("accepted" when none).
std::string refusal_of(const HorizonConfig& c) {
  try {
    c.validate();
  } catch (const ParameterError& e) {
    return e.field() + ": " + e.allowed();
  }
  return "accepted";
}

HorizonConfig rule(const char* name) {
  HorizonConfig c;
  c.rule = name;
  return c;
}

TEST(HysteresisHorizon, NoErrorInsideTheBandMovesNp) {
  HysteresisHorizon h(10, 3, 20, 1, 0.005, 0.02);
  // The paper's rule at threshold 0.01 would reverse on every one of these samples.
  std::vector<double> inside;
  for (int k = 0; k < 50; ++k) inside.push_back(k % 2 == 0 ? 0.0051 : 0.0199);
  EXPECT_EQ(run(h, inside), std::vector<int>(50, 10));
  EXPECT_EQ(h.update(0.02), 10);  // the edges belong to the band
  EXPECT_EQ(h.update(0.005), 10);
  EXPECT_EQ(h.update(std::nextafter(0.02, 1.0)), 9);  // just above: shrink
  EXPECT_EQ(h.update(0.004), 10);                     // below: grow
}

TEST(HysteresisHorizon, NpReversesOnlyWhenTheErrorCrossesTheWholeBand) {
  // Over random errors: a reversal upwards needs e < grow_below and the last move down needs
  // e > shrink_above, so between two opposite moves the error crossed the whole band.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    HysteresisHorizon h(10, 3, 20, 2, 0.005, 0.02);
    const std::vector<double> e = random_errors(seed, 400, 0.03);
    const std::vector<int> np = run(h, e);
    int previous = 10;
    for (std::size_t k = 0; k < np.size(); ++k) {
      ASSERT_GE(np[k], 3);
      ASSERT_LE(np[k], 20);
      if (np[k] > previous) {
        ASSERT_LT(e[k], 0.005) << "seed " << seed << " k " << k;
      } else if (np[k] < previous) {
        ASSERT_GT(e[k], 0.02) << "seed " << seed << " k " << k;
      } else {  // held: inside the band, or at the bound it was moving to
        ASSERT_TRUE((e[k] >= 0.005 && e[k] <= 0.02) || np[k] == 3 || np[k] == 20) << "seed " << seed;
      }
      previous = np[k];
    }
  }
}

TEST(HysteresisHorizon, WithAnEmptyBandItIsThePapersRuleExceptAtTheThreshold) {
  HysteresisHorizon h(10, 3, 20, 1, 0.01, 0.01);
  AdaptiveHorizon paper(10, 3, 20, 0.01, 1, false);
  for (const double e : random_errors(7, 300, 0.02)) {
    if (e == 0.01) continue;  // the paper grows at e == threshold, the band holds
    ASSERT_EQ(h.update(e), paper.update(e));
  }
}

TEST(ScheduledHorizon, AConstantErrorGivesAConstantNpAfterTheApproach) {
  ScheduledHorizon::Settings s;  // calm 20, transient 3, e_full 0.1, max_step 1
  ScheduledHorizon h(s);
  // e = 0.05: Np* = round(20 - 17 * 0.5) = round(11.5) = 12; from 10 it climbs by 1 and stays.
  const std::vector<int> np = run(h, std::vector<double>(30, 0.05));
  EXPECT_EQ(np[0], 11);
  EXPECT_EQ(np[1], 12);
  EXPECT_EQ(std::vector<int>(np.begin() + 1, np.end()), std::vector<int>(29, 12));
  const std::optional<HorizonStats> stats = horizon_stats(np);
  EXPECT_EQ(stats->reversals, 0);
}

TEST(ScheduledHorizon, TheRateLimitAndTheBoundsHoldForAnyErrors) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ScheduledHorizon::Settings s;
    s.minimum = 4;
    s.maximum = 18;
    s.calm_horizon = 18;
    s.transient_horizon = 4;
    s.max_step = 2;
    s.rate_weight_s = 0.5;
    ScheduledHorizon h(s);
    int previous = s.initial;
    for (const double e : random_errors(seed, 300, 0.3)) {
      const int np = h.update(e);
      ASSERT_LE(std::abs(np - previous), 2) << "seed " << seed;
      ASSERT_GE(np, 4);
      ASSERT_LE(np, 18);
      previous = np;
    }
  }
}

TEST(ScheduledHorizon, AGrowingErrorMovesNpBeforeTheErrorIsLarge) {
  // GIVEN the same small error, once steady and once rising at 0.05 rad/s
  ScheduledHorizon::Settings s;
  s.initial = 20;
  s.max_step = 20;
  s.rate_weight_s = 1.0;
  ScheduledHorizon steady(s), rising(s);
  (void)steady.update(0.02);
  (void)rising.update(0.01);
  // THEN the rising error is scheduled as e + tau de = 0.02 + 0.05 = 0.07, the steady one as 0.02
  EXPECT_EQ(steady.update(0.02), static_cast<int>(std::lround(20 - 17 * 0.2)));
  EXPECT_EQ(rising.update(0.02), static_cast<int>(std::lround(20 - 17 * 0.7)));
  // A falling error is not a look-ahead: de < 0 counts as 0.
  ScheduledHorizon falling(s);
  (void)falling.update(0.05);
  EXPECT_EQ(falling.update(0.02), static_cast<int>(std::lround(20 - 17 * 0.2)));
}

TEST(ScheduledHorizon, ErrorsAtOrBeyondTheFullErrorGiveTheTransientHorizon) {
  ScheduledHorizon::Settings s;
  s.calm_horizon = 6;
  s.transient_horizon = 16;  // the opposite direction: long horizons in transients
  s.max_step = 100;
  ScheduledHorizon h(s);
  EXPECT_EQ(h.update(0.1), 16);
  EXPECT_EQ(h.update(5.0), 16);
  EXPECT_EQ(h.update(0.0), 6);
  EXPECT_EQ(h.update(std::nan("")), 6);  // no information: unchanged
  h.reset();
  EXPECT_EQ(h.current(), 10);
}

TEST(ImprovedRules, AreRegisteredWithTheirSettingsAndRefuseBadOnes) {
  HorizonConfig c = rule("hysteresis");
  EXPECT_EQ(make_horizon_policy(c)->capacity(), 20);
  c.set_parameter("grow_below_rad", 0.03);  // above shrink_above_rad 0.02
  EXPECT_EQ(refusal_of(c), "shrink_above_rad: >= grow_below_rad (0.03)");
  c = rule("scheduled");
  c.set_parameter("calm_horizon", 25);  // above maximum 20
  EXPECT_EQ(refusal_of(c), "calm_horizon: within [3, 20]");
  c = rule("scheduled");
  c.set_parameter("max_step", 1.5);
  EXPECT_THROW(c.validate(), ParameterError);
  static_assert(noexcept(std::declval<HysteresisHorizon&>().update(0.0)));
  static_assert(noexcept(std::declval<ScheduledHorizon&>().update(0.0)));
}

}  // namespace
}  // namespace afmpc
