#pragma once
/// Monte Carlo campaigns of a scenario (docs/experiments.md E4): every selected controller on every draw,
/// in parallel, sharded for clusters, merged back, summarised.
///
/// Results are stored by draw index, so they do not depend on the number of threads or on the
/// sharding: a single run, any --jobs, and the merge of all shards give bit-identical summaries.
///
/// Statistics of one RMSE channel over the n draws (summed in draw-index order):
///   mean = (1/n) sum x_i;  std = sqrt( sum (x_i - mean)^2 / (n - 1) ) (sample std; 0 when n = 1);
///   p95 = nearest rank: the ceil(0.95 n)-th smallest value (n = 200: the 190th); min, max.
#include <array>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "afmpc/model/types.hpp"
#include "afmpc/sim/monte_carlo.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

/// What to run. Unset values come from the scenario.
struct MonteCarloOptions {
  long draws = 0;           ///< 0: the scenario's monte_carlo.draws (then it must be set)
  bool seed_given = false;  ///< use `seed` instead of the scenario's seed
  std::uint64_t seed = 0;
  int jobs = 0;         ///< worker threads; 0: every core
  int shard_index = 0;  ///< run only the draws with index % shard_count == shard_index
  int shard_count = 1;
  std::vector<std::string> controllers;  ///< labels to run (all when empty), in the scenario's order
  /// Called after each draw with (draws done, draws of this shard); never concurrently.
  std::function<void(long, long)> progress;
};

/// One draw: its parameters and each controller's RMSE (phi, theta, psi) [rad], in the order
/// of MonteCarloPartial::controllers.
struct DrawResult {
  MonteCarloDraw draw;
  std::vector<Output> rmse;
};

/// The raw results of one shard (or of a whole campaign when shard_count == 1).
struct MonteCarloPartial {
  std::string scenario_name;
  std::uint64_t scenario_hash = 0;  ///< FNV-1a 64 of the resolved scenario (effective seed and draws)
  std::uint64_t seed = 0;
  long draws = 0;  ///< draws of the whole campaign
  int shard_index = 0;
  int shard_count = 1;
  std::vector<std::string> controllers;
  std::vector<DrawResult> results;  ///< ascending draw index
};

struct ChannelStats {
  double mean = 0.0;
  double p95 = 0.0;
  double min = 0.0;
  double max = 0.0;
  double std = 0.0;
};

/// The statistics above of `values` (in the given order for the sums). Throws
/// ParameterError("values", ...) when empty.
ChannelStats channel_stats(const std::vector<double>& values);

struct ControllerMonteCarlo {
  std::string label;
  std::array<ChannelStats, 3> rmse;   ///< phi, theta, psi
  std::vector<Output> per_draw_rmse;  ///< indexed by draw (for distribution plots)
};

/// A whole campaign: per controller statistics, and every draw's parameters and results.
struct MonteCarloSummary {
  std::string scenario_name;
  std::uint64_t scenario_hash = 0;
  std::uint64_t seed = 0;
  long draws = 0;
  std::vector<ControllerMonteCarlo> controllers;  ///< in the scenario's order
  std::vector<DrawResult> results;                ///< draw 0 .. draws-1
};

/// The effective draw count, seed and the scenario hash for these options (no run). Throws
/// ParameterError for a draw count outside 1 .. 1e7, a bad shard, jobs < 0, an unknown label.
struct MonteCarloPlan {
  long draws = 0;
  std::uint64_t seed = 0;
  std::uint64_t scenario_hash = 0;
  std::vector<const ControllerSpec*> controllers;
};
MonteCarloPlan plan_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options);

/// Calls run(j) for j = 0 .. count-1 on options.jobs threads (TBB, 0: every core; one j per task,
/// any order), then options.progress(done, count) after each, never concurrently. Each run(j)
/// must write only its own slot j, so the results do not depend on the threads.
void run_shard_items(long count, const MonteCarloOptions& options, const std::function<void(long)>& run);

/// Runs the draws of one shard (TBB, options.jobs threads).
MonteCarloPartial run_monte_carlo_shard(const Scenario& scenario, const MonteCarloOptions& options);

/// Throws io::ConfigError "merge: shards missing of K: 1, 3" unless `present` (the shard indices
/// given, each in 0 .. count-1) holds every one of 0 .. count-1.
void require_every_shard(const std::set<int>& present, int count);

/// Combines the partials of shards 0 .. K-1 of one campaign (in any order) into one with
/// shard_count 1. Throws io::ConfigError when they disagree (scenario hash, seed, draw count,
/// shard count, controllers), when a shard appears twice or is missing, or when a partial does
/// not hold exactly its shard's draws.
MonteCarloPartial merge_partials(const std::vector<MonteCarloPartial>& partials);

/// The summary of a complete campaign (shard_count 1, every draw present).
MonteCarloSummary summarise(const MonteCarloPartial& complete);

/// The whole campaign in this process (ignores options' shard fields): the entry point for the
/// report. Same result for any options.jobs.
MonteCarloSummary run_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options = {});

/// DIR/partial-I-of-K.json: the partial with every number exact (shortest round-trip decimal).
std::string partial_json(const MonteCarloPartial& partial);
/// Reads partial_json; `source` names the file in errors (io::ConfigError).
MonteCarloPartial parse_partial_json(const std::string& text, const std::string& source);
/// "partial-I-of-K.json".
std::string partial_file_name(int shard_index, int shard_count);

/// DIR/montecarlo.json: per controller and channel mean, p95, min, max, std (docs/scaling.md).
std::string summary_json(const MonteCarloSummary& summary);
/// DIR/draws.csv: one row per draw: index, seed, the parameters, then each controller's RMSE.
std::string draws_csv(const MonteCarloSummary& summary);

/// FNV-1a 64 of `text`.
std::uint64_t fnv1a64(const std::string& text);
/// `value` as 16 lower-case hex digits (how the partial files write a hash).
std::string hex64(std::uint64_t value);
/// The number of items i in [0, items) with i % count == index: the size of shard index/count.
long shard_size(long items, int index, int count);

}  // namespace afmpc
