#pragma once
/// SVG plots of an experiment's runs, drawn by gnuplot from the run CSVs (paper §5 figures).
#include <filesystem>
#include <string>
#include <vector>

#include "afmpc/model/input_bounds.hpp"
#include "afmpc/report/reproduction.hpp"

namespace afmpc {

/// One plot the report shows: the SVG file (relative to the output folder) and its caption.
struct PlotFile {
  std::string svg;
  std::string caption;
};

/// The gnuplot scripts of one experiment whose run CSVs are `<dir>/<label>.csv`:
///  attitude vs reference per channel, applied torques with their bounds, Np(t) of the
///  controllers with a horizon, and d̂ vs the true disturbance for the controllers with an
///  observer. Each entry pairs a plot with the script that draws it.
struct PlotScript {
  PlotFile plot;
  std::string script;
};
std::vector<PlotScript> experiment_plot_scripts(const ExperimentResult& experiment, const std::string& dir,
                                                const InputBounds& bounds);

/// The gnuplot script of histograms of per-draw RMSE samples (one panel per channel), for E4's
/// Monte Carlo: `data` is a CSV file with a header `controller,phi,theta,psi`.
std::string rmse_distribution_script(const std::string& data_csv, const std::string& svg,
                                     const std::vector<std::string>& controllers);

/// Whether `gnuplot` can be run here.
bool gnuplot_available();

/// Runs gnuplot on `script` (written to `script_path`) in folder `dir`. Returns "" on success,
/// else the reason (gnuplot's exit status).
std::string run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script_path,
                        const std::string& script);

}  // namespace afmpc
