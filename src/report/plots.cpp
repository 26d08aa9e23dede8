#include "afmpc/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "afmpc/report/plot_style.hpp"

namespace afmpc {
namespace {

constexpr const char* kChannels[3] = {"roll", "pitch", "yaw"};
constexpr const char* kSymbols[3] = {"φ", "θ", "ψ"};
constexpr const char* kAngleColumns[3] = {"phi", "theta", "psi"};
// Unicode subscripts: some SVG renderers drop the space after an enhanced-text subscript.
constexpr const char* kSubscripts[3] = {"₁", "₂", "₃"};
constexpr int kAngleState[3] = {0, 2, 4};  // phi, theta, psi in the state (phi, p, theta, q, psi, r)

/// One element of a plot command: a CSV's columns, or a function when `file` is empty.
struct Curve {
  std::string file;
  std::string columns;  // "1:2" or "1:($8-$2)"; the expression itself for a function
  std::string with;
  std::string spec;
  std::string title;  // empty: notitle
};

std::string plot_command(const std::vector<Curve>& curves) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    if (i > 0) s += ", \\\n     ";
    s += c.file.empty() ? c.columns : fmt::format("{} every ::1 using {}", gnuplot_quoted(c.file), c.columns);
    s += fmt::format(" with {} {} {}", c.with, c.spec,
                     c.title.empty() ? "notitle" : "title " + gnuplot_quoted(c.title));
  }
  return s + "\n";
}

/// What every figure of one set of runs shares.
struct FigureSet {
  std::string title;
  std::string folder;
  const std::vector<io::RunRecord>& runs;
  std::vector<CurveStyle> styles;
  InputBounds bounds;

  [[nodiscard]] std::string path(const std::string& name) const {
    return folder.empty() ? name : folder + "/" + name;
  }
  [[nodiscard]] std::string csv(std::size_t run) const { return path(runs[run].spec->label + ".csv"); }
  [[nodiscard]] FigureLayout layout(int panels, std::size_t suffix = 0) const {
    std::size_t longest = 9;  // "reference"
    for (const io::RunRecord& r : runs) longest = std::max(longest, r.spec->label.size() + suffix);
    return {panels, longest};
  }
  [[nodiscard]] std::string column(const std::string& name) const {
    return std::to_string(trajectory_column(name));
  }
};

PlotScript attitude(const FigureSet& f) {
  const std::string svg = f.path("attitude.svg");
  const FigureLayout layout = f.layout(3);
  std::string s = layout.preamble(svg, f.title + ": attitude and reference");
  for (int c = 0; c < 3; ++c) {
    Extent extent;
    for (const io::RunRecord& r : f.runs) {
      for (const TrajectorySample& k : r.trajectory.samples) {
        extent.add(k.x(kAngleState[c]));
        extent.add(k.reference(c));
      }
    }
    s += layout.panel(c, kChannels[c], fmt::format("{} [rad]", kSymbols[c]), c == 0);
    s += extent.y_range(kAngleFloorRad);
    const std::string t = f.column("t_s");
    std::vector<Curve> curves = {{f.csv(0), t + ":" + f.column(std::string("r_") + kAngleColumns[c]), "lines",
                                  reference_spec(), "reference"}};
    for (std::size_t i = 0; i < f.runs.size(); ++i) {
      curves.push_back({f.csv(i), t + ":" + f.column(kAngleColumns[c]), "lines", f.styles[i].spec(),
                        f.runs[i].spec->label});
    }
    s += plot_command(curves);
  }
  return {{svg, f.title + ": attitude against the reference (wide grey), per channel [rad]."},
          s + "unset multiplot\n"};
}

PlotScript tracking_error(const FigureSet& f) {
  const std::string svg = f.path("error.svg");
  const FigureLayout layout = f.layout(3);
  std::string s = layout.preamble(svg, f.title + ": tracking error (reference − output)");
  for (int c = 0; c < 3; ++c) {
    Extent extent;
    for (const io::RunRecord& r : f.runs) {
      for (const TrajectorySample& k : r.trajectory.samples) extent.add(k.reference(c) - k.x(kAngleState[c]));
    }
    s += layout.panel(c, kChannels[c], fmt::format("{0}_{{ref}}−{0} [rad]", kSymbols[c]), c == 0);
    s += extent.y_range(kAngleFloorRad);
    const std::string columns =
        fmt::format("{}:(${}-${})", f.column("t_s"), f.column(std::string("r_") + kAngleColumns[c]),
                    f.column(kAngleColumns[c]));
    std::vector<Curve> curves;
    for (std::size_t i = 0; i < f.runs.size(); ++i)
      curves.push_back({f.csv(i), columns, "lines", f.styles[i].spec(), f.runs[i].spec->label});
    s += plot_command(curves);
  }
  return {{svg, f.title + ": tracking error, reference minus output, per channel [rad]."},
          s + "unset multiplot\n"};
}

PlotScript torques(const FigureSet& f) {
  const std::string svg = f.path("torques.svg");
  const FigureLayout layout = f.layout(3);
  std::string s = layout.preamble(svg, f.title + ": applied torque");
  for (int c = 0; c < 3; ++c) {
    const double b = f.bounds.upper(c);
    // Zoom on the torques when they stay far inside the bounds; the bound is then in the title.
    double peak = 0.0;
    for (const io::RunRecord& r : f.runs) {
      for (const TrajectorySample& k : r.trajectory.samples) {
        if (std::isfinite(k.applied(c))) peak = std::max(peak, std::abs(k.applied(c)));
      }
    }
    const bool zoom = peak < 0.3 * b;
    const double range = zoom ? std::max(1.2 * peak, kTorqueFloorOfBound * b) : 1.15 * b;
    const std::string title =
        fmt::format("{} ({} ±{:.3g} N m{})", kChannels[c], zoom ? "bound" : "red: bound", b,
                    zoom ? ", beyond this scale" : "");
    s += layout.panel(c, title, fmt::format("u{} [N m]", kSubscripts[c]), c == 0);
    s += fmt::format("set yrange [{:.6g}:{:.6g}]\n", -range, range);
    std::vector<Curve> curves;
    if (zoom) {
      curves.push_back({"", "0", "lines", "lc rgb '#888888' dt 1 lw 1", ""});
    } else {
      curves.push_back({"", fmt::format("{}", b), "lines", "lc rgb '#E31A1C' dt (4,4) lw 1.5", "bound"});
      curves.push_back({"", fmt::format("{}", -b), "lines", "lc rgb '#E31A1C' dt (4,4) lw 1.5", ""});
    }
    const std::string columns = f.column("t_s") + ":" + f.column(fmt::format("u{}", c + 1));
    for (std::size_t i = 0; i < f.runs.size(); ++i)
      curves.push_back({f.csv(i), columns, "steps", f.styles[i].spec(), f.runs[i].spec->label});
    s += plot_command(curves);
  }
  return {{svg, f.title + ": applied (saturated, held) torques [N m]; the input bounds are drawn, or given "
                          "in the panel title where the torques stay far inside them."},
          s + "unset multiplot\n"};
}

bool has_adaptive_horizon(const io::RunRecord& run) {
  return run.spec->uses_mpc() && run.spec->mpc.horizon.rule != "fixed";
}

bool has_disturbance_estimate(const io::RunRecord& run) {
  return std::any_of(run.trajectory.samples.begin(), run.trajectory.samples.end(),
                     [](const TrajectorySample& k) { return k.diagnostics.disturbance_estimate_valid; });
}

PlotScript horizon(const FigureSet& f, const std::vector<std::size_t>& adaptive) {
  const std::string svg = f.path("horizon.svg");
  const FigureLayout layout = f.layout(1);
  int longest = 1;
  for (const std::size_t i : adaptive) {
    for (const TrajectorySample& k : f.runs[i].trajectory.samples)
      longest = std::max(longest, k.diagnostics.horizon);
  }
  std::string s = layout.preamble(svg, f.title + ": prediction horizon");
  // Headroom above the longest horizon: a curve at the maximum stays off the border.
  s += layout.panel(0, "", "Nₚ [samples]", true) + fmt::format("set yrange [0:{}]\n", longest + 2);
  std::vector<Curve> curves;
  curves.reserve(adaptive.size());
  for (const std::size_t i : adaptive) {
    curves.push_back({f.csv(i), f.column("t_s") + ":" + f.column("Np"), "steps", f.styles[i].spec(),
                      f.runs[i].spec->label});
  }
  s += plot_command(curves);
  return {{svg, f.title + ": prediction horizon Nₚ(t) of the adaptive controllers."},
          s + "unset multiplot\n"};
}

PlotScript disturbance(const FigureSet& f, const std::vector<std::size_t>& observed) {
  const std::string svg = f.path("disturbance.svg");
  const FigureLayout layout = f.layout(3, std::string(" estimate").size());
  std::string s = layout.preamble(svg, f.title + ": disturbance estimate");
  for (int c = 0; c < 3; ++c) {
    Extent extent;
    for (const std::size_t i : observed) {
      for (const TrajectorySample& k : f.runs[i].trajectory.samples) {
        extent.add(k.disturbance(c));
        if (k.diagnostics.disturbance_estimate_valid) extent.add(k.diagnostics.disturbance_estimate(c));
      }
    }
    s += layout.panel(c, kChannels[c], fmt::format("d{} [N m]", kSubscripts[c]), c == 0);
    s += extent.y_range(kDisturbanceFloorOfBound * f.bounds.upper(c));
    const std::string t = f.column("t_s");
    std::vector<Curve> curves = {{f.csv(observed.front()), t + ":" + f.column(fmt::format("d{}", c + 1)),
                                  "lines", reference_spec(), "true d"}};
    for (const std::size_t i : observed) {
      curves.push_back({f.csv(i), t + ":" + f.column(fmt::format("d_hat{}", c + 1)), "lines",
                        f.styles[i].spec(), f.runs[i].spec->label + " estimate"});
    }
    s += plot_command(curves);
  }
  return {{svg, f.title + ": the observer's estimate d̂ against the true disturbance torque (wide grey) "
                          "[N m]."},
          s + "unset multiplot\n"};
}

}  // namespace

int trajectory_column(const std::string& name) {
  const int column = csv_column(io::trajectory_csv_header(0), name);
  if (column == 0) throw std::logic_error("trajectory_column: '" + name + "' is not a column of the run CSV");
  return column;
}

std::vector<PlotScript> trajectory_plot_scripts(const std::string& title,
                                                const std::vector<io::RunRecord>& runs,
                                                const std::string& folder, const InputBounds& bounds) {
  if (runs.empty()) return {};
  std::vector<std::string> labels;
  labels.reserve(runs.size());
  for (const io::RunRecord& r : runs) labels.push_back(r.spec->label);
  const FigureSet f{title, folder, runs, controller_styles(labels), bounds};
  std::vector<PlotScript> scripts = {attitude(f), tracking_error(f), torques(f)};
  std::vector<std::size_t> adaptive;
  std::vector<std::size_t> observed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (has_adaptive_horizon(runs[i])) adaptive.push_back(i);
    if (has_disturbance_estimate(runs[i])) observed.push_back(i);
  }
  if (!adaptive.empty()) scripts.push_back(horizon(f, adaptive));
  if (!observed.empty()) scripts.push_back(disturbance(f, observed));
  return scripts;
}

}  // namespace afmpc
