// The seeded Gaussian streams of sim/gaussian_noise: their distribution, whiteness, determinism
// and the separation of streams by tag.
#include "afmpc/sim/gaussian_noise.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "afmpc/sim/monte_carlo.hpp"
#include "noise_statistics.hpp"

namespace afmpc {
namespace {

std::vector<double> draws(GaussianStream& s, std::size_t n) {
  std::vector<double> x(n);
  for (double& v : x) v = s.next();
  return x;
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(GaussianStream, HasMeanZeroAndUnitVarianceWithin5Sigma) {
  constexpr std::size_t kN = 200'000;
  GaussianStream s(stream_seed(7, noise_stream::kGyroWhiteNoise));
  const std::vector<double> x = draws(s, kN);
  EXPECT_NEAR(test::sample_mean(x), 0.0, test::kSigmas / std::sqrt(double(kN)));
  EXPECT_NEAR(test::sample_variance(x), 1.0, test::variance_tolerance(kN));
}

TEST(GaussianStream, PassesAChiSquareTestAgainstTheNormalDistribution) {
  // 14 bins with edges -3, -2.5, ..., 3; expected counts from the normal CDF (all > 270 for
  // n = 2e5, so the chi-square approximation holds). Bound: the 5-sigma quantile of chi-square
  // with 13 degrees of freedom by Wilson-Hilferty, df (1 - 2/(9 df) + 5 sqrt(2/(9 df)))^3 = 57.
  constexpr std::size_t kN = 200'000;
  constexpr int kBins = 14;
  GaussianStream s(stream_seed(11, noise_stream::kTurbulence));
  std::array<double, kBins> observed{};
  for (std::size_t i = 0; i < kN; ++i) {
    const double x = s.next();
    const int bin = x < -3.0 ? 0 : x >= 3.0 ? kBins - 1 : 1 + static_cast<int>(std::floor((x + 3.0) / 0.5));
    observed[bin] += 1.0;
  }
  double chi2 = 0.0;
  for (int b = 0; b < kBins; ++b) {
    const double lo = b == 0 ? -INFINITY : -3.0 + 0.5 * (b - 1);
    const double hi = b == kBins - 1 ? INFINITY : -3.0 + 0.5 * b;
    const double expected = kN * (normal_cdf(hi) - normal_cdf(lo));
    chi2 += (observed[b] - expected) * (observed[b] - expected) / expected;
  }
  const double df = kBins - 1;
  const double bound = df * std::pow(1.0 - 2.0 / (9.0 * df) + 5.0 * std::sqrt(2.0 / (9.0 * df)), 3.0);
  EXPECT_LT(chi2, bound);
}

TEST(GaussianStream, IsWhiteAtLagOneWithin5Sigma) {
  // For independent values the lag-1 sample autocorrelation has standard deviation 1/sqrt(n);
  // both values of a Box-Muller pair are covered (lag 1 pairs n1 with n2 and n2 with the next n1).
  constexpr std::size_t kN = 200'000;
  GaussianStream s(stream_seed(3, noise_stream::kAttitudeNoise));
  const std::vector<double> x = draws(s, kN);
  EXPECT_NEAR(test::sample_autocorrelation(x, 1), 0.0, test::kSigmas / std::sqrt(double(kN)));
  EXPECT_NEAR(test::sample_autocorrelation(x, 2), 0.0, test::kSigmas / std::sqrt(double(kN)));
}

TEST(GaussianStream, RepeatsItsSequenceForASeedAndAfterReset) {
  GaussianStream a(42);
  GaussianStream b(42);
  const std::vector<double> first = draws(a, 101);  // odd: reset must drop the spare value
  EXPECT_EQ(draws(b, 101), first);
  a.reset();
  EXPECT_EQ(draws(a, 101), first);
  GaussianStream other(43);
  EXPECT_NE(draws(other, 101), first);
}

TEST(GaussianStream, UsesTheProjectsUniformsInBoxMullerOrder) {
  // The first pair, recomputed from the generator's raw output.
  std::mt19937_64 g(5);
  const double u1 = 1.0 - unit_uniform(g());
  const double u2 = unit_uniform(g());
  const double r = std::sqrt(-2.0 * std::log(u1));
  GaussianStream s(5);
  EXPECT_EQ(s.next(), r * std::cos(2.0 * std::numbers::pi * u2));
  EXPECT_EQ(s.next(), r * std::sin(2.0 * std::numbers::pi * u2));
}

TEST(StreamSeed, SeparatesTheSourcesAndTheScenarioSeeds) {
  const std::array<std::uint64_t, 4> tags = {noise_stream::kGyroWhiteNoise, noise_stream::kGyroBiasWalk,
                                             noise_stream::kAttitudeNoise, noise_stream::kTurbulence};
  for (std::size_t i = 0; i < tags.size(); ++i) {
    EXPECT_GE(tags[i], std::uint64_t{1} << 48) << "a tag is far above any Monte Carlo draw index";
    for (std::size_t j = i + 1; j < tags.size(); ++j) {
      EXPECT_NE(tags[i], tags[j]);
      EXPECT_NE(stream_seed(9, tags[i]), stream_seed(9, tags[j]));
    }
    EXPECT_NE(stream_seed(9, tags[i]), stream_seed(10, tags[i]));
    EXPECT_EQ(stream_seed(9, tags[i]), draw_seed(9, tags[i]));
  }
}

}  // namespace
}  // namespace afmpc
