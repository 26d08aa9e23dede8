#pragma once
// `afmpc run SCENARIO`: runs a scenario's controllers and writes CSV, metrics and the resolved scenario.
#include <CLI/CLI.hpp>

namespace afmpc::cli {
void add_run_command(CLI::App& app);
}  // namespace afmpc::cli
