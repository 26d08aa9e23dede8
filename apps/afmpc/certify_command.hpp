#pragma once
// `afmpc certify SCENARIO`: the Lyapunov stability certificate of a scenario's MPC controllers.
#include <CLI/CLI.hpp>

namespace afmpc::cli {
void add_certify_command(CLI::App& app);
}  // namespace afmpc::cli
