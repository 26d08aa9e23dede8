#pragma once
/// The look shared by every figure afmpc draws with gnuplot: font, palette and dash patterns per
/// controller, the panel layout with the legend in its own column, and y ranges with a floor.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace afmpc {

/// How one controller's curves are drawn: an RGB colour and a gnuplot dash pattern.
struct CurveStyle {
  std::string colour;  ///< "#rrggbb"
  std::string dash;    ///< gnuplot dash type: "1" (solid) or "(on,off,...)"
  /// "lc rgb '#rrggbb' dt ... lw W" for a plot element.
  [[nodiscard]] std::string spec(double line_width = 2.0) const;
};

/// One style per label, in the order given. The paper's controllers always get the same style
/// (do-afmpc, afmpc, mpc, pid take the first four of eight); any other label takes the next free
/// one in order of appearance. Up to 8 labels get 8 distinct colours (none pale) with dash
/// patterns that differ between similar colours; further labels repeat a colour with another
/// dash, so (colour, dash) pairs stay distinct up to 40 labels.
std::vector<CurveStyle> controller_styles(const std::vector<std::string>& labels);

/// The reference, or the true disturbance: a wide light-grey line under the controllers' curves.
std::string reference_spec();

/// `text` as a gnuplot single-quoted string (a quote inside is doubled).
std::string gnuplot_quoted(std::string_view text);

/// The 1-based gnuplot column of `name` in a comma-separated CSV header line; 0 when absent.
int csv_column(std::string_view header, std::string_view name);

/// A figure of `panels` panels stacked vertically, with a legend column on the right wide
/// enough for `longest_legend` characters; the SVG canvas grows with both.
struct FigureLayout {
  int panels = 1;
  std::size_t longest_legend = 10;
  int tick_band_px = 36;            ///< room under each panel for its x tic labels
  std::string xlabel = "time [s]";  ///< under the bottom panel
  /// The terminal, output file, title and fixed settings: the start of the script.
  [[nodiscard]] std::string preamble(const std::string& svg, const std::string& title) const;
  /// Margins of panel `index` (0 = top), its title and ylabel; the legend (panel 0 only) goes
  /// to the right column at the top of the panel, outside the data. The x label is on the
  /// bottom panel only.
  [[nodiscard]] std::string panel(int index, const std::string& title, const std::string& ylabel,
                                  bool legend) const;
  [[nodiscard]] int width_px() const;
  [[nodiscard]] int height_px() const;
  /// Width of a panel's data area, and of `chars` characters of text [px].
  static int plot_width_px();
  static double text_width_px(std::size_t chars);
};

/// The y range of a panel whose curves span [lo, hi]: "set autoscale y" when the span is at
/// least 2 floor; else a range of half-width floor around the data — symmetric about 0
/// ([-max(floor, |x|max), +...]) when the data lie within 2 floor of 0 — so a channel where
/// nothing happens shows a flat line, not round-off noise. NaN bounds (no data) count as 0.
std::string y_range(double lo, double hi, double floor);

/// Smallest y half-range of an angle or angle-error panel [rad].
inline constexpr double kAngleFloorRad = 1e-3;
/// Smallest y half-range of a torque panel, as a fraction of the input bound.
inline constexpr double kTorqueFloorOfBound = 1e-2;
/// Smallest y half-range of a disturbance panel, as a fraction of the input bound.
inline constexpr double kDisturbanceFloorOfBound = 1e-4;

/// Running minimum and maximum of the values a panel shows.
struct Extent {
  double lo = 0.0;
  double hi = 0.0;
  bool empty = true;
  void add(double v);
  [[nodiscard]] std::string y_range(double floor) const;
};

}  // namespace afmpc
