// The gyro model of sim/gyro_model: the white noise's variance at the controller rate, the bias
// random walk's variance growth, the constant bias, determinism and stream independence.
#include "afmpc/sim/gyro_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "noise_statistics.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kDensity = 8.7266e-4;  // [rad/s/sqrt(Hz)], PX4's SITL IMU (0.05 deg/s/sqrt(Hz))

/// The noise of `n` measurements of a true rate, axis by axis.
std::array<std::vector<double>, 3> measured_errors(GyroModel& gyro, std::size_t n) {
  const Eigen::Vector3d truth(0.3, -0.2, 1.5);
  std::array<std::vector<double>, 3> e;
  for (auto& axis : e) axis.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d m = gyro.measure(truth);
    for (int a = 0; a < 3; ++a) e[a].push_back(m(a) - truth(a));
  }
  return e;
}

TEST(GyroModel, SampleVarianceIsDensitySquaredOverTheSamplePeriodAtTwoRates) {
  // sigma^2 = noise_density^2 / ts: at 1 kHz four times the variance at 250 Hz.
  constexpr std::size_t kN = 100'000;
  GyroConfig config;
  config.noise_density = kDensity;
  for (double ts : {1.0 / 250.0, 1.0 / 1000.0}) {
    GyroModel gyro(config, ts, 2024);
    const auto errors = measured_errors(gyro, kN);
    const double expected = kDensity * kDensity / ts;
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(test::sample_variance(errors[a]) / expected, 1.0, test::variance_tolerance(kN))
          << "ts " << ts << " axis " << a;
      EXPECT_NEAR(test::sample_mean(errors[a]), 0.0, test::kSigmas * std::sqrt(expected / kN));
      EXPECT_NEAR(test::sample_autocorrelation(errors[a], 1), 0.0, test::kSigmas / std::sqrt(double(kN)));
    }
  }
}

TEST(GyroModel, ConstantBiasIsAddedToEverySample) {
  GyroConfig config;
  config.bias = Eigen::Vector3d(0.01, -0.02, 0.005);
  GyroModel gyro(config, 0.004, 1);
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d truth(0.1 * k, -0.3, 2.0);
    EXPECT_EQ(gyro.measure(truth), truth + config.bias);
  }
}

TEST(GyroModel, BiasRandomWalkIncrementsHaveVarianceDensitySquaredTimesTs) {
  // With no white noise and a zero true rate the measurement is b_k; the increments
  // b_{k+1} - b_k are independent N(0, rw^2 ts).
  constexpr std::size_t kN = 100'000;
  const double ts = 0.002, rw = 3.88e-5;
  GyroConfig config;
  config.bias_random_walk = rw;
  GyroModel gyro(config, ts, 99);
  std::array<std::vector<double>, 3> increments;
  Eigen::Vector3d previous = gyro.measure(Eigen::Vector3d::Zero());
  EXPECT_EQ(previous, Eigen::Vector3d::Zero()) << "b_0 = bias = 0";
  for (std::size_t k = 0; k < kN; ++k) {
    const Eigen::Vector3d b = gyro.measure(Eigen::Vector3d::Zero());
    for (int a = 0; a < 3; ++a) increments[a].push_back(b(a) - previous(a));
    previous = b;
  }
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(test::sample_variance(increments[a]) / (rw * rw * ts), 1.0, test::variance_tolerance(kN));
}

TEST(GyroModel, BiasVarianceGrowsLinearlyInTimeAcrossSeeds) {
  // Var(b_k - b_0) = rw^2 k ts, over M independent gyros (seeds 0 .. M-1); 5-sigma relative
  // bound of a variance from M Gaussian values about a known mean 0: 5 sqrt(2 / M).
  constexpr int kSeeds = 4000;
  constexpr int kSteps = 100;
  const double ts = 0.01, rw = 0.02;
  GyroConfig config;
  config.bias = Eigen::Vector3d(0.1, 0.0, -0.1);
  config.bias_random_walk = rw;
  std::array<double, 2> sum_sq{};  // at k = 25 and k = 100, over the three axes
  for (int seed = 0; seed < kSeeds; ++seed) {
    GyroModel gyro(config, ts, static_cast<std::uint64_t>(seed));
    for (int k = 1; k <= kSteps; ++k) {
      (void)gyro.measure(Eigen::Vector3d::Zero());
      if (k == 25 || k == kSteps) sum_sq[k == 25 ? 0 : 1] += (gyro.bias() - config.bias).squaredNorm();
    }
  }
  const double tolerance = test::kSigmas * std::sqrt(2.0 / (3.0 * kSeeds));
  EXPECT_NEAR(sum_sq[0] / (3.0 * kSeeds) / (rw * rw * 25 * ts), 1.0, tolerance);
  EXPECT_NEAR(sum_sq[1] / (3.0 * kSeeds) / (rw * rw * kSteps * ts), 1.0, tolerance);
}

TEST(GyroModel, PerfectGyroReturnsTheTrueRateBitForBit) {
  GyroModel gyro(GyroConfig{}, 0.004, 5);
  EXPECT_TRUE(GyroConfig{}.ideal());
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.1, -0.0, 3.0), Eigen::Vector3d(-1e-300, 7.0, 0.0)}) {
    const Eigen::Vector3d m = gyro.measure(w);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(std::signbit(m(a)), std::signbit(w(a)));
    EXPECT_EQ(m, w);
  }
}

TEST(GyroModel, IsDeterministicPerSeedAndResetRestartsIt) {
  GyroConfig config;
  config.noise_density = kDensity;
  config.bias_random_walk = 1e-3;
  config.bias = Eigen::Vector3d(0.01, 0.0, 0.0);
  GyroModel a(config, 0.001, 77);
  GyroModel b(config, 0.001, 77);
  GyroModel other(config, 0.001, 78);
  const auto first = measured_errors(a, 500);
  EXPECT_EQ(measured_errors(b, 500), first);
  EXPECT_NE(measured_errors(other, 500), first);
  a.reset();
  EXPECT_EQ(a.bias(), config.bias);
  EXPECT_EQ(measured_errors(a, 500), first);
}

TEST(GyroModel, WhiteNoiseDrawsDoNotDependOnTheBiasWalk) {
  // The two terms draw from separate streams: switching the walk on leaves the white noise as it
  // was (the measurement minus the bias of the same sample, up to the rounding of that sum).
  GyroConfig white;
  white.noise_density = kDensity;
  GyroConfig both = white;
  both.bias_random_walk = 1e-3;
  GyroModel a(white, 0.004, 3);
  GyroModel b(both, 0.004, 3);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d bias = b.bias();
    const Eigen::Vector3d noise_b = b.measure(Eigen::Vector3d::Zero()) - bias;
    const Eigen::Vector3d noise_a = a.measure(Eigen::Vector3d::Zero());
    EXPECT_LE((noise_b - noise_a).lpNorm<Eigen::Infinity>(), 1e-16) << "k " << k;
  }
}

TEST(GyroModel, MeasureAllocatesNothing) {
  GyroConfig config;
  config.noise_density = kDensity;
  config.bias_random_walk = 1e-4;
  GyroModel gyro(config, 0.001, 1);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) sum += gyro.measure(Eigen::Vector3d::Zero());
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(sum.allFinite());
}

TEST(GyroModel, RejectsValuesOutsideTheirRangesNamingTheField) {
  const auto field_of = [](const GyroConfig& c, double ts) -> std::string {
    try {
      GyroModel gyro(c, ts, 0);
    } catch (const ParameterError& e) {
      return e.field();
    }
    return "";
  };
  GyroConfig c;
  c.noise_density = -1e-4;
  EXPECT_EQ(field_of(c, 0.004), "noise_density");
  c = GyroConfig{};
  c.bias = Eigen::Vector3d(0.0, 2.0, 0.0);  // 2 rad/s: a bias in deg/s by mistake
  EXPECT_EQ(field_of(c, 0.004), "bias");
  c = GyroConfig{};
  c.bias_random_walk = NAN;
  EXPECT_EQ(field_of(c, 0.004), "bias_random_walk");
  EXPECT_EQ(field_of(GyroConfig{}, 0.0), "sample_time_s");
  EXPECT_EQ(field_of(GyroConfig{}, 0.004), "");
}

}  // namespace
}  // namespace afmpc
