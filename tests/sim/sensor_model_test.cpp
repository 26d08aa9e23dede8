// The measurement chain of sim/sensor_model and the delays of sim/delay_line: latency of exactly
// L samples, the computation delay of exactly one, the attitude noise's variance, determinism
// and the independence of the noise streams.
#include "afmpc/sim/sensor_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/delay_line.hpp"
#include "noise_statistics.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

using namespace state_index;

/// The field of the ParameterError that building a SensorModel raises ("" when none).
std::string field_of(const SensorConfig& c, double ts) {
  try {
    SensorModel model(c, ts, 0);
  } catch (const ParameterError& e) {
    return e.field();
  }
  return "";
}

/// A true state that differs in every sample (so a delay shows as a shift).
State truth_at(int k) {
  State x;
  x << 0.01 * k, -0.2 + 0.003 * k, 0.5 - 0.002 * k, 0.1, std::sin(0.1 * k), 1e-3 * k * k;
  return x;
}

TEST(SensorModel, IdealConfigReturnsTheTrueStateBitForBit) {
  const SensorConfig config;
  EXPECT_TRUE(config.ideal());
  SensorModel sensor(config, 0.004, 1);
  EXPECT_EQ(sensor.latency_samples(), 0);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(sensor.measure(truth_at(k)), truth_at(k)) << "k " << k;
}

TEST(SensorModel, LatencyDelaysAnImpulseByExactlyLSamples) {
  // GIVEN ts = 4 ms and 12 ms of latency: L = 3
  // WHEN the true state is an impulse in phi at sample 5 (and theta = 0.7 only at sample 0)
  // THEN the controller sees the impulse at sample 8 only, and the sample-0 measurement before 3.
  SensorConfig config;
  config.latency_s = 0.012;
  const double ts = 0.004;
  SensorModel sensor(config, ts, 1);
  ASSERT_EQ(sensor.latency_samples(), 3);
  State first = State::Zero();
  first(kTheta) = 0.7;
  for (int k = 0; k < 20; ++k) {
    State x = k == 0 ? first : State::Zero();
    if (k == 5) x(kPhi) = 1.0;
    const State y = sensor.measure(x);
    if (k <= 3) {
      EXPECT_EQ(y, first) << "k " << k << ": before L (and at L) the sample-0 measurement";
    } else {
      EXPECT_EQ(y(kPhi), k == 8 ? 1.0 : 0.0) << "k " << k;
      EXPECT_EQ(y(kTheta), 0.0) << "k " << k;
    }
  }
}

TEST(SensorModel, LatencyShiftsTheNoisyMeasurementsOfTheUndelayedSensor) {
  // The noise is drawn when a sample is taken: the delayed sensor's y_k is the undelayed
  // sensor's z_{k-L} exactly (same seed), at 1 kHz with L = 20.
  SensorConfig noisy;
  noisy.attitude_noise_rad = 1e-3;
  noisy.gyro.noise_density = 8.7266e-4;
  noisy.gyro.bias_random_walk = 1e-3;
  SensorConfig delayed = noisy;
  delayed.latency_s = 0.02;
  SensorModel now(noisy, 0.001, 8);
  SensorModel late(delayed, 0.001, 8);
  ASSERT_EQ(late.latency_samples(), 20);
  std::vector<State> z;
  for (int k = 0; k < 200; ++k) {
    z.push_back(now.measure(truth_at(k)));
    const State y = late.measure(truth_at(k));
    EXPECT_EQ(y, z[k < 20 ? 0 : k - 20]) << "k " << k;
  }
}

TEST(SensorModel, LatencyMustBeAnIntegerMultipleOfTheSamplePeriod) {
  SensorConfig c;
  c.latency_s = 0.01;  // 2.5 samples of 4 ms
  EXPECT_EQ(field_of(c, 0.004), "latency_s");
  c.latency_s = 0.012 * (1.0 + 1e-12);  // within the relative slack 1e-9
  EXPECT_EQ(field_of(c, 0.004), "");
  EXPECT_EQ(c.latency_samples(0.004), 3);
  c.latency_s = -0.004;
  EXPECT_EQ(field_of(c, 0.004), "latency_s");
  c.latency_s = 2.0;
  EXPECT_EQ(field_of(c, 0.004), "latency_s");
}

TEST(SensorModel, RejectsBadValuesNamingTheNestedField) {
  SensorConfig c;
  c.gyro.noise_density = -1.0;
  EXPECT_EQ(field_of(c, 0.004), "gyro.noise_density");
  c = SensorConfig{};
  c.attitude_noise_rad = 1.0;  // 57 deg
  EXPECT_EQ(field_of(c, 0.004), "attitude_noise_rad");
  c.attitude_noise_rad = NAN;
  EXPECT_EQ(field_of(c, 0.004), "attitude_noise_rad");
  EXPECT_EQ(field_of(SensorConfig{}, -0.004), "sample_time_s");
}

TEST(SensorModel, AttitudeNoiseHasTheConfiguredVarianceAndLeavesTheRatesAlone) {
  constexpr std::size_t kN = 100'000;
  SensorConfig config;
  config.attitude_noise_rad = 2e-3;
  SensorModel sensor(config, 0.002, 31);
  std::array<std::vector<double>, 3> errors;
  const State x = truth_at(7);
  for (std::size_t k = 0; k < kN; ++k) {
    const State y = sensor.measure(x);
    errors[0].push_back(y(kPhi) - x(kPhi));
    errors[1].push_back(y(kTheta) - x(kTheta));
    errors[2].push_back(y(kPsi) - x(kPsi));
    ASSERT_EQ(Eigen::Vector3d(y(kP), y(kQ), y(kR)), Eigen::Vector3d(x(kP), x(kQ), x(kR)));
  }
  const double s2 = config.attitude_noise_rad * config.attitude_noise_rad;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(test::sample_variance(errors[a]) / s2, 1.0, test::variance_tolerance(kN)) << "angle " << a;
    EXPECT_NEAR(test::sample_mean(errors[a]), 0.0, test::kSigmas * std::sqrt(s2 / kN));
  }
}

TEST(SensorModel, StreamsAreIndependentOfEachOthersSettings) {
  // Switching the gyro on leaves the angles' noise as it was, and the reverse.
  SensorConfig angles;
  angles.attitude_noise_rad = 1e-3;
  SensorConfig rates;
  rates.gyro.noise_density = 5e-4;
  SensorConfig both = angles;
  both.gyro = rates.gyro;
  SensorModel a(angles, 0.004, 12);
  SensorModel r(rates, 0.004, 12);
  SensorModel ar(both, 0.004, 12);
  for (int k = 0; k < 500; ++k) {
    const State ya = a.measure(truth_at(k));
    const State yr = r.measure(truth_at(k));
    const State y = ar.measure(truth_at(k));
    for (int i : {kPhi, kTheta, kPsi}) EXPECT_EQ(y(i), ya(i));
    for (int i : {kP, kQ, kR}) EXPECT_EQ(y(i), yr(i));
  }
}

TEST(SensorModel, IsDeterministicPerSeedAndResetRestartsIt) {
  SensorConfig config;
  config.attitude_noise_rad = 1e-3;
  config.gyro.noise_density = 5e-4;
  config.gyro.bias_random_walk = 1e-3;
  config.latency_s = 0.008;
  SensorModel a(config, 0.004, 5);
  SensorModel b(config, 0.004, 5);
  SensorModel other(config, 0.004, 6);
  std::vector<State> first;
  for (int k = 0; k < 300; ++k) {
    first.push_back(a.measure(truth_at(k)));
    EXPECT_EQ(b.measure(truth_at(k)), first.back());
  }
  EXPECT_NE(other.measure(truth_at(0)), first[0]);
  a.reset();
  for (int k = 0; k < 300; ++k) EXPECT_EQ(a.measure(truth_at(k)), first[k]) << "k " << k;
}

TEST(SensorModel, MeasureAllocatesNothing) {
  SensorConfig config;
  config.attitude_noise_rad = 1e-3;
  config.gyro.noise_density = 5e-4;
  config.latency_s = 0.02;
  SensorModel sensor(config, 0.001, 2);
  State sum = State::Zero();
  test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) sum += sensor.measure(truth_at(k));
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

TEST(CommandDelay, AppliesEachCommandExactlyOneSampleLate) {
  // u_k computed at t_k applies during [t_{k+1}, t_{k+2}); zero torque during [t_0, t_1).
  CommandDelay delay;
  for (int k = 0; k < 10; ++k) {
    const Input computed = k == 4 ? Input(0.5, -0.25, 0.125) : Input::Zero();
    const Input applied = delay.apply(computed);
    EXPECT_EQ(applied, k == 5 ? Input(0.5, -0.25, 0.125) : Input::Zero()) << "k " << k;
  }
}

TEST(CommandDelay, StartsWithTheGivenInitialCommandAndAgainAfterReset) {
  const Input initial(0.1, 0.2, 0.3);
  CommandDelay delay(initial);
  EXPECT_EQ(delay.apply(Input(1.0, 1.0, 1.0)), initial);
  EXPECT_EQ(delay.apply(Input(2.0, 2.0, 2.0)), Input(1.0, 1.0, 1.0));
  delay.reset();
  EXPECT_EQ(delay.apply(Input(3.0, 3.0, 3.0)), initial);
  EXPECT_THROW(CommandDelay(Input(NAN, 0.0, 0.0)), ParameterError);
}

TEST(DelayLine, ZeroSamplesIsTheIdentityAndNegativeIsRejected) {
  DelayLine<double> none(0);
  for (double x : {1.0, -2.0, 3.5}) EXPECT_EQ(none.shift(x), x);
  try {
    DelayLine<double> bad(-1);
    FAIL() << "a negative delay was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "samples");
  }
}

TEST(DelayLine, OutputsTheInputOfNSamplesAgoOverManyWrapArounds) {
  for (long n : {1L, 2L, 5L}) {
    DelayLine<double> hold_first(n);
    DelayLine<double> filled(n, -1.0);
    for (int k = 0; k < 40; ++k) {
      const double x = 10.0 + k;
      EXPECT_EQ(hold_first.shift(x), k >= n ? x - static_cast<double>(n) : 10.0) << "n " << n << " k " << k;
      EXPECT_EQ(filled.shift(x), k >= n ? x - static_cast<double>(n) : -1.0) << "n " << n << " k " << k;
    }
  }
}

}  // namespace
}  // namespace afmpc
