#pragma once
// The --plot / --no-plot switch of `afmpc run`, `montecarlo` and `merge`, and drawing the figures.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <vector>

#include "afmpc/report/plot_output.hpp"

namespace afmpc::cli {

/// Adds `--plot,--no-plot` to `cmd`, bound to `plot` (on by default).
void add_plot_option(CLI::App& cmd, bool& plot);

/// Draws `scripts` in `dir` with gnuplot. Without gnuplot it says so on stderr (once per
/// process) and returns; a figure gnuplot fails on is named on stderr. Never fails the command.
void draw_figures(const std::filesystem::path& dir, const std::vector<PlotScript>& scripts);

}  // namespace afmpc::cli
