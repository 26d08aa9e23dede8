// Settling over a chosen set of channels and band, and the RMSE after the start-up transient
// (scenario setting `metrics:`, docs/scenario-format.md "Metrics block").
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

/// Tracking errors e_c(t_k) = r_c - y_c per sample: errors[k] = (phi, theta, psi), reference 0.
Trajectory with_errors(const std::vector<Output>& errors, double ts = 0.2) {
  Trajectory t;
  t.sample_time_s = ts;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    TrajectorySample s;
    s.t_s = ts * static_cast<double>(k);
    s.x(state_index::kPhi) = -errors[k](0);
    s.x(state_index::kTheta) = -errors[k](1);
    s.x(state_index::kPsi) = -errors[k](2);
    t.samples.push_back(s);
  }
  return t;
}

// phi leaves the 0.05 band last at k = 1, theta at k = 3, psi at k = 4 (t = 0.8); with a 0.15 band
// phi is always inside, theta leaves it last at k = 0 and psi at k = 2.
Trajectory known_trajectory() {
  return with_errors({{0.01, 0.2, 0.3},
                      {0.1, 0.0, 0.1},
                      {0.0, -0.04, 0.2},
                      {0.02, 0.06, 0.1},
                      {-0.03, 0.0, -0.07},
                      {0.05, 0.05, 0.01},
                      {0.0, 0.01, 0.0}});
}

SettlingOptions select(bool phi, bool theta, bool psi, double band) { return {{phi, theta, psi}, band}; }

TEST(Settling, EachChannelSelectionAndBandGivesTheKnownTime) {
  const Trajectory t = known_trajectory();
  struct Case {
    SettlingOptions options;
    double expected_s;
  };
  const Case cases[] = {
      {select(true, false, false, 0.05), 0.4},  // phi: last outside k = 1
      {select(false, true, false, 0.05), 0.8},  // theta: k = 3
      {select(false, false, true, 0.05), 1.0},  // psi: k = 4
      {select(true, true, false, 0.05), 0.8},   // all of phi, theta: the later one
      {select(true, false, true, 0.05), 1.0},
      {select(true, true, true, 0.05), 1.0},
      {select(true, false, false, 0.15), 0.0},  // always inside
      {select(false, true, false, 0.15), 0.2},  // theta: k = 0
      {select(false, false, true, 0.15), 0.6},  // psi: k = 2
      {select(true, true, true, 0.15), 0.6},
      {select(false, false, true, 0.0), 1.2},  // band 0: only psi's exact zero at k = 6 is inside
  };
  for (const Case& c : cases) {
    const SettlingTime s = settling_time(t, c.options);
    EXPECT_TRUE(s.settled) << c.options.describe();
    EXPECT_NEAR(s.time_s, c.expected_s, 1e-12) << c.options.describe();
  }
  EXPECT_FALSE(settling_time(t, select(true, true, false, 0.005)).settled);  // theta ends at 0.01
}

TEST(Settling, TheSingleChannelFormSelectsThatChannelOnly) {
  const Trajectory t = known_trajectory();
  for (int c = 0; c < 3; ++c) {
    std::array<bool, 3> only{false, false, false};
    only[static_cast<std::size_t>(c)] = true;
    EXPECT_EQ(settling_time(t, SettlingOptions(c, 0.05)).time_s, settling_time(t, {only, 0.05}).time_s);
  }
  EXPECT_THROW(SettlingOptions(3, 0.05), ParameterError);
  EXPECT_THROW(SettlingOptions(-1, 0.05), ParameterError);
  EXPECT_THROW((void)settling_time(t, select(false, false, false, 0.05)), ParameterError);
  EXPECT_THROW((void)settling_time(t, select(true, false, false, NAN)), ParameterError);
}

TEST(Settling, DescribeNamesTheChannelsAndTheBand) {
  EXPECT_EQ(SettlingOptions().describe(), "phi ±0.05 rad");
  EXPECT_EQ(select(true, true, false, 0.1).describe(), "phi, theta ±0.1 rad");
  EXPECT_EQ(select(false, false, true, 0.02).channel_list(), "psi");
}

/// A random trajectory whose errors are large for the first samples (a start-up transient).
Trajectory random_trajectory(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Output> errors;
  for (std::size_t k = 0; k < n; ++k) {
    const double startup = k < 10 ? 0.3 : 0.0;
    errors.emplace_back(noise(gen) + startup, noise(gen), noise(gen) - startup);
  }
  return with_errors(errors);
}

TEST(TransientRmse, EqualsTheRmseOfTheTailComputedIndependently) {
  const Trajectory t = random_trajectory(201, 7);
  for (const double from_s : {0.2, 2.0, 2.1, 13.0, 40.0}) {
    // Independently: the samples with t_k >= from_s, summed here by hand.
    Output sum = Output::Zero();
    int count = 0;
    for (const TrajectorySample& s : t.samples) {
      if (s.t_s < from_s - 1e-9) continue;
      sum += (s.reference - output_of(s.x)).cwiseAbs2();
      ++count;
    }
    const Output expected = (sum / static_cast<double>(count)).cwiseSqrt();
    const Output got = rmse_after(t, from_s);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got(c), expected(c), 1e-15 * (1.0 + expected(c))) << from_s;
    // And as the whole-run RMSE of a trajectory holding only the tail.
    Trajectory tail = t;
    tail.samples.erase(tail.samples.begin(), tail.samples.end() - count);
    EXPECT_EQ(got, rmse(tail)) << from_s;
  }
  // t = 2 s is sample 10 although 10 x 0.2 is not exactly 2 in floating point: it is included.
  EXPECT_EQ(rmse_after(t, 2.0), rmse_after(t, t.samples[10].t_s));
}

TEST(TransientRmse, LeavesTheWholeRunRmseBitForBit) {
  const Trajectory t = random_trajectory(201, 11);
  EXPECT_EQ(rmse_after(t, 0.0), rmse(t));  // exact: the same sums in the same order
  InputBounds bounds;
  bounds.upper = Input(1.0, 1.0, 1.0);
  MetricsConfig config;
  config.transient_s = 2.0;
  config.settling = select(false, true, true, 0.05);
  const RunMetrics with = compute_metrics(t, bounds, config);
  const RunMetrics without = compute_metrics(t, bounds);
  EXPECT_EQ(with.rmse, without.rmse);
  EXPECT_EQ(without.rmse_after_transient, without.rmse);
  EXPECT_EQ(with.rmse_after_transient, rmse_after(t, 2.0));
  EXPECT_LT(with.rmse_after_transient(0), 0.5 * with.rmse(0));  // the start-up is cut off
  EXPECT_EQ(with.config.transient_s, 2.0);
  ASSERT_TRUE(with.settling.settled);
  EXPECT_EQ(with.settling.time_s, settling_time(t, config.settling).time_s);
}

TEST(TransientRmse, RejectsATransientOutsideTheRun) {
  const Trajectory t = random_trajectory(11, 3);  // t_N = 2 s
  EXPECT_NO_THROW((void)rmse_after(t, 2.0));      // the last sample alone
  EXPECT_THROW((void)rmse_after(t, 2.1), ParameterError);
  EXPECT_THROW((void)rmse_after(t, -0.1), ParameterError);
  EXPECT_THROW((void)rmse_after(t, NAN), ParameterError);
  MetricsConfig bad;
  bad.transient_s = -1.0;
  InputBounds bounds;
  bounds.upper = Input(1.0, 1.0, 1.0);
  EXPECT_THROW((void)compute_metrics(t, bounds, bad), ParameterError);
}

}  // namespace
}  // namespace afmpc
