#pragma once
// The options `afmpc montecarlo` and `afmpc sweep` share (draws, seed, jobs, shard, controllers,
// output folder, overrides, plots), and reading them into the library's MonteCarloOptions.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/monte_carlo_run.hpp"

namespace afmpc::cli {

struct CampaignCliOptions {
  std::string scenario;
  long draws = 0;
  std::string seed;
  int jobs = 0;
  std::string shard;
  std::vector<std::string> controllers;
  std::string out;
  std::vector<std::string> sets;
  bool plot = true;
  bool force = false;
};

/// Adds the shared options to `cmd`, bound to `o`; `draws_help` says where the default comes from.
void add_campaign_options(CLI::App& cmd, CampaignCliOptions& o, const std::string& draws_help);

/// The library's options: --shard "I/K" and --seed checked (io::ConfigError), a progress line on
/// stderr when it is a terminal.
MonteCarloOptions campaign_options(const CampaignCliOptions& o);

/// The --set overrides, parsed.
std::vector<io::Override> campaign_overrides(const CampaignCliOptions& o);

/// A shard's result: `json` written to OUT/partial-I-of-K.json (the folder is shared with the other
/// shards: no folder check), and "shard I/K: <what> written to FILE" on stdout.
void write_shard_partial(const std::filesystem::path& out, const MonteCarloOptions& shard,
                         const std::string& json, const std::string& what);

/// The whole file as text; io::ConfigError "<file>: cannot be read" otherwise.
std::string read_whole_file(const std::string& file);

}  // namespace afmpc::cli
