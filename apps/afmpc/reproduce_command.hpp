#pragma once
// `afmpc reproduce`: runs the paper's experiments and writes the report.
#include <CLI/CLI.hpp>

namespace afmpc::cli {
void add_reproduce_command(CLI::App& app);
}  // namespace afmpc::cli
