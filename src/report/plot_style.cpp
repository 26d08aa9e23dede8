#include "afmpc/report/plot_style.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace afmpc {
namespace {

// Okabe-Ito colours without the pale yellow, plus wine and black: distinct on white and for
// the common colour-vision deficiencies. Similar colours (vermillion/orange, blue/sky blue,
// purple/wine) get different dash patterns.
constexpr std::array<const char*, 8> kColours = {"#D55E00", "#0072B2", "#009E73", "#AA4499",
                                                 "#E69F00", "#56B4E9", "#882255", "#000000"};
constexpr std::array<const char*, 5> kDashes = {"1", "(8,4)", "(10,3,2,3)", "(2,3)", "(12,3,2,3,2,3)"};
constexpr std::array<std::size_t, 8> kDashOfSlot = {0, 0, 1, 2, 1, 2, 3, 4};
// The paper's controllers keep their slot whatever else a scenario runs.
constexpr std::array<const char*, 4> kReserved = {"do-afmpc", "afmpc", "mpc", "pid"};

CurveStyle slot_style(std::size_t slot) {
  const std::size_t colour = slot % kColours.size();
  const std::size_t round = slot / kColours.size();
  return {kColours[colour], kDashes[(kDashOfSlot[colour] + round) % kDashes.size()]};
}

// Layout in pixels.
constexpr int kLeftPx = 105;  // tic labels up to ~9 characters and the y label
constexpr int kPlotWidthPx = 640;
constexpr int kLegendGapPx = 25;
constexpr int kTitleBandPx = 40;
constexpr int kPanelTitlePx = 24;
constexpr int kPanelHeightPx = 200;
constexpr int kXLabelPx = 30;
constexpr double kCharPx = 7.0;  // DejaVu Sans 11 pt, an average character

std::string number(double v) { return fmt::format("{:.6g}", v); }

}  // namespace

std::string CurveStyle::spec(double line_width) const {
  return fmt::format("lc rgb '{}' dt {} lw {}", colour, dash, line_width);
}

std::vector<CurveStyle> controller_styles(const std::vector<std::string>& labels) {
  std::vector<std::size_t> slots(labels.size(), SIZE_MAX);
  std::vector<bool> taken;
  const auto take = [&](std::size_t slot) {
    if (taken.size() <= slot) taken.resize(slot + 1, false);
    taken[slot] = true;
  };
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto* it = std::find(kReserved.begin(), kReserved.end(), labels[i]);
    const bool first = std::find(labels.begin(), labels.begin() + static_cast<long>(i), labels[i]) ==
                       labels.begin() + static_cast<long>(i);
    if (it != kReserved.end() && first) {
      slots[i] = static_cast<std::size_t>(it - kReserved.begin());
      take(slots[i]);
    }
  }
  std::size_t next = 0;
  for (std::size_t& slot : slots) {
    if (slot != SIZE_MAX) continue;
    while (next < taken.size() && taken[next]) ++next;
    slot = next;
    take(slot);
  }
  std::vector<CurveStyle> styles;
  styles.reserve(slots.size());
  for (const std::size_t slot : slots) styles.push_back(slot_style(slot));
  return styles;
}

std::string reference_spec() { return "lc rgb '#BBBBBB' dt 1 lw 5"; }

std::string gnuplot_quoted(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'')
      out += "''";
    else
      out += c == '\n' ? ' ' : c;
  }
  return out + "'";
}

int csv_column(std::string_view header, std::string_view name) {
  int column = 1;
  std::size_t start = 0;
  while (start <= header.size()) {
    const std::size_t end = std::min(header.find(',', start), header.size());
    if (header.substr(start, end - start) == name) return column;
    start = end + 1;
    ++column;
  }
  return 0;
}

int FigureLayout::plot_width_px() { return kPlotWidthPx; }

double FigureLayout::text_width_px(std::size_t chars) { return kCharPx * static_cast<double>(chars); }

int FigureLayout::width_px() const {
  const int legend = 60 + static_cast<int>(text_width_px(longest_legend));
  return kLeftPx + kPlotWidthPx + kLegendGapPx + legend;
}

int FigureLayout::height_px() const {
  return kTitleBandPx + panels * (kPanelTitlePx + kPanelHeightPx + tick_band_px) + kXLabelPx;
}

std::string FigureLayout::preamble(const std::string& svg, const std::string& title) const {
  // afmpc runs the script with afmpc_to_stdout defined and writes the SVG itself, atomically.
  return fmt::format(
      "# Redraw {0}: run `gnuplot {1}` in the output folder.\n"
      "set encoding utf8\n"
      "set terminal svg size {2},{3} dynamic enhanced font 'DejaVu Sans,11' background rgb 'white'\n"
      "if (!exists('afmpc_to_stdout')) set output {4}\n"
      "set datafile separator ','\nset grid lc rgb '#DDDDDD' lw 1\n"
      "set multiplot title {5} font ',13' noenhanced\n",
      svg, std::filesystem::path(svg).replace_extension(".gp").string(), width_px(), height_px(),
      gnuplot_quoted(svg), gnuplot_quoted(title));
}

std::string FigureLayout::panel(int index, const std::string& title, const std::string& ylabel,
                                bool legend) const {
  const double w = width_px();
  const double h = height_px();
  const int top = kTitleBandPx + index * (kPanelTitlePx + kPanelHeightPx + tick_band_px) + kPanelTitlePx;
  const double left = kLeftPx / w;
  const double right = (kLeftPx + kPlotWidthPx) / w;
  const double upper = 1.0 - top / h;
  std::string s = fmt::format(
      "set lmargin at screen {0:.4f}\nset rmargin at screen {1:.4f}\nset tmargin at screen {2:.4f}\n"
      "set bmargin at screen {3:.4f}\nset title {4}\nset ylabel {5} offset 0.5,0\n",
      left, right, upper, 1.0 - (top + kPanelHeightPx) / h, gnuplot_quoted(title), gnuplot_quoted(ylabel));
  s += legend ? fmt::format(
                    "set key at screen {:.4f},{:.4f} left top Left reverse samplen 4 spacing 1.2 box "
                    "noenhanced\n",
                    (kLeftPx + kPlotWidthPx + kLegendGapPx) / w, upper)
              : "unset key\n";
  s += index == panels - 1 ? "set xlabel " + gnuplot_quoted(xlabel) + "\n" : "unset xlabel\n";
  return s;
}

std::string y_range(double lo, double hi, double floor) {
  if (!std::isfinite(lo)) lo = 0.0;
  if (!std::isfinite(hi)) hi = 0.0;
  if (hi - lo >= 2.0 * floor) return "set autoscale y\n";
  const double peak = std::max(std::abs(lo), std::abs(hi));
  if (peak <= 2.0 * floor) {
    const double r = std::max(floor, peak);
    return "set yrange [" + number(-r) + ":" + number(r) + "]\n";
  }
  const double mid = 0.5 * (lo + hi);
  return "set yrange [" + number(mid - floor) + ":" + number(mid + floor) + "]\n";
}

void Extent::add(double v) {
  if (!std::isfinite(v)) return;
  lo = empty ? v : std::min(lo, v);
  hi = empty ? v : std::max(hi, v);
  empty = false;
}

std::string Extent::y_range(double floor) const { return afmpc::y_range(lo, hi, floor); }

}  // namespace afmpc
