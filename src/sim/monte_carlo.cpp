#include "afmpc/sim/monte_carlo.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/ranges.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {
namespace {

/// min and max finite, min <= max, and both within [lo, hi] (`allowed` says it in words; a
/// scale factor that is not > 0 says that).
void validate_range(const std::string& name, const UniformRange& r, double lo, double hi,
                    const std::string& allowed) {
  if (!std::isfinite(r.min)) throw ParameterError(name + ".min", "finite", "got " + format_number(r.min));
  if (!std::isfinite(r.max)) throw ParameterError(name + ".max", "finite", "got " + format_number(r.max));
  if (lo > 0.0 && r.min <= 0.0) {
    throw ParameterError(name + ".min", "> 0 (a scale factor)", "got " + format_number(r.min));
  }
  if (!(r.min >= lo && r.min <= hi))
    throw ParameterError(name + ".min", allowed, "got " + format_number(r.min));
  if (r.max < r.min) {
    throw ParameterError(name + ".max", ">= min (" + format_number(r.min) + ")",
                         "got " + format_number(r.max));
  }
  if (!(r.max <= hi)) throw ParameterError(name + ".max", allowed, "got " + format_number(r.max));
}

// A plant scale beyond [1/100, 100] is another vehicle, not an uncertainty of this one.
constexpr double kSmallestScale = 0.01;
constexpr double kLargestScale = 100.0;
const char* const kScaleAllowed = "in [0.01, 100] (a scale factor; beyond it is another vehicle)";

double in_range(double u, double min, double max) { return min + u * (max - min); }

}  // namespace

bool MonteCarloConfig::empty() const {
  return draws == 0 && !inertia_scale && !mass_scale && !thrust_coefficient_scale &&
         !disturbance_amplitude_scale && !disturbance_phase_rad && !initial_state;
}

void MonteCarloConfig::validate() const {
  if (draws < 0 || draws > kMaxDraws) {
    throw ParameterError("draws", "1 .. 10000000", "got " + std::to_string(draws));
  }
  if (inertia_scale)
    validate_range("inertia_scale", *inertia_scale, kSmallestScale, kLargestScale, kScaleAllowed);
  if (mass_scale) validate_range("mass_scale", *mass_scale, kSmallestScale, kLargestScale, kScaleAllowed);
  if (thrust_coefficient_scale) {
    validate_range("thrust_coefficient_scale", *thrust_coefficient_scale, kSmallestScale, kLargestScale,
                   kScaleAllowed);
  }
  if (disturbance_amplitude_scale) {
    validate_range("disturbance_amplitude_scale", *disturbance_amplitude_scale,
                   std::numeric_limits<double>::min(), kLargestScale, "in (0, 100] (a scale factor)");
  }
  if (disturbance_phase_rad) {
    validate_range("disturbance_phase_rad", *disturbance_phase_rad, -ranges::kPhaseLimit, ranges::kPhaseLimit,
                   "in [-2 pi, 2 pi] rad (a phase is defined modulo 2 pi)");
  }
  if (initial_state) {
    ranges::check_state("initial_state.min", initial_state->min);
    ranges::check_state("initial_state.max", initial_state->max);
    for (int i = 0; i < kStateDim; ++i) {
      const double lo = initial_state->min(i);
      const double hi = initial_state->max(i);
      if (hi < lo) {
        throw ParameterError(
            "initial_state.max", ">= min in every entry",
            "entry " + std::to_string(i) + " is " + format_number(hi) + " < " + format_number(lo));
      }
    }
  }
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t draw_seed(std::uint64_t base_seed, std::uint64_t index) {
  return splitmix64(base_seed ^ (index * 0x9E3779B97F4A7C15ull));
}

double unit_uniform(std::uint64_t generator_output) {
  return static_cast<double>(generator_output >> 11) * 0x1.0p-53;
}

MonteCarloDraw make_draw(const MonteCarloConfig& config, std::uint64_t base_seed, long index,
                         const State& initial_state) {
  MonteCarloDraw draw;
  draw.index = index;
  draw.seed = draw_seed(base_seed, static_cast<std::uint64_t>(index));
  std::mt19937_64 generator(draw.seed);
  // Always 13 uniforms in this order, so each range's draws do not depend on the others being set
  // (the 13th, k_T, came last so that the draws of the first twelve did not change).
  double u[13];
  for (double& value : u) value = unit_uniform(generator());
  if (const auto& r = config.inertia_scale) {
    for (int a = 0; a < 3; ++a) draw.inertia_scale(a) = in_range(u[a], r->min, r->max);
  }
  if (const auto& r = config.mass_scale) draw.mass_scale = in_range(u[3], r->min, r->max);
  if (const auto& r = config.disturbance_amplitude_scale) {
    draw.disturbance_amplitude_scale = in_range(u[4], r->min, r->max);
  }
  if (const auto& r = config.disturbance_phase_rad)
    draw.disturbance_phase_rad = in_range(u[5], r->min, r->max);
  if (const auto& r = config.thrust_coefficient_scale)
    draw.thrust_coefficient_scale = in_range(u[12], r->min, r->max);
  draw.initial_state = initial_state;
  if (const auto& r = config.initial_state) {
    for (int i = 0; i < kStateDim; ++i) draw.initial_state(i) = in_range(u[6 + i], r->min(i), r->max(i));
  }
  return draw;
}

MonteCarloDraw make_draw(const Scenario& scenario, std::uint64_t base_seed, long index) {
  return make_draw(scenario.monte_carlo, base_seed, index, scenario.initial_state);
}

Scenario apply_draw(const Scenario& base, const MonteCarloDraw& draw) {
  Scenario s = base;
  s.plant.inertia_xx *= draw.inertia_scale(0);
  s.plant.inertia_yy *= draw.inertia_scale(1);
  s.plant.inertia_zz *= draw.inertia_scale(2);
  s.plant.mass_kg *= draw.mass_scale;
  s.plant.thrust_coefficient *= draw.thrust_coefficient_scale;
  for (ScalarSignal& channel : s.disturbance.channels) {
    for (SignalTerm& t : channel.terms) {
      const double k = draw.disturbance_amplitude_scale;
      t.value *= k;
      t.before *= k;
      t.amplitude *= k;
      t.offset *= k;
      if (t.kind == SignalTerm::Kind::sine) t.phase_rad += draw.disturbance_phase_rad;
    }
  }
  s.initial_state = draw.initial_state;
  s.seed = draw.seed;  // the draw's own sensor-noise and turbulence streams (flight-realistic runs)
  return s;
}

}  // namespace afmpc
