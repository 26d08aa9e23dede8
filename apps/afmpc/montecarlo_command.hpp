#pragma once
// `afmpc montecarlo SCENARIO`: a Monte Carlo campaign (whole, or one shard of it);
// `afmpc merge PARTIAL...`: the summary of a sharded campaign (docs/scaling.md).
#include <CLI/CLI.hpp>

namespace afmpc::cli {
void add_montecarlo_commands(CLI::App& app);
}  // namespace afmpc::cli
