#include "afmpc/analysis/flight_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.004;

/// n samples at kTs whose applied roll torque is u(k).
template <class F>
Trajectory with_roll_torque(int n, F u) {
  Trajectory t;
  t.sample_time_s = kTs;
  for (int k = 0; k < n; ++k) {
    TrajectorySample s;
    s.t_s = kTs * k;
    s.applied(0) = u(k);
    t.samples.push_back(s);
  }
  return t;
}

InputBounds unit_bounds() { return InputBounds{Input::Ones()}; }

TEST(FlightMetrics, MaxErrorIsTheLargestAbsoluteErrorPerChannel) {
  Trajectory t = with_roll_torque(3, [](int) { return 0.0; });
  t.samples[0].x(state_index::kPhi) = 0.2;
  t.samples[1].x(state_index::kPhi) = -0.5;
  t.samples[2].reference(2) = 0.3;
  t.samples[1].x(state_index::kPsi) = 0.1;
  const Output e = max_error(t);
  EXPECT_EQ(e(0), 0.5);
  EXPECT_EQ(e(1), 0.0);
  EXPECT_EQ(e(2), 0.3);
}

TEST(FlightMetrics, AnAlternatingBangBangCommandScoresTheFiltersSteadyStateAmplitude) {
  // u_k = ±U alternating: in steady state |h| = 2 U a / (1 + a) with a = tau / (tau + ts).
  const Trajectory t = with_roll_torque(20001, [](int k) { return k % 2 == 0 ? 1.0 : -1.0; });
  const double tau = 1.0 / (2.0 * std::numbers::pi * kOscillationCutoffHz);
  const double a = tau / (tau + kTs);
  const Input score = command_oscillation(t, unit_bounds(), kOscillationCutoffHz);
  EXPECT_NEAR(score(0), 2.0 * a / (1.0 + a), 1e-3);
  EXPECT_GT(score(0), 0.85);
  EXPECT_EQ(score(1), 0.0);
}

TEST(FlightMetrics, ASlowSineScoresAboutTheHighPassGainAtItsFrequency) {
  // A unit sine at 0.5 Hz: continuous gain w tau / sqrt(1 + (w tau)^2) ~ f / f_c, RMS = gain / sqrt 2.
  const double f = 0.5;
  const Trajectory t =
      with_roll_torque(25001, [f](int k) { return std::sin(2.0 * std::numbers::pi * f * kTs * k); });
  const double wt = f / kOscillationCutoffHz;
  const double expected = wt / std::sqrt(1.0 + wt * wt) / std::sqrt(2.0);
  const Input score = command_oscillation(t, unit_bounds(), kOscillationCutoffHz);
  EXPECT_NEAR(score(0), expected, 0.1 * expected);  // backward Euler at f_c ts = 0.04: within 10 %
  EXPECT_LT(score(0), 0.05);
}

TEST(FlightMetrics, OscillationIsAFractionOfTheBound) {
  const Trajectory t = with_roll_torque(1001, [](int k) { return k % 2 == 0 ? 0.5 : -0.5; });
  const double half = command_oscillation(t, unit_bounds(), kOscillationCutoffHz)(0);
  const double quarter = command_oscillation(t, InputBounds{2.0 * Input::Ones()}, kOscillationCutoffHz)(0);
  EXPECT_DOUBLE_EQ(quarter, half / 2.0);
}

TEST(FlightMetrics, ACutOffOutsideItsRangeIsRefused) {
  const Trajectory t = with_roll_torque(5, [](int) { return 0.0; });
  try {
    (void)command_oscillation(t, unit_bounds(), 0.0);
    FAIL() << "a zero cut-off was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "cutoff_hz");
  }
}

TEST(FlightMetrics, RotorSaturationCountsTheAppliedRows) {
  Trajectory t = with_roll_torque(5, [](int) { return 0.0; });
  t.flight.resize(5);
  t.flight[1].rotor_saturated = true;
  t.flight[4].rotor_saturated = true;  // row N: its command is not applied
  EXPECT_DOUBLE_EQ(rotor_saturation_fraction(t), 0.25);
  EXPECT_EQ(rotor_saturation_fraction(with_roll_torque(5, [](int) { return 0.0; })), 0.0);
}

TEST(FlightMetrics, ComputeMetricsAddsThemOnlyForAFlightRun) {
  Trajectory t = with_roll_torque(5, [](int k) { return 0.1 * k; });
  for (std::size_t k = 0; k < t.size(); ++k)
    t.samples[k].step_wall_time_s = 1e-4 * static_cast<double>(k + 1);
  EXPECT_FALSE(compute_metrics(t, unit_bounds()).flight.has_value());
  t.flight.resize(5);
  const RunMetrics m = compute_metrics(t, unit_bounds());
  ASSERT_TRUE(m.flight.has_value());
  EXPECT_DOUBLE_EQ(m.flight->step_time_p50, 3e-4 / kTs);
  EXPECT_DOUBLE_EQ(m.flight->step_time_max, 5e-4 / kTs);
}

}  // namespace
}  // namespace afmpc
