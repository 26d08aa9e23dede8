#pragma once
/// SVG figures of a scenario's runs, drawn by gnuplot from the run CSVs (paper §5 figures), for
/// any scenario and any set of controllers. The look is in plot_style.hpp.
#include <string>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/report/plot_output.hpp"

namespace afmpc {

/// The gnuplot scripts of the runs of one scenario whose CSVs are `<folder>/<label>.csv`
/// (`folder` relative to where gnuplot runs; "" for that folder itself), each figure titled
/// "<title>: ...", one panel per channel:
///  attitude.svg      attitude against the reference;
///  error.svg         tracking error, reference minus output;
///  torques.svg       applied torques with their bounds (`bounds`);
///  horizon.svg       Np(t) of the controllers with an adaptive horizon (when there are any);
///  disturbance.svg   d̂ against the true disturbance, for the runs whose controller reports an
///                    estimate (when there are any).
/// Each controller keeps its style (controller_styles) in every figure.
std::vector<PlotScript> trajectory_plot_scripts(const std::string& title,
                                                const std::vector<io::RunRecord>& runs,
                                                const std::string& folder, const InputBounds& bounds);

/// The 1-based column of `name` in io::trajectory_csv_header, as gnuplot counts. Throws
/// std::logic_error for a name that is not a column.
int trajectory_column(const std::string& name);

}  // namespace afmpc
