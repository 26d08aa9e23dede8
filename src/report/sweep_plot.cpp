// The figure of a sweep campaign (sweep_run.hpp sweep_plot): the data are written into the
// script, so it redraws without the CSVs.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>

#include "afmpc/report/plot_style.hpp"
#include "afmpc/report/sweep_run.hpp"

namespace afmpc {
namespace {

/// Mean and p95 of rmse_norm over the draws of setting s, controller c.
ChannelStats norm_stats(const SweepPartial& p, std::size_t s, std::size_t c) {
  std::vector<double> values;
  for (long d = 0; d < p.draws; ++d)
    values.push_back(p.rows[s * static_cast<std::size_t>(p.draws) + static_cast<std::size_t>(d)]
                         .metrics[c][kRmseNormMetric]);
  return channel_stats(values);
}

/// `text` shown as written in an enhanced-text label (a key's _ is not a subscript).
std::string literal_label(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::string_view("_^{}@&~").find(c) != std::string_view::npos) out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

/// The value as a number when the whole text is one.
std::optional<double> number_of(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

/// "set xtics (...)" (or ytics) naming positions 0 .. n-1 by the values of axis `a`.
std::string value_tics(const char* axis, const std::vector<std::string>& values) {
  std::string s = fmt::format("set {}tics noenhanced (", axis);
  for (std::size_t i = 0; i < values.size(); ++i)
    s += fmt::format("{}{} {}", i == 0 ? "" : ", ", gnuplot_quoted(values[i]), i);
  return s + ")\n";
}

PlotScript line_plot(const SweepPartial& p) {
  const std::string svg = "sweep_rmse_norm.svg";
  std::vector<std::string> values;
  bool numeric = true;
  for (const SweepSetting& setting : p.settings) {
    values.push_back(setting[0].value);
    numeric = numeric && number_of(setting[0].value).has_value();
  }
  std::size_t longest = 0;
  for (const std::string& label : p.controllers) longest = std::max(longest, label.size());
  FigureLayout layout{1, std::max<std::size_t>(longest, 10)};
  layout.xlabel = literal_label(p.keys[0]);
  std::string s = layout.preamble(svg, fmt::format("{}: attitude RMSE against {} ({} draws per setting)",
                                                   p.scenario_name, p.keys[0], p.draws));
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    std::vector<std::array<double, 3>> points;
    for (std::size_t i = 0; i < p.settings.size(); ++i) {
      const ChannelStats st = norm_stats(p, i, c);
      points.push_back({numeric ? *number_of(values[i]) : static_cast<double>(i), st.mean, st.p95});
    }
    std::sort(points.begin(), points.end());  // random draws come in any order
    s += fmt::format("$c{} << EOD\n", c);
    for (const auto& [x, mean, p95] : points) s += fmt::format("{},{},{}\n", x, mean, p95);
    s += "EOD\n";
  }
  if (!numeric) s += value_tics("x", values);
  s += layout.panel(0, "mean (points) and p95 (thin dotted) over the draws", "‖r − y‖ RMSE [rad]", true);
  s += "plot ";
  const std::vector<CurveStyle> styles = controller_styles(p.controllers);
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    s += fmt::format(
        "{}$c{} using 1:2 with linespoints pt 7 ps 0.5 {} title {} noenhanced, \\\n     "
        "$c{} using 1:3 with lines lc rgb '{}' dt 3 lw 1 notitle",
        c == 0 ? "" : ", \\\n     ", c, styles[c].spec(), gnuplot_quoted(p.controllers[c]), c,
        styles[c].colour);
  }
  return {{svg, p.scenario_name + ": attitude-error RMSE (mean and p95 over the draws) against " + p.keys[0] +
                    "."},
          s + "\nunset multiplot\n"};
}

PlotScript heat_map(const SweepPartial& p) {
  const std::string svg = "sweep_heatmap.svg";
  std::vector<std::string> first;
  std::vector<std::string> second;
  for (const SweepSetting& setting : p.settings) {
    if (std::find(first.begin(), first.end(), setting[0].value) == first.end())
      first.push_back(setting[0].value);
    if (std::find(second.begin(), second.end(), setting[1].value) == second.end())
      second.push_back(setting[1].value);
  }
  FigureLayout layout{static_cast<int>(p.controllers.size()), 12};
  layout.xlabel = literal_label(p.keys[0]);
  std::string s = layout.preamble(
      svg, fmt::format("{}: mean attitude RMSE over {} draws per setting [rad]", p.scenario_name, p.draws));
  s += "set palette defined (0 '#FFFFCC', 0.5 '#FD8D3C', 1 '#800026')\n";
  s += value_tics("x", first) + value_tics("y", second);
  s += fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n", first.size() - 0.5, second.size() - 0.5);
  for (std::size_t c = 0; c < p.controllers.size(); ++c) {
    s += fmt::format("$h{} << EOD\n", c);
    for (std::size_t i = 0; i < p.settings.size(); ++i) {
      s += fmt::format("{},{},{}\n", i / second.size(), i % second.size(), norm_stats(p, i, c).mean);
      if (i % second.size() + 1 == second.size()) s += "\n";
    }
    s += "EOD\n";
    s += layout.panel(static_cast<int>(c), literal_label(p.controllers[c]), literal_label(p.keys[1]), false);
    s += fmt::format(
        "plot $h{} using 1:2:(0.5):(0.5):3 with boxxyerror fillstyle solid 1 noborder lc palette notitle\n",
        c);
  }
  return {{svg, p.scenario_name + ": mean attitude-error RMSE per (" + p.keys[0] + ", " + p.keys[1] + ")."},
          s + "unset multiplot\n"};
}

}  // namespace

std::optional<PlotScript> sweep_plot(const SweepPartial& complete) {
  if (complete.keys.size() == 1) return line_plot(complete);
  // Two grid axes and no random block: setting i is (i / n1, i % n1).
  if (complete.keys.size() == 2 && complete.grid_keys == 2) return heat_map(complete);
  return std::nullopt;
}

}  // namespace afmpc
