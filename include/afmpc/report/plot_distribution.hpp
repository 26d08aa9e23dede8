#pragma once
/// The figure of a Monte Carlo campaign: the distribution of each controller's RMSE over the
/// draws, as box plots, one panel per channel (paper §5, E4).
#include <cstddef>
#include <string>

#include "afmpc/report/monte_carlo_run.hpp"
#include "afmpc/report/plot_output.hpp"

namespace afmpc {

/// The gnuplot script of `<folder>/rmse_distribution.svg`, read from the campaign's
/// `<folder>/draws.csv` (draws_csv; `folder` relative to where gnuplot runs, "" for that folder
/// itself): per channel one box per controller (quartiles, whiskers at 1.5 IQR, the draws
/// beyond them as points), each in its controller's colour (controller_styles). Titled
/// "<title>: ...".
PlotScript rmse_distribution_plot(const MonteCarloSummary& summary, const std::string& title,
                                  const std::string& folder);

/// The 1-based column of controller `controller`'s RMSE of channel `channel` (0 phi, 1 theta,
/// 2 psi) in draws_csv(summary), as gnuplot counts.
int draws_rmse_column(const MonteCarloSummary& summary, std::size_t controller, int channel);

}  // namespace afmpc
