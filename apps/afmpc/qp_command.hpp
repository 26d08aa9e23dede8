#pragma once
/// `afmpc qp ...` subcommands: `qp bench FILE [--cold|--warm] [--reps N] [--solutions OUT]`.
#include <CLI/CLI.hpp>

namespace afmpc::cli {

/// Register the `qp` subcommand (and its `bench` sub-subcommand) on `app`. Errors (missing or
/// malformed file) are printed to stderr naming the file/record and end with exit code 2
/// (a CLI::RuntimeError(2) thrown from the callback).
void add_qp_commands(CLI::App& app);

}  // namespace afmpc::cli
