#include "sweep_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/report/sweep_run.hpp"
#include "campaign_options.hpp"
#include "exit_codes.hpp"
#include "output_folder.hpp"
#include "plot_option.hpp"

namespace afmpc::cli {
namespace {

std::filesystem::path default_folder(const std::string& scenario_name) {
  return std::filesystem::path("results") / (scenario_name + "-sweep");
}

/// The files of a complete sweep in `out`, and a one-line account on stdout.
void write_results(const std::filesystem::path& out, const SweepPartial& complete, bool plot) {
  std::filesystem::create_directories(out);
  io::write_file_atomically(out / "sweep.csv", sweep_rows_csv(complete));
  io::write_file_atomically(out / "sweep_summary.csv", sweep_summary_csv(complete));
  if (plot) {
    if (const std::optional<PlotScript> figure = sweep_plot(complete)) draw_figures(out, {*figure});
  }
  std::cout << fmt::format("{}: {} settings x {} draws x {} controllers, seed {}\nresults in {}\n",
                           complete.scenario_name, complete.settings.size(), complete.draws,
                           complete.controllers.size(), complete.seed, out.string());
}

int run_sweep(const CampaignCliOptions& o) {
  SweepSource source{"", o.scenario, campaign_overrides(o)};
  (void)io::load_scenario(o.scenario, source.overrides);  // a missing or unreadable file, as `run` says it
  source.yaml_text = read_whole_file(o.scenario);
  const MonteCarloOptions options = campaign_options(o);
  const SweepPlan plan = plan_sweep(source, options);  // every setting is checked before any output
  const std::filesystem::path out =
      o.out.empty() ? default_folder(plan.base.name) : std::filesystem::path(o.out);
  // A shard writes only its own partial-I-of-K.json into a folder shared with the other shards.
  std::optional<OutputFolder> folder;
  if (o.shard.empty()) folder.emplace(out, o.force || o.out.empty());
  const SweepPartial partial = run_sweep_shard(plan, options);
  if (!folder) {
    write_shard_partial(out, options, sweep_partial_json(partial),
                        fmt::format("{} of {} runs", partial.rows.size(),
                                    partial.settings.size() * static_cast<std::size_t>(partial.draws)));
    return kOk;
  }
  folder->prepare();
  write_results(out, partial, o.plot);
  folder->seal();
  return kOk;
}

}  // namespace

int merge_sweep(const std::vector<std::string>& files, const std::vector<std::string>& texts,
                const std::string& out, bool plot) {
  std::vector<SweepPartial> partials;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (!is_sweep_partial(texts[i])) {
      throw io::ConfigError("merge: " + files[i] + " is not a sweep partial but " + files.front() +
                            " is: give the partials of one campaign");
    }
    partials.push_back(parse_sweep_partial_json(texts[i], files[i]));
  }
  const SweepPartial merged = merge_sweep_partials(partials);
  write_results(out.empty() ? default_folder(merged.scenario_name) : std::filesystem::path(out), merged,
                plot);
  return kOk;
}

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<CampaignCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scenario's sweep block: every setting on the same Monte Carlo draws, every controller");
  add_campaign_options(*cmd, *o, "Draws per setting (default: the file's monte_carlo.draws, else 1)");
  cmd->callback([o]() { throw CLI::RuntimeError(run_sweep(*o)); });
}

}  // namespace afmpc::cli
