#include "afmpc/report/monte_carlo_run.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/scenario_file.hpp"

namespace afmpc {
namespace {

/// A short, cheap scenario that varies everything the block can vary.
const std::string kScenario =
    "name: mc-test\n"
    "duration_s: 2\n"
    "integration_step_s: 0.01\n"
    "seed: 7\n"
    "reference: {phi: {sine: {amplitude: 0.3, frequency_hz: 0.1}}, theta: 0.1}\n"
    "disturbance: {all: {sine: {amplitude: 0.05, frequency_hz: 0.2}}}\n"
    "monte_carlo:\n"
    "  draws: 12\n"
    "  inertia_scale: {min: 0.9, max: 1.1}\n"
    "  mass_scale: {min: 0.9, max: 1.1}\n"
    "  disturbance_amplitude_scale: {min: 0.5, max: 1.5}\n"
    "  disturbance_phase_rad: {min: 0, max: 1}\n"
    "  initial_state: {min: [-0.1, 0, -0.1, 0, -0.1, 0], max: [0.1, 0, 0.1, 0, 0.1, 0]}\n"
    "controllers: [pid, mpc, do-afmpc]\n";

Scenario scenario() { return io::parse_scenario(kScenario, "mc-test.yaml"); }

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ChannelStats, HandComputed) {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);  // 20, 19, .., 1 (order must not matter)
  const ChannelStats s = channel_stats(v);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  EXPECT_EQ(s.p95, 19.0);  // nearest rank: ceil(0.95 * 20) = 19th smallest
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 20.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(35.0));  // sample variance of 1..20: n (n + 1) / 12
  const ChannelStats t = channel_stats({3.0, 1.0, 2.0});
  EXPECT_EQ(t.mean, 2.0);
  EXPECT_EQ(t.p95, 3.0);  // ceil(2.85) = 3rd
  EXPECT_EQ(t.std, 1.0);
  const ChannelStats one = channel_stats({0.25});
  EXPECT_EQ(one.p95, 0.25);
  EXPECT_EQ(one.std, 0.0);
  std::vector<double> hundred;
  for (int i = 1; i <= 200; ++i) hundred.push_back(0.01 * i);
  EXPECT_EQ(channel_stats(hundred).p95, 0.01 * 190);  // 200 draws: the 190th
  EXPECT_THROW(channel_stats({}), ParameterError);
}

TEST(MonteCarloRun, SameNumbersForAnyJobCount) {
  const Scenario s = scenario();
  MonteCarloOptions one;
  one.jobs = 1;
  MonteCarloOptions two = one;
  two.jobs = 2;
  MonteCarloOptions four = one;
  four.jobs = 4;
  const MonteCarloSummary a = run_monte_carlo(s, one);
  const MonteCarloSummary b = run_monte_carlo(s, two);
  const MonteCarloSummary c = run_monte_carlo(s, four);
  ASSERT_EQ(a.controllers.size(), 3u);
  EXPECT_EQ(a.draws, 12);
  EXPECT_EQ(summary_json(a), summary_json(b));
  EXPECT_EQ(draws_csv(a), draws_csv(b));
  EXPECT_EQ(summary_json(a), summary_json(c));
  for (std::size_t k = 0; k < a.controllers.size(); ++k) {
    for (std::size_t i = 0; i < a.results.size(); ++i) {
      EXPECT_EQ(a.controllers[k].per_draw_rmse[i], b.controllers[k].per_draw_rmse[i]);  // bit for bit
    }
  }
  // The draws really differ: not every draw gives the same RMSE.
  EXPECT_NE(a.controllers[0].rmse[0].min, a.controllers[0].rmse[0].max);
}

TEST(MonteCarloRun, ShardsMergeToTheSingleRun) {
  const Scenario s = scenario();
  MonteCarloOptions options;
  options.jobs = 2;
  const MonteCarloSummary single = run_monte_carlo(s, options);
  std::vector<MonteCarloPartial> partials;
  for (int k : {3, 0, 4, 1, 2}) {  // any order; 5 shards of 12 draws: sizes 3, 3, 2, 2, 2
    MonteCarloOptions shard = options;
    shard.shard_index = k;
    shard.shard_count = 5;
    shard.jobs = 1;
    const MonteCarloPartial p = run_monte_carlo_shard(s, shard);
    EXPECT_EQ(p.results.size(), k < 2 ? 3u : 2u);
    // Through the file format, which must be exact.
    const std::string text = partial_json(p);
    const MonteCarloPartial back = parse_partial_json(text, partial_file_name(k, 5));
    EXPECT_EQ(partial_json(back), text);
    partials.push_back(back);
  }
  const MonteCarloSummary merged = summarise(merge_partials(partials));
  EXPECT_EQ(summary_json(merged), summary_json(single));
  EXPECT_EQ(draws_csv(merged), draws_csv(single));
}

TEST(MonteCarloRun, DrawResultsDependOnlyOnSeedAndIndex) {
  Scenario s = scenario();
  MonteCarloOptions small;
  small.draws = 20;
  small.controllers = {"pid"};
  MonteCarloOptions large = small;
  large.draws = 200;
  const MonteCarloSummary a = run_monte_carlo(s, small);
  const MonteCarloSummary b = run_monte_carlo(s, large);
  ASSERT_EQ(b.results.size(), 200u);
  EXPECT_EQ(a.results[17].draw.seed, b.results[17].draw.seed);
  EXPECT_EQ(a.results[17].draw.inertia_scale, b.results[17].draw.inertia_scale);
  EXPECT_EQ(a.results[17].draw.initial_state, b.results[17].draw.initial_state);
  EXPECT_EQ(a.results[17].rmse, b.results[17].rmse);
  // The seed option replaces the scenario's seed.
  MonteCarloOptions seeded = small;
  seeded.seed_given = true;
  seeded.seed = 8;
  const MonteCarloSummary c = run_monte_carlo(s, seeded);
  EXPECT_EQ(c.seed, 8u);
  EXPECT_NE(c.results[17].draw.inertia_scale, a.results[17].draw.inertia_scale);
  s.seed = 8;
  EXPECT_EQ(summary_json(run_monte_carlo(s, small)), summary_json(c));
}

TEST(MonteCarloRun, ControllersSeeTheSameDraws) {
  // The pid of a pid-only campaign equals the pid of the full campaign, draw by draw.
  const Scenario s = scenario();
  MonteCarloOptions pid_only;
  pid_only.controllers = {"pid"};
  const MonteCarloSummary a = run_monte_carlo(s, pid_only);
  const MonteCarloSummary b = run_monte_carlo(s);
  ASSERT_EQ(a.controllers.size(), 1u);
  EXPECT_EQ(a.controllers[0].per_draw_rmse, b.controllers[0].per_draw_rmse);
}

TEST(MonteCarloRun, OptionsAreChecked) {
  Scenario s = scenario();
  MonteCarloOptions o;
  o.shard_index = 3;
  o.shard_count = 3;
  EXPECT_THROW(plan_monte_carlo(s, o), ParameterError);
  o = {};
  o.controllers = {"nope"};
  EXPECT_THROW(plan_monte_carlo(s, o), ParameterError);
  s.monte_carlo.draws = 0;
  EXPECT_THROW(plan_monte_carlo(s, {}), ParameterError);  // no draw count anywhere
  o = {};
  o.draws = 3;
  EXPECT_EQ(plan_monte_carlo(s, o).draws, 3);
  // The hash is of the effective campaign: --draws 12 on a file without draws == draws: 12.
  o.draws = 12;
  EXPECT_EQ(plan_monte_carlo(s, o).scenario_hash, plan_monte_carlo(scenario(), {}).scenario_hash);
}

TEST(MonteCarloMerge, RejectsInconsistentPartials) {
  const Scenario s = scenario();
  std::vector<MonteCarloPartial> parts;
  for (int k = 0; k < 3; ++k) {
    MonteCarloOptions o;
    o.controllers = {"pid"};
    o.shard_index = k;
    o.shard_count = 3;
    parts.push_back(run_monte_carlo_shard(s, o));
  }
  EXPECT_NO_THROW(merge_partials(parts));
  const auto message = [](const std::vector<MonteCarloPartial>& p) -> std::string {
    try {
      (void)merge_partials(p);
    } catch (const io::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({parts[0], parts[1]}).find("missing"), std::string::npos);
  EXPECT_NE(message({parts[0], parts[1], parts[1], parts[2]}).find("twice"), std::string::npos);
  auto bad = parts;
  bad[1].seed = 99;
  EXPECT_NE(message(bad).find("seed"), std::string::npos);
  bad = parts;
  bad[2].scenario_hash ^= 1;
  EXPECT_NE(message(bad).find("scenario hash"), std::string::npos);
  bad = parts;
  bad[2].draws = 13;
  EXPECT_NE(message(bad).find("draw count"), std::string::npos);
  bad = parts;
  bad[0].results.pop_back();
  EXPECT_NE(message(bad).find("exactly"), std::string::npos);
  EXPECT_NE(message({}).find("no partial"), std::string::npos);
  EXPECT_THROW(parse_partial_json("{\"format\": \"other\"}", "x.json"), io::ConfigError);
  EXPECT_THROW(parse_partial_json("not json", "x.json"), io::ConfigError);
}

#if defined(AFMPC_CLI_PATH)
int run_cli(const std::string& args) {
  const int status = std::system((std::string(AFMPC_CLI_PATH) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MonteCarloCli, JobsShardsAndMergeGiveIdenticalFiles) {
  if (std::string(AFMPC_CLI_PATH).empty()) GTEST_SKIP() << "the CLI is not built";
  const auto dir = std::filesystem::temp_directory_path() / ("afmpc_mc_cli_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "s.yaml") << kScenario; }
  const std::string scen = (dir / "s.yaml").string();
  ASSERT_EQ(run_cli("montecarlo " + scen + " --draws 9 --seed 11 --jobs 1 --out " + (dir / "j1").string()),
            0);
  ASSERT_EQ(run_cli("montecarlo " + scen + " --draws 9 --seed 11 --jobs 2 --out " + (dir / "j2").string()),
            0);
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(run_cli("montecarlo " + scen + " --draws 9 --seed 11 --shard " + std::to_string(k) +
                      "/2 --out " + (dir / "parts").string()),
              0);
  }
  const std::string p0 = (dir / "parts" / "partial-0-of-2.json").string();
  const std::string p1 = (dir / "parts" / "partial-1-of-2.json").string();
  ASSERT_EQ(run_cli("merge " + p1 + " " + p0 + " --out " + (dir / "merged").string()), 0);
  const std::string single = read_text(dir / "j1" / "montecarlo.json");
  EXPECT_FALSE(single.empty());
  EXPECT_EQ(read_text(dir / "j2" / "montecarlo.json"), single);
  EXPECT_EQ(read_text(dir / "merged" / "montecarlo.json"), single);
  EXPECT_EQ(read_text(dir / "j2" / "draws.csv"), read_text(dir / "j1" / "draws.csv"));
  EXPECT_EQ(read_text(dir / "merged" / "draws.csv"), read_text(dir / "j1" / "draws.csv"));
  // Inconsistent or incomplete partials: exit 2.
  EXPECT_EQ(run_cli("merge " + p0 + " --out " + (dir / "bad").string()), 2);
  EXPECT_EQ(run_cli("merge " + p0 + " " + p0 + " " + p1 + " --out " + (dir / "bad").string()), 2);
  ASSERT_EQ(
      run_cli("montecarlo " + scen + " --draws 9 --seed 12 --shard 1/2 --out " + (dir / "other").string()),
      0);
  EXPECT_EQ(run_cli("merge " + p0 + " " + (dir / "other" / "partial-1-of-2.json").string() + " --out " +
                    (dir / "bad").string()),
            2);
  EXPECT_EQ(run_cli("montecarlo " + scen + " --shard 2/2"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "montecarlo.json"));
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace afmpc
