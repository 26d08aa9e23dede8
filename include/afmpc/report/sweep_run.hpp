#pragma once
/// Sweep campaigns (docs/scenario-format.md "sweep"): every setting of a scenario's sweep block,
/// each on the same Monte Carlo plant draws, every selected controller; sharded and merged exactly
/// as Monte Carlo campaigns are (monte_carlo_run.hpp).
///
/// Work items. Item i = s D + d is setting s on draw d (D draws per setting); a shard I/K runs the
/// items with i % K == I. Draw d of every setting is make_draw(setting scenario, seed, d): the
/// same plant, disturbance and noise seed for every setting (common random numbers), unless a
/// setting changes the monte_carlo block itself. Results are stored by item index, so the files
/// do not depend on --jobs or on the shard split.
///
/// A setting's scenario is the file read with the caller's overrides and then the setting's
/// assignments as further `--set KEY=VALUE` overrides (scenario_override.hpp), so a sweep key is
/// exactly a --set key, checked by the same reader.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/monte_carlo_run.hpp"
#include "afmpc/report/plot_output.hpp"
#include "afmpc/sim/scenario.hpp"
#include "afmpc/sim/sweep.hpp"

namespace afmpc {

/// The metrics of one run that a sweep records, in this order (kSweepMetricNames):
/// RMSE phi, theta, psi; RMSE after the transient, phi, theta, psi; the RMSE of the attitude error
/// vector sqrt(mean_k ||r - y||^2) = sqrt(sum of the squared channel RMSEs); control effort; the
/// fraction of samples with a channel saturated [rad, rad, 1, N^2 m^2 s, 1].
inline constexpr std::size_t kSweepMetricCount = 9;
using SweepMetrics = std::array<double, kSweepMetricCount>;
inline constexpr std::array<const char*, kSweepMetricCount> kSweepMetricNames = {"rmse_phi",
                                                                                 "rmse_theta",
                                                                                 "rmse_psi",
                                                                                 "rmse_after_transient_phi",
                                                                                 "rmse_after_transient_theta",
                                                                                 "rmse_after_transient_psi",
                                                                                 "rmse_norm",
                                                                                 "control_effort",
                                                                                 "saturation_any"};
inline constexpr std::size_t kRmseNormMetric = 6;

/// Where the scenario comes from: its text, the name messages give it, the caller's overrides.
struct SweepSource {
  std::string yaml_text;
  std::string file;
  std::vector<io::Override> overrides;
};

/// One work item's results: per controller (SweepPartial::controllers order) its metrics.
struct SweepRow {
  long setting = 0;
  long draw = 0;
  std::uint64_t draw_seed = 0;
  std::vector<SweepMetrics> metrics;
};

/// The raw results of one shard (or of a whole campaign when shard_count == 1).
struct SweepPartial {
  std::string scenario_name;
  std::uint64_t scenario_hash = 0;  ///< FNV-1a 64 of the resolved base scenario (effective seeds, draws)
  std::uint64_t seed = 0;           ///< the Monte Carlo base seed
  std::uint64_t random_seed = 0;    ///< the sweep's random seed
  long draws = 0;                   ///< draws per setting
  int shard_index = 0;
  int shard_count = 1;
  std::vector<std::string> keys;         ///< the swept keys (SweepConfig::keys)
  std::size_t grid_keys = 0;             ///< how many of them are grid axes (the first ones)
  std::vector<SweepSetting> settings;    ///< every setting of the campaign (every shard holds all)
  std::vector<std::string> controllers;  ///< labels, in the scenario's order
  std::vector<SweepRow> rows;            ///< this shard's items, ascending item index
};

/// What a sweep runs: the scenario of every setting, checked before anything runs.
struct SweepPlan {
  Scenario base;  ///< the file with the caller's overrides (its sweep block is the sweep)
  long draws = 0;
  std::uint64_t seed = 0;
  std::uint64_t random_seed = 0;
  std::uint64_t scenario_hash = 0;
  std::vector<std::string> controllers;
  std::vector<SweepSetting> settings;
  std::vector<Scenario> scenarios;  ///< per setting
};

/// Reads the scenario and every setting. Draws: options.draws, else monte_carlo.draws, else 1;
/// settings x draws at most 1e9. Throws io::ConfigError when the scenario has no sweep block,
/// when a value does not fit its key (first each grid value and each range's min and max alone,
/// at the value's place in the file: "<file>:<line>:<col>: sweep.grid[0].values[1]: with
/// mpc.horizon.initial = 0: <the reader's message>", then each whole setting), or when a
/// setting changes the controllers' labels; ParameterError for bad options as plan_monte_carlo.
SweepPlan plan_sweep(const SweepSource& source, const MonteCarloOptions& options);

/// Runs the items of shard options.shard_index / options.shard_count (TBB, options.jobs threads).
SweepPartial run_sweep_shard(const SweepPlan& plan, const MonteCarloOptions& options);

/// Combines the partials of shards 0 .. K-1 of one sweep (any order) into one with shard_count 1.
/// Throws io::ConfigError, naming the partial, when they are not the shards of one campaign (hash,
/// seeds, draws, settings, controllers, shard count), a shard is twice or missing, or a partial
/// does not hold exactly its items.
SweepPartial merge_sweep_partials(const std::vector<SweepPartial>& partials);

/// partial-I-of-K.json of a sweep shard (format "afmpc-sweep-partial-v1"; numbers exact).
std::string sweep_partial_json(const SweepPartial& partial);
/// Reads sweep_partial_json; `source` names the file in errors (io::ConfigError).
SweepPartial parse_sweep_partial_json(const std::string& text, const std::string& source);
/// Whether `text` is a sweep partial (its "format"), rather than a Monte Carlo one.
bool is_sweep_partial(const std::string& text);

/// DIR/sweep.csv: one row per (setting, draw, controller): setting, draw, draw_seed, the swept
/// keys' values, controller, the metrics. Needs a complete campaign (shard_count 1).
std::string sweep_rows_csv(const SweepPartial& p);
/// DIR/sweep_summary.csv: one row per (setting, controller): setting, the keys' values,
/// controller, draws, then <metric>_mean and <metric>_p95 (channel_stats over the draws).
std::string sweep_summary_csv(const SweepPartial& p);

/// The figure of a sweep of one key (rmse_norm mean and p95 against its value, per controller:
/// sweep_rmse_norm.svg) or of a grid of two keys and no random block (a heat map of the mean
/// rmse_norm per controller: sweep_heatmap.svg); none for other sweeps.
std::optional<PlotScript> sweep_plot(const SweepPartial& complete);

}  // namespace afmpc
