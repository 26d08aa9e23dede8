// The gnuplot scripts of a scenario's figures (issue 13): readable text, a y label on every
// panel, one distinct style per controller, the legend outside the data, a floor on flat
// channels, and a tracking-error figure that plots reference minus output.
#include "afmpc/report/plots.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/plot_style.hpp"
#include "afmpc/report/scenario_runner.hpp"

namespace afmpc {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(AFMPC_SOURCE_DIR) / "scenarios";

/// A scenario and its runs (the runs point into the scenario, so both are kept).
struct Runs {
  Scenario scenario;
  std::vector<io::RunRecord> runs;
};

/// E3 (eight controllers, an observer, adaptive horizons) cut to 2 s.
const Runs& e3_runs() {
  static const Runs r = [] {
    Runs out;
    out.scenario =
        io::load_scenario(kScenarios / "e3_disturbance.yaml", {io::parse_override("duration_s=2")});
    out.runs = run_scenario(out.scenario, {});
    return out;
  }();
  return r;
}

/// Nothing happens: zero reference, state and disturbance.
const Runs& flat_runs() {
  static const Runs r = [] {
    const auto file = std::filesystem::temp_directory_path() / "afmpc_plots_test_flat.yaml";
    std::ofstream(file) << "name: flat\nduration_s: 2\ncontrollers: [pid, do-afmpc]\n";
    Runs out;
    out.scenario = io::load_scenario(file);
    out.runs = run_scenario(out.scenario, {});
    std::filesystem::remove(file);
    return out;
  }();
  return r;
}

std::vector<PlotScript> scripts_of(const Runs& r) {
  return trajectory_plot_scripts(r.scenario.name, r.runs, "", input_bounds(r.scenario.nominal));
}

const PlotScript& figure(const std::vector<PlotScript>& scripts, const std::string& svg) {
  for (const PlotScript& p : scripts) {
    if (p.plot.svg == svg) return p;
  }
  throw std::runtime_error("no figure " + svg);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(PlotScripts, DrawEveryFigureOfAScenario) {
  std::set<std::string> names;
  for (const PlotScript& p : scripts_of(e3_runs())) names.insert(p.plot.svg);
  EXPECT_EQ(names, (std::set<std::string>{"attitude.svg", "error.svg", "torques.svg", "horizon.svg",
                                          "disturbance.svg"}));
  // A folder prefix names the CSVs and the SVG inside it.
  const auto in_folder =
      trajectory_plot_scripts("E3", e3_runs().runs, "E3", input_bounds(e3_runs().scenario.nominal));
  EXPECT_EQ(in_folder.front().plot.svg, "E3/attitude.svg");
  EXPECT_NE(in_folder.front().script.find("'E3/pid.csv'"), std::string::npos);
}

TEST(PlotScripts, WriteGreekLettersInUtf8WithAFontThatHasThem) {
  for (const PlotScript& p : scripts_of(e3_runs())) {
    EXPECT_EQ(p.script.find("{/Symbol"), std::string::npos) << p.plot.svg;
    EXPECT_NE(p.script.find("set encoding utf8"), std::string::npos) << p.plot.svg;
    EXPECT_NE(p.script.find("font 'DejaVu Sans,"), std::string::npos) << p.plot.svg;
  }
  const std::string attitude = figure(scripts_of(e3_runs()), "attitude.svg").script;
  for (const char* greek : {"'φ [rad]'", "'θ [rad]'", "'ψ [rad]'"})
    EXPECT_NE(attitude.find(greek), std::string::npos) << greek;
}

TEST(PlotScripts, EveryPanelHasAYLabelAndRoomForIt) {
  for (const PlotScript& p : scripts_of(e3_runs())) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(p.script, m, std::regex(R"(set terminal svg size ([0-9]+),)")))
        << p.plot.svg;
    const double width_px = std::stod(m[1]);
    bool labelled = false;
    int panels = 0;
    for (const std::string& line : lines(p.script)) {
      if (line.rfind("set ylabel '", 0) == 0) labelled = line.rfind("set ylabel ''", 0) != 0;
      if (line.rfind("plot ", 0) == 0) {
        EXPECT_TRUE(labelled) << p.plot.svg << " panel " << panels;
        labelled = false;
        ++panels;
      }
      // The left margin leaves at least 100 px for tic labels and the y label.
      if (std::regex_search(line, m, std::regex(R"(^set lmargin at screen ([0-9.]+))"))) {
        EXPECT_GE(std::stod(m[1]) * width_px, 100.0) << p.plot.svg;
      }
    }
    EXPECT_EQ(panels, p.plot.svg == "horizon.svg" ? 1 : 3) << p.plot.svg;
  }
}

TEST(PlotScripts, KeepTheLegendRightOfTheData) {
  for (const PlotScript& p : scripts_of(e3_runs())) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(p.script, m, std::regex(R"(set rmargin at screen ([0-9.]+))")))
        << p.plot.svg;
    const double right = std::stod(m[1]);
    ASSERT_TRUE(std::regex_search(p.script, m, std::regex(R"(set key at screen ([0-9.]+),[0-9.]+ left top)")))
        << p.plot.svg;
    EXPECT_GT(std::stod(m[1]), right) << p.plot.svg;
    EXPECT_EQ(p.script.find("set key inside"), std::string::npos);
  }
}

/// label -> the "lc rgb '#...' dt ..." of its curves in `script`.
std::multimap<std::string, std::string> curve_styles(const std::string& script) {
  std::multimap<std::string, std::string> out;
  const std::regex curve(R"(lc rgb '(#[0-9A-F]{6})' dt (\S+) lw [0-9.]+ title '([^']+)')");
  for (std::sregex_iterator it(script.begin(), script.end(), curve), end; it != end; ++it) {
    std::string label = (*it)[3];
    if (const auto at = label.find(" estimate"); at != std::string::npos) label.resize(at);
    out.emplace(label, std::string((*it)[1]) + " " + std::string((*it)[2]));
  }
  return out;
}

TEST(PlotScripts, GiveEachControllerOneDistinctStyleInEveryFigure) {
  std::map<std::string, std::string> style_of;
  for (const PlotScript& p : scripts_of(e3_runs())) {
    for (const auto& [label, style] : curve_styles(p.script)) {
      if (label == "reference" || label == "true d" || label == "bound") continue;
      const auto [it, inserted] = style_of.emplace(label, style);
      EXPECT_EQ(it->second, style) << label << " changes style in " << p.plot.svg;
    }
  }
  ASSERT_EQ(style_of.size(), 9u);  // the nine controllers of E3 (with do-afmpc-plus)
  std::set<std::string> distinct;
  for (const auto& [label, style] : style_of) distinct.insert(style);
  EXPECT_EQ(distinct.size(), 9u);
}

/// Relative luminance of "#rrggbb" (sRGB, WCAG).
double luminance(const std::string& colour) {
  double l = 0.0;
  const double weight[3] = {0.2126, 0.7152, 0.0722};
  for (int i = 0; i < 3; ++i) {
    const double c = std::stoi(colour.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
    l += weight[i] * (c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  }
  return l;
}

TEST(PlotStyle, EightControllersGetEightColoursNonePaleAndThePapersKeepTheirs) {
  const std::vector<std::string> labels = {"a", "b", "do-afmpc", "c", "pid", "d", "mpc", "afmpc"};
  const std::vector<CurveStyle> styles = controller_styles(labels);
  std::set<std::string> colours;
  for (const CurveStyle& s : styles) {
    colours.insert(s.colour);
    EXPECT_LT(luminance(s.colour), 0.5) << s.colour << " is too pale on white";
  }
  EXPECT_EQ(colours.size(), 8u);
  // The paper's controllers look the same whatever else runs, and in whatever order.
  const std::vector<CurveStyle> paper = controller_styles({"pid", "mpc", "afmpc", "do-afmpc"});
  EXPECT_EQ(styles[4].spec(), paper[0].spec());
  EXPECT_EQ(styles[6].spec(), paper[1].spec());
  EXPECT_EQ(styles[7].spec(), paper[2].spec());
  EXPECT_EQ(styles[2].spec(), paper[3].spec());
  // Beyond eight, (colour, dash) pairs stay distinct.
  std::vector<std::string> many;
  for (int i = 0; i < 40; ++i) many.push_back(fmt::format("c{}", i));
  std::set<std::string> pairs;
  for (const CurveStyle& s : controller_styles(many)) pairs.insert(s.spec());
  EXPECT_EQ(pairs.size(), 40u);
}

TEST(PlotScripts, GiveAFlatChannelTheFloorRangeNotRoundOffNoise) {
  const auto scripts = scripts_of(flat_runs());
  for (const char* svg : {"attitude.svg", "error.svg"}) {
    const std::string& s = figure(scripts, svg).script;
    std::size_t count = 0;
    for (const std::string& line : lines(s)) count += line == "set yrange [-0.001:0.001]" ? 1 : 0;
    EXPECT_EQ(count, 3u) << svg;  // kAngleFloorRad on each channel
    EXPECT_EQ(s.find("set autoscale y"), std::string::npos) << svg;
  }
  const InputBounds b = input_bounds(flat_runs().scenario.nominal);
  const std::string& torques = figure(scripts, "torques.svg").script;
  for (int c = 0; c < 3; ++c) {
    const double r = kTorqueFloorOfBound * b.upper(c);
    EXPECT_NE(torques.find(fmt::format("set yrange [{:.6g}:{:.6g}]", -r, r)), std::string::npos) << c;
  }
  EXPECT_EQ(y_range(-1e-20, 3e-20, 1e-3), "set yrange [-0.001:0.001]\n");
  EXPECT_EQ(y_range(0.3 - 1e-17, 0.3 + 1e-17, 1e-3), "set yrange [0.299:0.301]\n");
  EXPECT_EQ(y_range(-0.2, 0.3, 1e-3), "set autoscale y\n");
  // The range always holds the data near zero.
  EXPECT_EQ(y_range(0.0005, 0.0019, 1e-3), "set yrange [-0.0019:0.0019]\n");
}

/// 1-based gnuplot column of `name` in the run CSV header, found independently of the library.
int header_column(const std::string& name) {
  const std::vector<std::string> header = [] {
    std::vector<std::string> out;
    std::istringstream in(io::trajectory_csv_header(0));
    for (std::string field; std::getline(in, field, ',');) out.push_back(field);
    return out;
  }();
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin()) + 1;
}

TEST(PlotScripts, ErrorFigurePlotsReferenceMinusOutputPerChannel) {
  const auto scripts = scripts_of(e3_runs());
  const std::string& s = figure(scripts, "error.svg").script;
  const char* channels[3] = {"phi", "theta", "psi"};
  for (const char* channel : channels) {
    const std::string using_ =
        fmt::format("using {}:(${}-${})", header_column("t_s"), header_column(std::string("r_") + channel),
                    header_column(channel));
    std::size_t count = 0;
    for (std::size_t at = s.find(using_); at != std::string::npos; at = s.find(using_, at + 1)) ++count;
    EXPECT_EQ(count, e3_runs().runs.size()) << using_;  // one curve per controller
  }
  for (const char* name : {"t_s", "phi", "r_psi", "u2", "d3", "Np", "d_hat1"})
    EXPECT_EQ(trajectory_column(name), header_column(name)) << name;
  EXPECT_THROW((void)trajectory_column("nope"), std::logic_error);
}

}  // namespace
}  // namespace afmpc
