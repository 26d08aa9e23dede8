#include "campaign_options.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <tuple>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"
#include "output_folder.hpp"
#include "plot_option.hpp"

namespace afmpc::cli {
namespace {

/// "I/K" -> (I, K); ConfigError otherwise.
std::pair<int, int> parse_shard(const std::string& text) {
  int index = 0;
  int count = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) != 2 || count < 1 || index < 0 ||
      index >= count) {
    throw io::ConfigError("--shard " + text + ": expected I/K with 0 <= I < K, e.g. --shard 3/16");
  }
  return {index, count};
}

std::uint64_t parse_seed(const std::string& text) {
  std::size_t used = 0;
  std::uint64_t value = 0;
  try {
    value = std::stoull(text, &used, 0);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text.front() == '-') {
    throw io::ConfigError("--seed " + text + ": expected an unsigned 64-bit integer");
  }
  return value;
}

/// Items done / total on stderr, rewriting one line, only when stderr is a terminal.
std::function<void(long, long)> terminal_progress() {
  if (isatty(STDERR_FILENO) == 0) return {};
  return [](long done, long total) {
    std::cerr << fmt::format("\rprogress {}/{}", done, total) << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace

void add_campaign_options(CLI::App& cmd, CampaignCliOptions& o, const std::string& draws_help) {
  cmd.add_option("scenario", o.scenario, "Scenario file (YAML, docs/scenario-format.md)")->required();
  cmd.add_option("--draws", o.draws, draws_help)->check(CLI::Range(1L, MonteCarloConfig::kMaxDraws));
  cmd.add_option("--seed", o.seed, "Base seed (default: the file's seed)");
  cmd.add_option("--jobs", o.jobs, "Worker threads (default 0: every core)")->check(CLI::NonNegativeNumber);
  cmd.add_option("--shard", o.shard, "Run only the items with index % K == I and write partial-I-of-K.json");
  cmd.add_option("--controller", o.controllers, "Controller label to run (repeatable; default: all)");
  cmd.add_option("--out", o.out, "Output folder (default: results/<scenario name>-" + cmd.get_name() + ")");
  cmd.add_flag(
      "--force", o.force,
      std::string(kForceHelp) + ". With --shard, only the shard's partial-I-of-K.json is (over)written");
  cmd.add_option("--set", o.sets, "Override a scenario value: KEY=VALUE with a dotted key path (repeatable)");
  add_plot_option(cmd, o.plot);
}

MonteCarloOptions campaign_options(const CampaignCliOptions& o) {
  MonteCarloOptions options;
  options.draws = o.draws;
  if (!o.seed.empty()) {
    options.seed_given = true;
    options.seed = parse_seed(o.seed);
  }
  options.jobs = o.jobs;
  if (!o.shard.empty()) std::tie(options.shard_index, options.shard_count) = parse_shard(o.shard);
  options.controllers = o.controllers;
  options.progress = terminal_progress();
  return options;
}

std::vector<io::Override> campaign_overrides(const CampaignCliOptions& o) {
  std::vector<io::Override> overrides;
  for (const std::string& s : o.sets) overrides.push_back(io::parse_override(s));
  return overrides;
}

void write_shard_partial(const std::filesystem::path& out, const MonteCarloOptions& shard,
                         const std::string& json, const std::string& what) {
  std::filesystem::create_directories(out);
  const auto file = out / partial_file_name(shard.shard_index, shard.shard_count);
  io::write_file_atomically(file, json);
  std::cout << fmt::format("shard {}/{}: {} written to {}\n", shard.shard_index, shard.shard_count, what,
                           file.string());
}

std::string read_whole_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw io::ConfigError(file + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace afmpc::cli
