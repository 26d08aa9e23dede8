// Planning, running and merging sweep campaigns (sweep_run.hpp); the files are sweep_files.cpp.
#include "afmpc/report/sweep_run.hpp"

#include <cmath>
#include <set>

#include "afmpc/io/config_error.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

constexpr long kMaxItems = 1'000'000'000;

/// "a = 1, b = zoh" for messages.
std::string setting_text(const SweepSetting& setting) {
  std::string out;
  for (const SweepAssignment& a : setting) out += (out.empty() ? "" : ", ") + a.key + " = " + a.value;
  return out;
}

/// The scenario with the source's overrides, then `setting`'s.
Scenario read_setting(const SweepSource& source, const SweepSetting& setting) {
  std::vector<io::Override> overrides = source.overrides;
  for (const SweepAssignment& a : setting) overrides.push_back({a.key, a.value});
  return io::parse_scenario(source.yaml_text, source.file, overrides);
}

/// The reader's message without its "--set KEY: " place when KEY is one of the setting's: the
/// caller names the place (the value in the sweep block, or the setting).
std::string problem_of(const io::ConfigError& e, const SweepSetting& setting) {
  std::string problem = e.what();
  for (const SweepAssignment& a : setting) {
    const std::string set = "--set " + a.key + ": ";
    if (problem.rfind(set, 0) == 0) return problem.erase(0, set.size());
  }
  return problem;
}

/// Reads `key = value` alone, the message led by `where` (the value's place in the file); returns
/// the resolved scenario's text.
std::string check_value(const SweepSource& source, const std::string& where, const std::string& key,
                        const std::string& value) {
  try {
    return io::scenario_to_yaml(read_setting(source, {{key, value}}));
  } catch (const io::ConfigError& e) {
    throw io::ConfigError(where + ": with " + key + " = " + value + ": " + problem_of(e, {{key, value}}));
  }
}

/// Each grid value and each range's ends alone; an axis whose values all give the same scenario
/// sweeps nothing (a key each controller entry sets for itself shadows the shared block's).
void check_values(const SweepSource& source, const SweepConfig& sweep) {
  for (const SweepAxis& axis : sweep.grid) {
    std::set<std::string> scenarios;
    for (std::size_t j = 0; j < axis.values.size(); ++j)
      scenarios.insert(check_value(source, axis.value_locations[j], axis.key, axis.values[j]));
    if (axis.values.size() > 1 && scenarios.size() == 1) {
      throw io::ConfigError(axis.value_locations.back() + ": every value of " + axis.key +
                            " gives the same scenario, so the axis varies nothing (is the key set again "
                            "where it takes precedence, e.g. in each controller entry?)");
    }
  }
  for (const SweepRange& range : sweep.random) {
    for (const double u : {0.0, 1.0 - 0x1.0p-53})
      (void)check_value(source, range.location, range.key, sweep_value(range, u));
  }
}

std::vector<std::string> labels_of(const Scenario& scenario, const std::vector<std::string>& wanted) {
  std::vector<std::string> labels;
  for (const ControllerSpec* spec : scenario.select_controllers(wanted)) labels.push_back(spec->label);
  return labels;
}

/// Every setting's scenario; the same controller labels as the base.
void read_settings(const SweepSource& source, const MonteCarloOptions& options, SweepPlan& plan) {
  const long count = plan.base.sweep.setting_count();
  for (long s = 0; s < count; ++s) {
    plan.settings.push_back(make_setting(plan.base.sweep, plan.random_seed, s));
    const std::string where = source.file + ": sweep setting " + std::to_string(s) + " (" +
                              setting_text(plan.settings.back()) + ")";
    try {
      plan.scenarios.push_back(read_setting(source, plan.settings.back()));
    } catch (const io::ConfigError& e) {
      throw io::ConfigError(where + ": " + problem_of(e, plan.settings.back()));
    }
    if (labels_of(plan.scenarios.back(), options.controllers) != plan.controllers) {
      throw io::ConfigError(where +
                            ": changes the controllers' labels; a sweep compares the same controllers "
                            "in every setting");
    }
  }
}

SweepMetrics metrics_of(const RunMetrics& m) {
  SweepMetrics out{};
  for (std::size_t c = 0; c < 3; ++c) {
    out[c] = m.rmse(static_cast<Eigen::Index>(c));
    out[3 + c] = m.rmse_after_transient(static_cast<Eigen::Index>(c));
  }
  out[kRmseNormMetric] = m.rmse.norm();
  out[7] = m.control_effort;
  out[8] = m.saturation.any;
  return out;
}

}  // namespace

SweepPlan plan_sweep(const SweepSource& source, const MonteCarloOptions& options) {
  SweepPlan plan;
  plan.base = io::parse_scenario(source.yaml_text, source.file, source.overrides);
  const SweepConfig& sweep = plan.base.sweep;
  if (sweep.empty()) {
    throw io::ConfigError(source.file +
                          ": the scenario has no sweep block; add one, e.g. sweep: {grid: [{key: "
                          "mpc.horizon.initial, values: [5, 10, 20]}]} (docs/scenario-format.md \"sweep\")");
  }
  MonteCarloOptions checked = options;
  if (checked.draws == 0 && plan.base.monte_carlo.draws == 0) checked.draws = 1;
  const MonteCarloPlan mc = plan_monte_carlo(plan.base, checked);  // draws, shard, jobs, labels
  plan.draws = mc.draws;
  plan.seed = mc.seed;
  plan.random_seed = sweep.random_seed.value_or(plan.seed);
  for (const ControllerSpec* spec : mc.controllers) plan.controllers.push_back(spec->label);
  if (sweep.setting_count() > kMaxItems / plan.draws) {
    throw ParameterError("draws", "settings x draws <= 1e9",
                         "got " + std::to_string(sweep.setting_count()) + " settings x " +
                             std::to_string(plan.draws) + " draws");
  }
  check_values(source, sweep);
  read_settings(source, options, plan);
  Scenario effective = plan.base;
  effective.seed = plan.seed;
  effective.monte_carlo.draws = plan.draws;
  effective.sweep.random_seed = plan.random_seed;
  plan.scenario_hash = fnv1a64(io::scenario_to_yaml(effective));
  return plan;
}

SweepPartial run_sweep_shard(const SweepPlan& plan, const MonteCarloOptions& options) {
  SweepPartial partial;
  partial.scenario_name = plan.base.name;
  partial.scenario_hash = plan.scenario_hash;
  partial.seed = plan.seed;
  partial.random_seed = plan.random_seed;
  partial.draws = plan.draws;
  partial.shard_index = options.shard_index;
  partial.shard_count = options.shard_count;
  partial.keys = plan.base.sweep.keys();
  partial.grid_keys = plan.base.sweep.grid.size();
  partial.settings = plan.settings;
  partial.controllers = plan.controllers;
  const long items = static_cast<long>(plan.settings.size()) * plan.draws;
  const long count = shard_size(items, options.shard_index, options.shard_count);
  partial.rows.resize(static_cast<std::size_t>(count));
  run_shard_items(count, options, [&](long j) {
    const long item = options.shard_index + j * options.shard_count;
    SweepRow& row = partial.rows[static_cast<std::size_t>(j)];
    row.setting = item / plan.draws;
    row.draw = item % plan.draws;
    const Scenario& scenario = plan.scenarios[static_cast<std::size_t>(row.setting)];
    const MonteCarloDraw draw = make_draw(scenario, plan.seed, row.draw);
    row.draw_seed = draw.seed;
    for (const io::RunRecord& run : run_scenario(apply_draw(scenario, draw), plan.controllers))
      row.metrics.push_back(metrics_of(run.metrics));
  });
  return partial;
}

namespace {

std::string shard_name(const SweepPartial& p) {
  return std::to_string(p.shard_index) + "/" + std::to_string(p.shard_count);
}

/// Throws unless `p` is a shard of the same campaign as `first` (the n-th partial given).
void check_same_campaign(const SweepPartial& first, const SweepPartial& p, std::size_t n) {
  const auto differ = [&](const std::string& what, const std::string& theirs, const std::string& ours) {
    throw io::ConfigError("merge: partial " + std::to_string(n) + " (shard " + shard_name(p) + ") has " +
                          what + " " + theirs + " but the first partial has " + ours +
                          ": they are not shards of one sweep");
  };
  if (p.scenario_hash != first.scenario_hash)
    differ("scenario hash", hex64(p.scenario_hash), hex64(first.scenario_hash));
  if (p.seed != first.seed) differ("seed", std::to_string(p.seed), std::to_string(first.seed));
  if (p.random_seed != first.random_seed)
    differ("random seed", std::to_string(p.random_seed), std::to_string(first.random_seed));
  if (p.draws != first.draws) differ("draw count", std::to_string(p.draws), std::to_string(first.draws));
  if (p.settings.size() != first.settings.size())
    differ("setting count", std::to_string(p.settings.size()), std::to_string(first.settings.size()));
  if (p.shard_count != first.shard_count)
    differ("shard count", std::to_string(p.shard_count), std::to_string(first.shard_count));
  if (p.controllers != first.controllers || p.keys != first.keys || p.grid_keys != first.grid_keys)
    differ("other controllers or keys", "", "");
}

/// Throws unless `p` holds exactly the items i % K == I, ascending, one result per controller.
void check_items(const SweepPartial& p) {
  const long items = static_cast<long>(p.settings.size()) * p.draws;
  const long expected = shard_size(items, p.shard_index, p.shard_count);
  bool exact = static_cast<long>(p.rows.size()) == expected;
  for (long j = 0; exact && j < expected; ++j) {
    const SweepRow& r = p.rows[static_cast<std::size_t>(j)];
    exact = r.setting * p.draws + r.draw == p.shard_index + j * p.shard_count && r.draw < p.draws &&
            r.metrics.size() == p.controllers.size();
  }
  if (!exact) {
    throw io::ConfigError("merge: shard " + shard_name(p) + " does not hold exactly its " +
                          std::to_string(expected) +
                          " items (setting x draws + draw, index % K == I, ascending) with one result per "
                          "controller");
  }
}

}  // namespace

SweepPartial merge_sweep_partials(const std::vector<SweepPartial>& partials) {
  if (partials.empty()) throw io::ConfigError("merge: no partial results given");
  const SweepPartial& first = partials.front();
  std::set<int> shards;
  for (std::size_t n = 0; n < partials.size(); ++n) {
    const SweepPartial& p = partials[n];
    check_same_campaign(first, p, n);
    if (p.shard_index < 0 || p.shard_index >= p.shard_count)
      throw io::ConfigError("merge: partial " + std::to_string(n) + " has shard " + shard_name(p) +
                            ", outside 0 .. K-1");
    if (!shards.insert(p.shard_index).second)
      throw io::ConfigError("merge: shard " + shard_name(p) + " is given twice");
    check_items(p);
  }
  require_every_shard(shards, first.shard_count);
  SweepPartial merged = first;
  merged.shard_index = 0;
  merged.shard_count = 1;
  merged.rows.assign(first.settings.size() * static_cast<std::size_t>(first.draws), SweepRow{});
  for (const SweepPartial& p : partials) {
    for (const SweepRow& r : p.rows) merged.rows[static_cast<std::size_t>(r.setting * p.draws + r.draw)] = r;
  }
  return merged;
}

}  // namespace afmpc
