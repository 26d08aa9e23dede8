#include "afmpc/analysis/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

/// A trajectory at ts with roll errors r_phi - phi = errors[k] (reference 0, phi = -error).
Trajectory with_roll_errors(const std::vector<double>& errors, double ts = 0.2) {
  Trajectory t;
  t.controller_name = "hand";
  t.sample_time_s = ts;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    TrajectorySample s;
    s.t_s = ts * static_cast<double>(k);
    s.x(state_index::kPhi) = -errors[k];
    t.samples.push_back(s);
  }
  return t;
}

TEST(Metrics, RmseIsPerChannelOverAllSamples) {
  Trajectory t = with_roll_errors({0.1, -0.2, 0.2});
  // theta: reference 1, angle 1 + (0, 0.3, 0) -> errors (0, -0.3, 0); psi: exact.
  for (auto& s : t.samples) s.reference(1) = 1.0;
  t.samples[0].x(state_index::kTheta) = 1.0;
  t.samples[1].x(state_index::kTheta) = 1.3;
  t.samples[2].x(state_index::kTheta) = 1.0;
  const Output e = rmse(t);
  EXPECT_NEAR(e(0), std::sqrt((0.01 + 0.04 + 0.04) / 3.0), 1e-15);
  EXPECT_NEAR(e(1), std::sqrt(0.09 / 3.0), 1e-15);
  EXPECT_EQ(e(2), 0.0);
}

TEST(Metrics, SettlingTimeIsTheFirstSampleAfterWhichTheErrorStaysInTheBand) {
  const SettlingTime s = settling_time(with_roll_errors({0.3, 0.01, 0.1, 0.04, -0.03, 0.05}));
  EXPECT_TRUE(s.settled);
  EXPECT_DOUBLE_EQ(s.time_s, 0.6);  // k = 3; |0.05| <= 0.05 is inside (closed band)
}

TEST(Metrics, SettlingTimeIsZeroWhenAlwaysInsideAndNanWhenNeverSettled) {
  const SettlingTime always = settling_time(with_roll_errors({0.01, -0.02, 0.0}));
  EXPECT_TRUE(always.settled);
  EXPECT_EQ(always.time_s, 0.0);

  const SettlingTime never = settling_time(with_roll_errors({0.0, 0.01, 0.2}));
  EXPECT_FALSE(never.settled);
  EXPECT_TRUE(std::isnan(never.time_s));

  const SettlingTime nan_last = settling_time(with_roll_errors({0.0, NAN}));
  EXPECT_FALSE(nan_last.settled);
}

TEST(Metrics, SettlingTimeChannelAndToleranceAreParameters) {
  Trajectory t = with_roll_errors({0.0, 0.0, 0.0, 0.0});
  const double psi_errors[] = {1.0, 0.4, 0.2, 0.1};
  for (std::size_t k = 0; k < 4; ++k) t.samples[k].reference(2) = psi_errors[k];
  EXPECT_DOUBLE_EQ(settling_time(t, {2, 0.25}).time_s, 0.4);
  EXPECT_DOUBLE_EQ(settling_time(t, {2, 0.5}).time_s, 0.2);
  EXPECT_FALSE(settling_time(t, {2, 0.05}).settled);
  EXPECT_EQ(settling_time(t, {0, 0.05}).time_s, 0.0);
  EXPECT_THROW((void)settling_time(t, {3, 0.05}), ParameterError);
  EXPECT_THROW((void)settling_time(t, {0, -1.0}), ParameterError);
}

TEST(Metrics, ControlEffortIntegratesTheHeldAppliedTorqueAndExcludesTheLastRow) {
  Trajectory t = with_roll_errors({0, 0, 0, 0}, 0.5);
  t.samples[0].applied = Input(1.0, 0.0, 0.0);
  t.samples[1].applied = Input(0.0, 2.0, 0.0);
  t.samples[2].applied = Input(0.0, 0.0, -1.0);
  t.samples[3].applied = Input(100.0, 0.0, 0.0);  // k = N: never applied
  EXPECT_DOUBLE_EQ(control_effort(t), (1.0 + 4.0 + 1.0) * 0.5);
}

TEST(Metrics, SaturationFractionCountsCommandsAtABoundPerChannel) {
  InputBounds bounds;
  bounds.upper = Input(1.0, 2.0, 0.5);
  Trajectory t = with_roll_errors({0, 0, 0, 0});
  t.samples[0].command = Input(1.0, 0.0, 0.0);
  t.samples[1].command = Input(-1.0, 2.0, 0.0);
  t.samples[2].command = Input(0.999, -1.0, -0.5);
  t.samples[3].command = Input(0.0, 0.0, 0.0);
  const SaturationFraction f = saturation_fraction(t, bounds);
  EXPECT_DOUBLE_EQ(f.per_channel(0), 0.5);
  EXPECT_DOUBLE_EQ(f.per_channel(1), 0.25);
  EXPECT_DOUBLE_EQ(f.per_channel(2), 0.25);
  EXPECT_DOUBLE_EQ(f.any, 0.75);
  EXPECT_DOUBLE_EQ(saturation_fraction(t, bounds, 0.01).per_channel(0), 0.75);  // 0.999 >= 0.99
}

TEST(Metrics, StepTimeStatisticsUseMedianNearestRankP99AndMax) {
  Trajectory odd = with_roll_errors({0, 0, 0, 0, 0});
  const double times[] = {5e-3, 1e-3, 3e-3, 2e-3, 4e-3};
  for (std::size_t k = 0; k < 5; ++k) odd.samples[k].step_wall_time_s = times[k];
  TimingStats s = step_time_stats(odd);
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.median_s, 3e-3);
  EXPECT_DOUBLE_EQ(s.p99_s, 5e-3);
  EXPECT_DOUBLE_EQ(s.max_s, 5e-3);
  EXPECT_DOUBLE_EQ(s.mean_s, 3e-3);

  Trajectory even = with_roll_errors({0, 0, 0, 0});
  for (std::size_t k = 0; k < 4; ++k) even.samples[k].step_wall_time_s = static_cast<double>(4 - k);
  EXPECT_DOUBLE_EQ(step_time_stats(even).median_s, 2.5);

  // 200 samples with times 1 .. 200: the 99th percentile is the 198th smallest (ceil(0.99 * 200)).
  Trajectory many = with_roll_errors(std::vector<double>(200, 0.0));
  for (std::size_t k = 0; k < 200; ++k) many.samples[k].step_wall_time_s = static_cast<double>(200 - k);
  s = step_time_stats(many);
  EXPECT_DOUBLE_EQ(s.p99_s, 198.0);
  EXPECT_DOUBLE_EQ(s.median_s, 100.5);
  EXPECT_DOUBLE_EQ(s.max_s, 200.0);
}

TEST(Metrics, ComputeMetricsCombinesTheParts) {
  InputBounds bounds;
  bounds.upper = Input(1.0, 1.0, 1.0);
  Trajectory t = with_roll_errors({0.3, 0.0, 0.0});
  t.samples[0].command = Input(1.0, 0.0, 0.0);
  t.samples[0].applied = Input(1.0, 0.0, 0.0);
  const RunMetrics m = compute_metrics(t, bounds);
  EXPECT_NEAR(m.rmse(0), std::sqrt(0.09 / 3.0), 1e-15);
  EXPECT_DOUBLE_EQ(m.settling.time_s, 0.2);
  EXPECT_DOUBLE_EQ(m.control_effort, 0.2);
  EXPECT_DOUBLE_EQ(m.saturation.any, 1.0 / 3.0);
  EXPECT_EQ(m.step_time.count, 3u);
}

TEST(Metrics, EmptyTrajectoryIsRejected) {
  const Trajectory empty;
  InputBounds bounds;
  EXPECT_THROW((void)rmse(empty), ParameterError);
  EXPECT_THROW((void)settling_time(empty), ParameterError);
  EXPECT_THROW((void)control_effort(empty), ParameterError);
  EXPECT_THROW((void)saturation_fraction(empty, bounds), ParameterError);
  EXPECT_THROW((void)step_time_stats(empty), ParameterError);
}

}  // namespace
}  // namespace afmpc
