#include "afmpc/report/plot_distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "afmpc/report/plot_style.hpp"

namespace afmpc {
namespace {

constexpr const char* kChannels[3] = {"roll", "pitch", "yaw"};
constexpr const char* kSymbols[3] = {"φ", "θ", "ψ"};
constexpr const char* kChannelColumns[3] = {"phi", "theta", "psi"};

/// "set xtics (...)" naming each box; rotated when the names do not fit under their boxes.
std::string box_tics(const std::vector<std::string>& labels, bool rotate) {
  std::string s = "set xtics nomirror noenhanced" + std::string(rotate ? " rotate by 30 right" : "") + " (";
  for (std::size_t i = 0; i < labels.size(); ++i)
    s += fmt::format("{}{} {}", i == 0 ? "" : ", ", gnuplot_quoted(labels[i]), i + 1);
  return s + ")\n";
}

}  // namespace

int draws_rmse_column(const MonteCarloSummary& summary, std::size_t controller, int channel) {
  MonteCarloSummary header_only = summary;
  header_only.results.clear();
  const std::string csv = draws_csv(header_only);
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string name = summary.controllers.at(controller).label + "_rmse_" + kChannelColumns[channel];
  const int column = csv_column(header, name);
  if (column != 0) return column;
  throw std::logic_error("draws_rmse_column: no column " + name + " in draws.csv");
}

PlotScript rmse_distribution_plot(const MonteCarloSummary& summary, const std::string& title,
                                  const std::string& folder) {
  const auto path = [&](const std::string& name) { return folder.empty() ? name : folder + "/" + name; };
  const std::string svg = path("rmse_distribution.svg");
  std::vector<std::string> labels;
  std::size_t longest = 0;
  for (const ControllerMonteCarlo& c : summary.controllers) {
    labels.push_back(c.label);
    longest = std::max(longest, c.label.size());
  }
  const std::vector<CurveStyle> styles = controller_styles(labels);
  const std::size_t n = std::max<std::size_t>(labels.size(), 1);
  const bool rotate =
      FigureLayout::text_width_px(longest) > 0.9 * FigureLayout::plot_width_px() / static_cast<double>(n);
  FigureLayout layout{3, 0};
  layout.xlabel = "";
  if (rotate) layout.tick_band_px += static_cast<int>(0.5 * FigureLayout::text_width_px(longest));
  std::string s = layout.preamble(
      svg, fmt::format("{}: RMSE over {} draws (box: quartiles; whiskers: 1.5 IQR)", title, summary.draws));
  s += "set style boxplot outliers pointtype 7\nset pointsize 0.4\nset boxwidth 0.5\n";
  s += fmt::format("set xrange [0.4:{}]\n", static_cast<double>(n) + 0.6) + box_tics(labels, rotate);
  for (int c = 0; c < 3; ++c) {
    Extent extent;
    for (const ControllerMonteCarlo& m : summary.controllers) {
      for (const Output& r : m.per_draw_rmse) extent.add(r(c));
    }
    s += layout.panel(c, kChannels[c], fmt::format("{} RMSE [rad]", kSymbols[c]), false);
    s += extent.hi < kAngleFloorRad ? fmt::format("set yrange [0:{}]\n", kAngleFloorRad)
                                    : extent.y_range(kAngleFloorRad);
    s += "plot ";
    for (std::size_t i = 0; i < labels.size(); ++i) {
      s += fmt::format(
          "{}{} every ::1 using ({}):{} with boxplot lc rgb '{}' lw 1.5 fillstyle solid 0.3 "
          "border lc rgb '{}' notitle",
          i == 0 ? "" : ", \\\n     ", gnuplot_quoted(path("draws.csv")), i + 1,
          draws_rmse_column(summary, i, c), styles[i].colour, styles[i].colour);
    }
    s += "\n";
  }
  return {{svg, title + ": distribution of each RMSE over the Monte Carlo draws (box: quartiles) [rad]."},
          s + "unset multiplot\n"};
}

}  // namespace afmpc
