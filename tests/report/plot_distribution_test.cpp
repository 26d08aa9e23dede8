// The Monte Carlo figure (issue 13): one box per controller and channel, read from the columns
// of draws.csv that hold that controller's RMSE, a y label on every panel.
#include "afmpc/report/plot_distribution.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc {
namespace {

const MonteCarloSummary& campaign() {
  static const MonteCarloSummary summary = [] {
    const Scenario s = io::load_scenario(
        std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios" / "e4_uncertainty_montecarlo.yaml",
        {io::parse_override("duration_s=2"), io::parse_override("metrics.transient_s=0")});
    MonteCarloOptions options;
    options.draws = 3;
    return run_monte_carlo(s, options);
  }();
  return summary;
}

TEST(RmseDistributionPlot, ReadsEachControllersRmseColumnsOfDrawsCsv) {
  const MonteCarloSummary& mc = campaign();
  const std::string header = draws_csv(mc).substr(0, draws_csv(mc).find('\n'));
  std::vector<std::string> names;
  std::istringstream in(header);
  for (std::string field; std::getline(in, field, ',');) names.push_back(field);
  const PlotScript p = rmse_distribution_plot(mc, "E4MC", "E4MC");
  EXPECT_EQ(p.plot.svg, "E4MC/rmse_distribution.svg");
  const char* channels[3] = {"phi", "theta", "psi"};
  for (std::size_t k = 0; k < mc.controllers.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const int column = draws_rmse_column(mc, k, c);
      ASSERT_GE(column, 1);
      EXPECT_EQ(names.at(static_cast<std::size_t>(column - 1)),
                mc.controllers[k].label + "_rmse_" + channels[c]);
      EXPECT_NE(
          p.script.find(fmt::format("'E4MC/draws.csv' every ::1 using ({}):{} with boxplot", k + 1, column)),
          std::string::npos)
          << mc.controllers[k].label << " " << channels[c];
    }
  }
}

TEST(RmseDistributionPlot, LabelsEveryPanelInUtf8) {
  const std::string s = rmse_distribution_plot(campaign(), "E4MC", "").script;
  EXPECT_EQ(s.find("{/Symbol"), std::string::npos);
  for (const char* label :
       {"set ylabel 'φ RMSE [rad]'", "set ylabel 'θ RMSE [rad]'", "set ylabel 'ψ RMSE [rad]'"})
    EXPECT_NE(s.find(label), std::string::npos) << label;
  std::size_t plots = 0;
  for (std::size_t at = s.find("\nplot "); at != std::string::npos; at = s.find("\nplot ", at + 1)) ++plots;
  EXPECT_EQ(plots, 3u);
  EXPECT_NE(s.find("set xtics nomirror noenhanced ('pid' 1, 'mpc' 2, 'afmpc' 3, 'do-afmpc' 4, "
                   "'do-afmpc-plus' 5)"),
            std::string::npos);
}

}  // namespace
}  // namespace afmpc
