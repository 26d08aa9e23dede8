#include "montecarlo_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/monte_carlo_run.hpp"
#include "afmpc/report/plot_distribution.hpp"
#include "afmpc/report/sweep_run.hpp"
#include "campaign_options.hpp"
#include "exit_codes.hpp"
#include "output_folder.hpp"
#include "plot_option.hpp"
#include "sweep_command.hpp"

namespace afmpc::cli {
namespace {

struct MergeCliOptions {
  std::vector<std::string> partials;
  std::string out;
  bool plot = true;
};

void print_summary(const MonteCarloSummary& s) {
  std::cout << fmt::format("{}: {} draws, seed {}\n", s.scenario_name, s.draws, s.seed);
  std::cout << fmt::format("{:<22} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "controller", "phi mean",
                           "phi p95", "theta mean", "theta p95", "psi mean", "psi p95");
  for (const ControllerMonteCarlo& c : s.controllers) {
    std::cout << fmt::format("{:<22} {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f} {:>10.5f}\n", c.label,
                             c.rmse[0].mean, c.rmse[0].p95, c.rmse[1].mean, c.rmse[1].p95, c.rmse[2].mean,
                             c.rmse[2].p95);
  }
}

/// "" when the block varies something (a range with min < max), else why every draw is the same run.
std::string nothing_to_draw(const MonteCarloConfig& mc) {
  if (mc.empty()) return "the scenario has no monte_carlo block";
  bool any_range = false;
  bool varies = false;
  for (const auto& range :
       {mc.inertia_scale, mc.mass_scale, mc.disturbance_amplitude_scale, mc.disturbance_phase_rad}) {
    any_range = any_range || range.has_value();
    varies = varies || (range && range->min < range->max);
  }
  if (mc.initial_state) {
    any_range = true;
    varies = varies || (mc.initial_state->min.array() < mc.initial_state->max.array()).any();
  }
  if (varies) return "";
  return any_range ? "every range of its monte_carlo block has min = max"
                   : "its monte_carlo block sets no range";
}

void write_summary(const std::filesystem::path& out, const MonteCarloSummary& summary, bool plot) {
  std::filesystem::create_directories(out);
  io::write_file_atomically(out / "montecarlo.json", summary_json(summary));
  io::write_file_atomically(out / "draws.csv", draws_csv(summary));
  if (plot) draw_figures(out, {rmse_distribution_plot(summary, summary.scenario_name, "")});
  print_summary(summary);
  std::cout << "results in " << out.string() << "\n";
}

int run_montecarlo(const CampaignCliOptions& o) {
  const Scenario scenario = io::load_scenario(o.scenario, campaign_overrides(o));
  if (const std::string why = nothing_to_draw(scenario.monte_carlo); !why.empty()) {
    throw io::ConfigError(
        o.scenario + ": monte_carlo: nothing to draw: " + why +
        ", so every draw would be the same run; add a range, e.g. monte_carlo: {mass_scale: "
        "{min: 0.9, max: 1.1}} (docs/scenario-format.md), or use afmpc run");
  }
  const MonteCarloOptions options = campaign_options(o);
  (void)plan_monte_carlo(scenario, options);  // bad options fail before any output folder is made
  const std::filesystem::path out = o.out.empty()
                                        ? std::filesystem::path("results") / (scenario.name + "-montecarlo")
                                        : std::filesystem::path(o.out);
  // A shard writes only its own partial-I-of-K.json, into a folder it shares with the other
  // shards: no folder check. A whole campaign gets a clean folder (output_folder.hpp).
  std::optional<OutputFolder> folder;
  if (o.shard.empty()) folder.emplace(out, o.force || o.out.empty());
  const MonteCarloPartial partial = run_monte_carlo_shard(scenario, options);
  if (!folder) {
    write_shard_partial(out, options, partial_json(partial),
                        fmt::format("{} of {} draws", partial.results.size(), partial.draws));
    return kOk;
  }
  folder->prepare();
  write_summary(out, summarise(partial), o.plot);
  folder->seal();
  return kOk;
}

int run_merge(const MergeCliOptions& o) {
  std::vector<std::string> texts;
  for (const std::string& file : o.partials) texts.push_back(read_whole_file(file));
  if (!texts.empty() && is_sweep_partial(texts.front())) return merge_sweep(o.partials, texts, o.out, o.plot);
  std::vector<MonteCarloPartial> partials;
  for (std::size_t i = 0; i < texts.size(); ++i)
    partials.push_back(parse_partial_json(texts[i], o.partials[i]));
  const MonteCarloSummary summary = summarise(merge_partials(partials));
  write_summary(o.out.empty() ? std::filesystem::path("results") / (summary.scenario_name + "-montecarlo")
                              : std::filesystem::path(o.out),
                summary, o.plot);
  return kOk;
}

}  // namespace

void add_montecarlo_commands(CLI::App& app) {
  auto mc = std::make_shared<CampaignCliOptions>();
  CLI::App* cmd =
      app.add_subcommand("montecarlo", "Run a scenario's Monte Carlo campaign (its monte_carlo block)");
  add_campaign_options(*cmd, *mc, "Number of draws (default: the file's monte_carlo.draws)");
  cmd->callback([mc]() { throw CLI::RuntimeError(run_montecarlo(*mc)); });

  auto merge = std::make_shared<MergeCliOptions>();
  CLI::App* m =
      app.add_subcommand("merge", "Combine the partial-I-of-K.json files of every shard into one summary");
  m->add_option("partials", merge->partials,
                "The partial result files of shards 0 .. K-1 (of `montecarlo --shard` or `sweep --shard`)")
      ->required();
  m->add_option("--out", merge->out, "Output folder (default: results/<scenario name>-montecarlo)");
  add_plot_option(*m, merge->plot);
  m->callback([merge]() { throw CLI::RuntimeError(run_merge(*merge)); });
}

}  // namespace afmpc::cli
