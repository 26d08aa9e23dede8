// Sweep campaigns (include/afmpc/report/sweep_run.hpp): the same bytes for any --jobs and any
// shard split, the grid's size in the files, common plant draws across settings, and the exact
// messages of a sweep that cannot run or of partials that are not one campaign.
#include "afmpc/report/sweep_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "afmpc/io/config_error.hpp"

namespace afmpc {
namespace {

const std::string kScenario =
    "name: sweep-test\n"
    "duration_s: 2\n"
    "integration_step_s: 0.01\n"
    "seed: 3\n"
    "reference: {phi: {sine: {amplitude: 0.3, frequency_hz: 0.1}}, theta: 0.1}\n"
    "monte_carlo: {draws: 3, inertia_scale: {min: 0.8, max: 1.2}}\n"
    "controllers: [pid, mpc]\n"
    "sweep:\n"
    "  grid:\n"
    "    - {key: mpc.horizon.initial, values: [4, 8]}\n"
    "  random:\n"
    "    count: 2\n"
    "    ranges: [{key: pid.closed_loop_pole, min: 0.4, max: 0.8}]\n";

SweepSource source(const std::string& text = kScenario) { return {text, "sweep.yaml", {}}; }

MonteCarloOptions options(int jobs, int shard_index = 0, int shard_count = 1) {
  MonteCarloOptions o;
  o.jobs = jobs;
  o.shard_index = shard_index;
  o.shard_count = shard_count;
  return o;
}

std::string plan_error(const std::string& text, const std::vector<io::Override>& overrides = {}) {
  try {
    (void)plan_sweep({text, "sweep.yaml", overrides}, options(1));
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(SweepRun, SameBytesForAnyJobsAndAnyShardSplit) {
  const SweepPlan plan = plan_sweep(source(), options(1));
  const SweepPartial whole = run_sweep_shard(plan, options(1));
  const std::string rows = sweep_rows_csv(whole);
  const std::string summary = sweep_summary_csv(whole);
  EXPECT_EQ(sweep_rows_csv(run_sweep_shard(plan, options(2))), rows);
  for (const int k : {2, 5, 13}) {  // 13 > the 12 items: some shards are empty
    std::vector<SweepPartial> partials;
    for (int i = 0; i < k; ++i) {  // through the files, as the shards hand them over
      partials.push_back(parse_sweep_partial_json(
          sweep_partial_json(run_sweep_shard(plan, options(1 + i % 2, i, k))), std::to_string(i) + ".json"));
    }
    std::shuffle(partials.begin(), partials.end(), std::mt19937(static_cast<unsigned>(k)));
    const SweepPartial merged = merge_sweep_partials(partials);
    EXPECT_EQ(sweep_rows_csv(merged), rows) << k << " shards";
    EXPECT_EQ(sweep_summary_csv(merged), summary) << k << " shards";
    EXPECT_EQ(sweep_partial_json(merged), sweep_partial_json(whole)) << k << " shards";
  }
}

TEST(SweepRun, OneRowPerSettingDrawAndControllerOnTheSameDraws) {
  const SweepPlan plan = plan_sweep(source(), options(1));
  ASSERT_EQ(plan.settings.size(), 2u * 2u);
  const SweepPartial whole = run_sweep_shard(plan, options(2));
  EXPECT_EQ(line_count(sweep_rows_csv(whole)), 1 + 4 * 3 * 2u);  // header + settings x draws x controllers
  EXPECT_EQ(line_count(sweep_summary_csv(whole)), 1 + 4 * 2u);   // header + settings x controllers
  // Draw d is the same plant in every setting (common random numbers).
  for (const SweepRow& row : whole.rows)
    EXPECT_EQ(row.draw_seed, whole.rows[static_cast<std::size_t>(row.draw)].draw_seed);
  // A setting does change the controller it sets: mpc differs between horizons 4 and 8.
  EXPECT_NE(whole.rows[0].metrics[1], whole.rows[2 * 3].metrics[1]);
  EXPECT_NE(plan.scenarios[0].controllers[1].mpc.horizon.initial,
            plan.scenarios[2].controllers[1].mpc.horizon.initial);
}

TEST(SweepRun, ExactPlanErrors) {
  EXPECT_EQ(
      plan_error("name: t\nduration_s: 1\ncontrollers: [pid]\n"),
      "sweep.yaml: the scenario has no sweep block; add one, e.g. sweep: {grid: [{key: mpc.horizon.initial, "
      "values: [5, 10, 20]}]} (docs/scenario-format.md \"sweep\")");
  EXPECT_EQ(plan_error(kScenario, {{"sweep.grid[0].values", "[4, 0]"}}),
            "--set sweep.grid[0].values: sweep.grid[0].values[1]: with mpc.horizon.initial = 0: "
            "mpc.horizon.initial: "
            "out of range: got 0 (allowed: 1 .. 10000)");
  const std::string in_file =
      "name: t\nduration_s: 1\ncontrollers: [mpc]\nsweep:\n  grid:\n    - key: mpc.horizon.initail\n"
      "      values: [5, 10]\n";
  EXPECT_EQ(
      plan_error(in_file),
      "sweep.yaml:7:16: sweep.grid[0].values[0]: with mpc.horizon.initail = 5: mpc.horizon.initail: unknown "
      "key 'initail' (allowed: rule, initial, minimum, maximum, threshold_rad, alpha, allocation_cap, "
      "grow_below_rad, shrink_above_rad, calm_horizon, transient_horizon, full_error_rad, rate_weight_s, "
      "max_step, candidate_count, compute_penalty); did you mean 'initial'?");
  const std::string shadowed =
      "name: t\nduration_s: 1\ncontrollers: [{type: mpc, mpc: {horizon: {initial: 8}}}]\n"
      "sweep: {grid: [{key: mpc.horizon.initial, values: [5, 10]}]}\n";
  EXPECT_EQ(
      plan_error(shadowed),
      "sweep.yaml:4:55: sweep.grid[0].values[1]: every value of mpc.horizon.initial gives the same scenario, "
      "so the axis varies nothing (is the key set again where it takes precedence, e.g. in each controller "
      "entry?)");
  // Each value fits alone; together, the initial horizon is beyond the maximum.
  const std::string combination =
      "name: t\nduration_s: 1\ncontrollers: [afmpc]\n"
      "sweep: {grid: [{key: mpc.horizon.initial, values: [5, 15]}, {key: mpc.horizon.maximum, values: [20, "
      "10]}]}\n";
  EXPECT_EQ(plan_error(combination),
            "sweep.yaml: sweep setting 3 (mpc.horizon.initial = 15, mpc.horizon.maximum = 10): "
            "mpc.horizon.initial: "
            "got 15 (allowed: within [3, 10]) (controller 'afmpc')");
  EXPECT_EQ(
      plan_error("name: t\nduration_s: 1\ncontrollers: [pid, mpc]\n"
                 "sweep: {grid: [{key: 'controllers[0].label', values: [a, b]}]}\n"),
      "sweep.yaml: sweep setting 0 (controllers[0].label = a): changes the controllers' labels; a sweep "
      "compares the same controllers in every setting");
}

TEST(SweepMerge, ExactErrorsForPartialsOfOtherCampaigns) {
  const SweepPlan plan = plan_sweep(source(), options(1));
  const SweepPartial a = run_sweep_shard(plan, options(1, 0, 2));
  const SweepPartial b = run_sweep_shard(plan, options(1, 1, 2));
  const auto merge_error = [](const std::vector<SweepPartial>& partials) {
    try {
      (void)merge_sweep_partials(partials);
    } catch (const io::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(merge_error({a}), "merge: shards missing of 2: 1");
  EXPECT_EQ(merge_error({a, a}), "merge: shard 0/2 is given twice");
  MonteCarloOptions reseeded = options(1, 1, 2);
  reseeded.seed_given = true;
  reseeded.seed = 4;
  const SweepPartial other = run_sweep_shard(plan_sweep(source(), reseeded), reseeded);
  const std::string foreign = merge_error({a, other});
  EXPECT_EQ(foreign.rfind("merge: partial 1 (shard 1/2) has scenario hash ", 0), 0u) << foreign;
  EXPECT_NE(foreign.find(": they are not shards of one sweep"), std::string::npos) << foreign;
  SweepPartial truncated = b;
  truncated.rows.pop_back();
  EXPECT_EQ(merge_error({a, truncated}),
            "merge: shard 1/2 does not hold exactly its 6 items (setting x draws + draw, index % K == I, "
            "ascending) "
            "with one result per controller");
  EXPECT_EQ(merge_error({a, b}), "");
  EXPECT_THROW((void)parse_sweep_partial_json(partial_json(MonteCarloPartial{}), "mc.json"), io::ConfigError);
  EXPECT_FALSE(is_sweep_partial(partial_json(MonteCarloPartial{})));
  EXPECT_TRUE(is_sweep_partial(sweep_partial_json(a)));
}

TEST(SweepPlot, LinePlotForOneKeyHeatMapForTwoGridKeys) {
  const std::string one_key =
      "name: t\nduration_s: 1\ncontrollers: [pid, mpc]\n"
      "sweep: {grid: [{key: mpc.horizon.initial, values: [4, 8, 12]}]}\n";
  const SweepPlan line = plan_sweep(source(one_key), options(1));
  const auto line_figure = sweep_plot(run_sweep_shard(line, options(1)));
  ASSERT_TRUE(line_figure.has_value());
  EXPECT_EQ(line_figure->plot.svg, "sweep_rmse_norm.svg");
  EXPECT_NE(line_figure->script.find("$c1 << EOD\n4,"), std::string::npos);  // x is the value
  const std::string two_keys =
      "name: t\nduration_s: 1\ncontrollers: [pid, mpc]\n"
      "sweep: {grid: [{key: mpc.horizon.initial, values: [4, 8]}, "
      "{key: pid.closed_loop_pole, values: [0.5, 0.6, 0.7]}]}\n";
  const auto heat = sweep_plot(run_sweep_shard(plan_sweep(source(two_keys), options(1)), options(1)));
  ASSERT_TRUE(heat.has_value());
  EXPECT_EQ(heat->plot.svg, "sweep_heatmap.svg");
  EXPECT_NE(heat->script.find("with boxxyerror"), std::string::npos);
  // A grid key and a random key: no figure (no grid to draw a map on).
  EXPECT_FALSE(sweep_plot(run_sweep_shard(plan_sweep(source(), options(1)), options(1))).has_value());
}

}  // namespace
}  // namespace afmpc
