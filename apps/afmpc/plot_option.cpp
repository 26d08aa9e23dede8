#include "plot_option.hpp"

#include <iostream>

namespace afmpc::cli {

void add_plot_option(CLI::App& cmd, bool& plot) {
  plot = true;
  cmd.add_flag("--plot,!--no-plot", plot,
               "Draw the figures (SVG, with gnuplot) into the output folder (default: on; skipped with a "
               "note when gnuplot is not installed)");
}

void draw_figures(const std::filesystem::path& dir, const std::vector<PlotScript>& scripts) {
  if (scripts.empty()) return;
  if (!gnuplot_available()) {
    static bool said = false;
    if (!said) std::cerr << "afmpc: gnuplot not found, so no plots were drawn (--no-plot skips them)\n";
    said = true;
    return;
  }
  for (const std::string& error : draw_plots(dir, scripts).errors)
    std::cerr << "afmpc: plot: " << error << "\n";
}

}  // namespace afmpc::cli
