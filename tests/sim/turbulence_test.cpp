// The turbulence torque of sim/turbulence: stationary variance and autocorrelation of the exact
// first-order discretisation, the zero-order hold on its grid, determinism and linearity.
#include "afmpc/sim/turbulence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "noise_statistics.hpp"

namespace afmpc {
namespace {

std::vector<double> axis_of(const TurbulenceTorque& d, int axis) {
  std::vector<double> x;
  x.reserve(d.samples().size());
  for (const Input& s : d.samples()) x.push_back(s(axis));
  return x;
}

/// Bartlett's variance of the lag-m sample autocorrelation of an AR(1) process with coefficient a
/// over n samples: ((1 + a^2)(1 - a^(2m)) / (1 - a^2) - 2 m a^(2m)) / n.
double autocorrelation_sd(double a, int m, std::size_t n) {
  const double a2m = std::pow(a, 2.0 * m);
  return std::sqrt(((1.0 + a * a) * (1.0 - a2m) / (1.0 - a * a) - 2.0 * m * a2m) / static_cast<double>(n));
}

/// Per axis of `d`: the sample variance is intensity^2 within 5 sigma of the variance estimate of
/// an AR(1) process, Var(s^2) = 2 sigma^4 (1 + a^2) / ((1 - a^2) n), and the autocorrelation at
/// each lag m is a^m within 5 sigma of Bartlett's formula, with a = exp(-2 pi f_b h).
void expect_first_order_statistics(const TurbulenceTorque& d, const TurbulenceConfig& config,
                                   std::initializer_list<int> lags) {
  const std::size_t n = d.samples().size();
  const double a = std::exp(-2.0 * std::numbers::pi * config.bandwidth_hz * d.step_s());
  const double variance_tol = test::kSigmas * std::sqrt(2.0 * (1.0 + a * a) / ((1.0 - a * a) * n));
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<double> x = axis_of(d, axis);
    const double s2 = config.intensity_nm(axis) * config.intensity_nm(axis);
    EXPECT_NEAR(test::sample_variance(x) / s2, 1.0, variance_tol) << "axis " << axis;
    for (int m : lags) {
      EXPECT_NEAR(test::sample_autocorrelation(x, m), std::pow(a, m),
                  test::kSigmas * autocorrelation_sd(a, m, n))
          << "axis " << axis << " lag " << m;
    }
  }
}

TEST(TurbulenceTorque, StationaryVarianceAndAutocorrelationMatchIntensityAndBandwidth) {
  // f_b = 5 Hz on a 1 ms grid over 1000 s (1e6 samples): a = exp(-2 pi f_b h) = 0.969; lags 1
  // and one time constant, 1 / (2 pi f_b h) = 32 samples (a^32 = 1/e).
  TurbulenceConfig config;
  config.intensity_nm = Eigen::Vector3d(0.02, 0.05, 0.01);
  config.bandwidth_hz = 5.0;
  const TurbulenceTorque d(config, 1e-3, 1000.0, 4242);
  ASSERT_EQ(d.samples().size(), 1'000'001u);
  EXPECT_EQ(d.correlation(), std::exp(-2.0 * std::numbers::pi * 5.0 * 1e-3));
  expect_first_order_statistics(d, config, {1, 32});
}

TEST(TurbulenceTorque, CorrelationFollowsTheBandwidthAtAWiderBand) {
  // f_b = 50 Hz on a 1 ms grid over 200 s: a = exp(-0.1 pi) = 0.730, far from the 5 Hz case.
  TurbulenceConfig config;
  config.intensity_nm = Eigen::Vector3d(0.1, 0.1, 0.1);
  config.bandwidth_hz = 50.0;
  const TurbulenceTorque d(config, 1e-3, 200.0, 7);
  expect_first_order_statistics(d, config, {1, 3});
}

TEST(TurbulenceTorque, IsAZeroOrderHoldOnItsGridClampedToTheRun) {
  TurbulenceConfig config;
  config.intensity_nm = Eigen::Vector3d(0.05, 0.0, 0.02);
  config.bandwidth_hz = 2.0;
  const double h = 2e-3;
  const TurbulenceTorque d(config, h, 0.5, 1);
  const auto s = d.samples();
  ASSERT_EQ(s.size(), 251u);  // t_0 .. t_250 = 0.5 s
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double t = static_cast<double>(i) * h;
    EXPECT_EQ(d.at(t), s[i]) << "i " << i;
    EXPECT_EQ(d.at(t + 0.999 * h), s[i]) << "i " << i;
  }
  EXPECT_EQ(d.at(0.5), s.back());
  EXPECT_EQ(d.at(3.0), s.back());
  EXPECT_EQ(d.at(-1.0), s.front());
  EXPECT_EQ(d.at(NAN), s.front());
  for (const Input& v : s) EXPECT_EQ(v(1), 0.0) << "an axis without intensity stays exactly zero";
}

TEST(TurbulenceTorque, IsDeterministicPerSeedAndLinearInTheIntensity) {
  // Doubling an axis's intensity doubles its samples exactly (x2 is exact in binary) and changes
  // no other axis: each axis draws its own values of the stream whatever the intensities.
  TurbulenceConfig config;
  config.intensity_nm = Eigen::Vector3d(0.03, 0.01, 0.02);
  config.bandwidth_hz = 3.0;
  TurbulenceConfig doubled = config;
  doubled.intensity_nm(1) *= 2.0;
  TurbulenceConfig off = config;
  off.intensity_nm(0) = 0.0;
  const TurbulenceTorque a(config, 1e-3, 2.0, 55);
  const TurbulenceTorque b(config, 1e-3, 2.0, 55);
  const TurbulenceTorque c(doubled, 1e-3, 2.0, 55);
  const TurbulenceTorque z(off, 1e-3, 2.0, 55);
  const TurbulenceTorque other(config, 1e-3, 2.0, 56);
  EXPECT_NE(other.samples()[10], a.samples()[10]);
  for (std::size_t i = 0; i < a.samples().size(); ++i) {
    const Input& v = a.samples()[i];
    EXPECT_EQ(b.samples()[i], v);
    EXPECT_EQ(c.samples()[i], Input(v(0), 2.0 * v(1), v(2)));
    EXPECT_EQ(z.samples()[i], Input(0.0, v(1), v(2)));
  }
}

TEST(TurbulenceTorque, RejectsBadSettingsNamingTheField) {
  const auto field_of = [](const TurbulenceConfig& c, double h, double duration) -> std::string {
    try {
      const TurbulenceTorque d(c, h, duration, 0);
    } catch (const ParameterError& e) {
      return e.field();
    }
    return "";
  };
  TurbulenceConfig c;
  c.intensity_nm = Eigen::Vector3d(0.1, -0.1, 0.0);
  EXPECT_EQ(field_of(c, 1e-3, 1.0), "intensity_nm");
  c = TurbulenceConfig{};
  c.bandwidth_hz = 0.0;
  EXPECT_EQ(field_of(c, 1e-3, 1.0), "bandwidth_hz");
  c.bandwidth_hz = 600.0;  // above 1 / (2 h) = 500 Hz
  EXPECT_EQ(field_of(c, 1e-3, 1.0), "bandwidth_hz");
  EXPECT_EQ(field_of(TurbulenceConfig{}, 0.0, 1.0), "integration_step_s");
  EXPECT_EQ(field_of(TurbulenceConfig{}, 1e-3, -1.0), "duration_s");
  EXPECT_EQ(field_of(TurbulenceConfig{}, 1e-6, 100.0), "duration_s");  // 1e8 steps
  EXPECT_EQ(field_of(TurbulenceConfig{}, 1e-3, 1.0), "");
}

}  // namespace
}  // namespace afmpc
