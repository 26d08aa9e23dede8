#pragma once
// `afmpc sweep SCENARIO`: a sweep campaign over the scenario's sweep block (whole, or one shard
// of it); `afmpc merge` hands sweep partials to merge_sweep.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace afmpc::cli {

void add_sweep_command(CLI::App& app);

/// Merges sweep partials (`texts` read from `files`) into `out` (default
/// results/<scenario name>-sweep): sweep.csv, sweep_summary.csv and the figure.
int merge_sweep(const std::vector<std::string>& files, const std::vector<std::string>& texts,
                const std::string& out, bool plot);

}  // namespace afmpc::cli
