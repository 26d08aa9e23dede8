#pragma once
/// Monte Carlo draws of a scenario (docs/experiments.md E4): what may vary, and the
/// project's own seeded generator that draws it.
///
/// Randomness. Draw i of a campaign with base seed S uses its own generator
///   std::mt19937_64 g(draw_seed(S, i)),  draw_seed(S, i) = splitmix64(S ^ (i * 0x9E3779B97F4A7C15)),
/// so its parameters depend only on (S, i): not on the draw count, the shard or the thread.
/// A uniform in [0, 1) is (g() >> 11) * 2^-53 (the top 53 bits as the mantissa); a value in
/// [min, max] is min + u (max - min). std::uniform_real_distribution is never used (its output
/// differs between standard libraries). Every draw consumes the same 12 uniforms in a fixed
/// order (Jxx, Jyy, Jzz, mass, disturbance amplitude, disturbance phase, the 6 initial-state
/// components) whether or not the range is set, so adding a range does not change the others.
#include <cstdint>
#include <optional>

#include "afmpc/model/types.hpp"

namespace afmpc {

struct Scenario;

/// A closed interval [min, max] drawn uniformly.
struct UniformRange {
  double min = 1.0;
  double max = 1.0;
  friend bool operator==(const UniformRange&, const UniformRange&) = default;
};

/// Per-component interval of the initial state [phi, p, theta, q, psi, r].
struct StateRange {
  State min = State::Zero();
  State max = State::Zero();
  friend bool operator==(const StateRange& a, const StateRange& b) {
    return a.min == b.min && a.max == b.max;
  }
};

/// The scenario's `monte_carlo:` block. Each range is optional: an unset range keeps the
/// scenario's value for every draw.
struct MonteCarloConfig {
  static constexpr long kMaxDraws = 10'000'000;
  long draws = 0;  ///< number of draws, 1 .. 1e7; 0 = not given in the file (the CLI must give --draws)
  /// Plant inertia: Jxx, Jyy, Jzz each multiplied by its own draw in [min, max] (in [0.01, 100]). The
  /// controllers keep the nominal values.
  std::optional<UniformRange> inertia_scale;
  std::optional<UniformRange> mass_scale;  ///< plant mass multiplied by a draw in [min, max] (in [0.01, 100])
  /// Plant rotor thrust coefficient k_T multiplied by a draw in [min, max] (in [0.01, 100]): the
  /// rotors of a flight-realistic vehicle make more or less thrust and torque than believed.
  std::optional<UniformRange> thrust_coefficient_scale;
  /// The whole disturbance signal multiplied by a draw in [min, max] (in (0, 100]): every constant's
  /// value, step's value and before, sine's amplitude and offset.
  std::optional<UniformRange> disturbance_amplitude_scale;
  std::optional<UniformRange> disturbance_phase_rad;  ///< added to every sine term's phase [rad]
  std::optional<StateRange> initial_state;            ///< replaces the initial state, per component

  /// True when nothing is set (no draw count, no range): the scenario has no Monte Carlo block.
  [[nodiscard]] bool empty() const;
  /// Throws ParameterError with the field relative to the block: "draws", "inertia_scale.min",
  /// "initial_state.max" (finite, min <= max, plant scales in [0.01, 100], the disturbance scale in
  /// (0, 100], phases in [-2 pi, 2 pi], the state within ranges::check_state).
  void validate() const;
};

/// The parameters of one draw (multipliers are 1 and offsets 0 for unset ranges).
struct MonteCarloDraw {
  long index = 0;
  std::uint64_t seed = 0;                                   ///< draw_seed(base seed, index)
  Eigen::Vector3d inertia_scale = Eigen::Vector3d::Ones();  ///< (Jxx, Jyy, Jzz) multipliers
  double mass_scale = 1.0;
  double thrust_coefficient_scale = 1.0;
  double disturbance_amplitude_scale = 1.0;
  double disturbance_phase_rad = 0.0;
  State initial_state = State::Zero();  ///< the scenario's initial state when the range is unset
};

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijection of the 64-bit integers.
std::uint64_t splitmix64(std::uint64_t x);

/// The seed of draw `index`: splitmix64(base_seed ^ (index * 0x9E3779B97F4A7C15)).
std::uint64_t draw_seed(std::uint64_t base_seed, std::uint64_t index);

/// (g() >> 11) * 2^-53, in [0, 1).
double unit_uniform(std::uint64_t generator_output);

/// Draw `index` of `config` with base seed `base_seed`; `initial_state` is the scenario's, kept
/// when the state range is unset.
MonteCarloDraw make_draw(const MonteCarloConfig& config, std::uint64_t base_seed, long index,
                         const State& initial_state);
/// The same with the scenario's monte_carlo block and initial state.
MonteCarloDraw make_draw(const Scenario& scenario, std::uint64_t base_seed, long index);

/// The scenario of one draw: `base` with the plant's inertia and mass scaled, the disturbance
/// scaled and phase-shifted, the initial state replaced and the seed set to the draw's (so a
/// flight-realistic draw has its own sensor noise and turbulence). Nominal parameters (what the
/// controllers are designed on), reference and controllers are unchanged.
Scenario apply_draw(const Scenario& base, const MonteCarloDraw& draw);

}  // namespace afmpc
