#include "afmpc/sim/gaussian_noise.hpp"

#include <cmath>
#include <numbers>

#include "afmpc/sim/monte_carlo.hpp"

namespace afmpc {

static_assert(stream_tag("gyro-wn") == 0x6779726f2d776eull, "a tag reads its characters big-endian");

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t tag) { return draw_seed(seed, tag); }

GaussianStream::GaussianStream(std::uint64_t seed) : seed_(seed), generator_(seed) {}

double GaussianStream::next() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - unit_uniform(generator_());  // (0, 1]: ln u1 is finite
  const double u2 = unit_uniform(generator_());
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

void GaussianStream::reset() noexcept {
  generator_.seed(seed_);
  has_spare_ = false;
  spare_ = 0.0;
}

}  // namespace afmpc
