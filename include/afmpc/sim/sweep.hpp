#pragma once
/// Parameter sweeps (docs/scenario-format.md "sweep"): the settings a campaign varies by dotted
/// key path, the same paths `--set` takes, as a grid of listed values and seeded random draws.
///
/// Settings. With grid axes A_0 .. A_{m-1} (n_a values each) and a random block of c draws (c = 1
/// without one), there are S = n_0 n_1 ... n_{m-1} c settings. Setting s has the grid point
/// g = s / c (mixed radix, A_0 slowest: A_{m-1}'s value index is g % n_{m-1}) and random draw
/// r = s % c.
///
/// Randomness. Setting s draws its random values from its own generator
///   std::mt19937_64 gen(draw_seed(splitmix64(random_seed ^ kSweepSeedSalt), s)),
/// one uniform u = unit_uniform(gen()) per range, in the block's order (monte_carlo.hpp), so a
/// setting depends only on (seed, s): not on the shard, the thread or the number of settings. The
/// salt keeps setting s's values apart from Monte Carlo draw s's (same base seed). A value is
/// min + u (max - min), or min exp(u ln(max / min)) with `log`, then rounded to the nearest
/// integer with `integer`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace afmpc {

/// One grid axis: a key path and the values it takes, as YAML text ("12", "zoh", "[1, 1, 1]").
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
  std::vector<std::string> value_locations;  ///< "file:line:col" of each value (for messages)
};

/// One randomly drawn key: a number in [min, max].
struct SweepRange {
  std::string key;
  double min = 0.0;
  double max = 0.0;
  bool log = false;      ///< uniform in ln x (min > 0): for weights spanning decades
  bool integer = false;  ///< rounded to the nearest integer (a horizon, a count)
  std::string location;  ///< "file:line:col" of the range (for messages)
};

/// The scenario's `sweep:` block.
struct SweepConfig {
  static constexpr long kMaxSettings = 100'000;
  static constexpr std::uint64_t kSweepSeedSalt = 0x5EEDC0DE5EEDC0DEull;
  std::vector<SweepAxis> grid;
  long random_count = 0;  ///< random draws per grid point, 1 .. kMaxSettings; 0: no random block
  std::optional<std::uint64_t> random_seed;  ///< default: the scenario's seed
  std::vector<SweepRange> random;

  /// True when the scenario has no sweep block.
  [[nodiscard]] bool empty() const { return grid.empty() && random_count == 0; }
  /// S above (1 for an empty block).
  [[nodiscard]] long setting_count() const;
  /// The swept keys: the grid's, then the random block's, in the file's order.
  [[nodiscard]] std::vector<std::string> keys() const;
  /// Throws ParameterError with the field relative to the block ("grid[1].values",
  /// "random.ranges[0].max", "grid"): a grid axis without values, a key swept twice, a random
  /// block without ranges or without count, min > max, log with min <= 0, an integer range holding
  /// no integer, more than kMaxSettings settings.
  void validate() const;
};

/// A key and the value (YAML text) one setting gives it.
struct SweepAssignment {
  std::string key;
  std::string value;
};
/// One setting: a value for every swept key, in keys() order.
using SweepSetting = std::vector<SweepAssignment>;

/// Setting `index` (0 .. setting_count()-1) of `config`, with random values from `random_seed`.
SweepSetting make_setting(const SweepConfig& config, std::uint64_t random_seed, long index);

/// The value of range `range` for the uniform `u` in [0, 1), as YAML text (shortest round-trip
/// decimal, or an integer).
std::string sweep_value(const SweepRange& range, double u);

}  // namespace afmpc
