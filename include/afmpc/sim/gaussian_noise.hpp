#pragma once
/// Seeded standard Gaussian noise for the sensor and turbulence models, reproducible per seed.
///
/// Streams. Every noise source draws from its own std::mt19937_64 seeded with
///   stream_seed(S, id) = draw_seed(S, id) = splitmix64(S ^ (id * 0x9E3779B97F4A7C15))
/// (sim/monte_carlo.hpp), where S is the scenario (or Monte Carlo draw) seed and id the source's
/// fixed tag (`noise_stream`). Adding a source, or changing the settings of one, leaves the draws
/// of every other unchanged. The tags are ASCII names read as integers (all >= 2^48), far above
/// any Monte Carlo draw index (< 1e7), so a stream never shares its generator with a draw.
///
/// Gaussian values. Box-Muller (G. E. P. Box, M. E. Muller, Ann. Math. Statist. 29(2), 1958,
/// doi:10.1214/aoms/1177706645) on two uniforms of the project's form (monte_carlo.hpp),
///   u1 = 1 - (g() >> 11) 2^-53 in (0, 1],   u2 = (g() >> 11) 2^-53 in [0, 1),
///   n1 = sqrt(-2 ln u1) cos(2 pi u2),        n2 = sqrt(-2 ln u1) sin(2 pi u2),
/// two independent N(0, 1) values, returned in that order (u1 > 0, so every value is finite:
/// |n| <= sqrt(-2 ln 2^-53) ~ 8.6). std::normal_distribution is never used: its algorithm differs
/// between standard libraries. The values are bit-for-bit the same wherever std::log, std::cos
/// and std::sin round alike (glibc's are correctly rounded in practice); elsewhere they may
/// differ in the last bit.
#include <cstddef>
#include <cstdint>
#include <random>

namespace afmpc {

/// The tag of a noise stream: a name of up to eight ASCII characters read big-endian as an integer.
template <std::size_t N>
consteval std::uint64_t stream_tag(const char (&name)[N]) {
  static_assert(N >= 2 && N <= 9, "a stream tag has 1 to 8 characters");
  std::uint64_t tag = 0;
  for (std::size_t i = 0; i + 1 < N; ++i) tag = (tag << 8) | static_cast<unsigned char>(name[i]);
  return tag;
}

/// The fixed tags of the noise sources (never change one: it changes that source's draws).
namespace noise_stream {
inline constexpr std::uint64_t kGyroWhiteNoise = stream_tag("gyro-wn");  ///< gyro white noise n_k
inline constexpr std::uint64_t kGyroBiasWalk = stream_tag("gyro-rw");    ///< gyro bias walk n'_k
inline constexpr std::uint64_t kAttitudeNoise = stream_tag("attitude");  ///< attitude estimate noise
inline constexpr std::uint64_t kTurbulence = stream_tag("turbulnc");     ///< turbulence torque
}  // namespace noise_stream

/// The seed of stream `tag` for scenario seed `seed`: draw_seed(seed, tag).
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t tag);

/// A sequence of independent N(0, 1) values (Box-Muller above) from std::mt19937_64(seed).
/// Holds its generator in place: next() and reset() allocate nothing.
class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed);

  /// The next N(0, 1) value.
  double next() noexcept;
  /// Back to the first value of the sequence.
  void reset() noexcept;
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }

 private:
  std::uint64_t seed_;
  std::mt19937_64 generator_;
  double spare_ = 0.0;  ///< n2 of the last pair, returned by the next call
  bool has_spare_ = false;
};

}  // namespace afmpc
