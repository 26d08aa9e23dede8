#pragma once
/// Drawing figures: gnuplot scripts written beside their SVGs and run by gnuplot (when installed).
#include <filesystem>
#include <string>
#include <vector>

namespace afmpc {

/// One figure: the SVG file (relative to the folder gnuplot runs in) and its caption.
struct PlotFile {
  std::string svg;
  std::string caption;
};

/// A figure and the gnuplot script that draws it; the script names every file relative to the
/// folder gnuplot runs in.
struct PlotScript {
  PlotFile plot;
  std::string script;
};

/// Whether `gnuplot` can be run here.
bool gnuplot_available();

/// Writes `script` to `script_path` and runs gnuplot on it in folder `dir`, the SVG going to a
/// pipe; writes the SVG to `svg_path` atomically once gnuplot has succeeded (never a partial
/// SVG). Returns "" on success, else the reason (gnuplot's exit status, or no SVG drawn).
std::string run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script_path,
                        const std::filesystem::path& svg_path, const std::string& script);

/// What draw_plots drew, and why any figure failed.
struct DrawnPlots {
  std::vector<PlotFile> drawn;
  std::vector<std::string> errors;
};

/// Writes each script beside its SVG (X.svg -> X.gp) and runs gnuplot on it in `dir`
/// (run_gnuplot). The caller checks gnuplot_available() first.
DrawnPlots draw_plots(const std::filesystem::path& dir, const std::vector<PlotScript>& scripts);

}  // namespace afmpc
