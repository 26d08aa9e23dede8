#pragma once
// Sample statistics for the noise tests, and the tolerances that go with them.
//
// Every statistical assertion of the sim tests uses a fixed seed and a 5-sigma bound of the
// estimator's sampling distribution for the sample size at hand (a false alarm has probability
// ~6e-7 per assertion if the model is right; with a fixed seed the outcome is deterministic).
#include <cmath>
#include <cstddef>
#include <vector>

namespace afmpc::test {

inline constexpr double kSigmas = 5.0;

inline double sample_mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

/// The unbiased sample variance.
inline double sample_variance(const std::vector<double>& x) {
  const double mean = sample_mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(x.size() - 1);
}

/// The sample autocorrelation at `lag`: sum (x_i - m)(x_{i+lag} - m) / sum (x_i - m)^2.
inline double sample_autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const double mean = sample_mean(x);
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - mean) * (x[i] - mean);
    if (i + lag < x.size()) num += (x[i] - mean) * (x[i + lag] - mean);
  }
  return num / den;
}

/// 5 sigma of the relative error of the sample variance of n independent Gaussian values:
/// Var(s^2) = 2 sigma^4 / (n - 1).
inline double variance_tolerance(std::size_t n) {
  return kSigmas * std::sqrt(2.0 / static_cast<double>(n - 1));
}

}  // namespace afmpc::test
