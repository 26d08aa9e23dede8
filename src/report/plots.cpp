#include "afmpc/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "afmpc/io/run_output.hpp"

namespace afmpc {
namespace {

// Columns of the run CSV (io::trajectory_csv_header), 1-based for gnuplot.
constexpr int kTime = 1;
constexpr int kAngle[3] = {2, 4, 6};
constexpr int kReference[3] = {8, 9, 10};
constexpr int kApplied[3] = {14, 15, 16};
constexpr int kDisturbance[3] = {17, 18, 19};
constexpr int kHorizon = 20;
constexpr int kDisturbanceEstimate[3] = {25, 26, 27};

const char* const kAngleNames[3] = {"roll {/Symbol f}", "pitch {/Symbol q}", "yaw {/Symbol y}"};
const char* const kTorqueNames[3] = {"u_1 (roll)", "u_2 (pitch)", "u_3 (yaw)"};

std::string preamble(const std::string& svg, int panels, const std::string& title) {
  return fmt::format(
      "set terminal svg size 900,{} dynamic enhanced font 'Helvetica,12' background rgb 'white'\n"
      "set output '{}'\nset datafile separator ','\nset key outside right top box\nset grid\n"
      "set lmargin at screen 0.09\nset rmargin at screen 0.72\n"
      "set multiplot layout {},1 title '{}'\n",
      260 * panels + 40, svg, panels, title);
}

bool has_observer(const io::RunRecord& run) { return run.spec->kind == ControllerKind::do_afmpc; }

bool has_adaptive_horizon(const io::RunRecord& run) {
  return run.spec->kind != ControllerKind::pid && run.spec->mpc.horizon.rule != HorizonRule::fixed;
}

}  // namespace

std::vector<PlotScript> experiment_plot_scripts(const ExperimentResult& e, const std::string& dir,
                                                const InputBounds& bounds) {
  std::vector<PlotScript> scripts;
  const std::string prefix = dir + "/";
  const std::string id = e.id;

  // Attitude vs reference.
  {
    const std::string svg = prefix + "attitude.svg";
    std::string s = preamble(svg, 3, id + ": attitude and reference");
    for (int c = 0; c < 3; ++c) {
      s += fmt::format("set ylabel '{} [rad]'\nset xlabel 'time [s]'\nplot ", kAngleNames[c]);
      s += fmt::format(
          "'{}{}.csv' every ::1 using {}:{} with lines dt 2 lw 2 lc rgb 'black' title 'reference'", prefix,
          e.runs.front().spec->label, kTime, kReference[c]);
      for (const io::RunRecord& r : e.runs) {
        s += fmt::format(", '{}{}.csv' every ::1 using {}:{} with lines lw 1.5 title '{}'", prefix,
                         r.spec->label, kTime, kAngle[c], r.spec->label);
      }
      s += c == 0 ? "\nunset key\n" : "\n";  // one legend, on the first panel
    }
    s += "unset multiplot\n";
    scripts.push_back(
        {{svg, id + ": attitude (solid) against the reference (dashed), per channel [rad]."}, s});
  }
  // Applied torques with their bounds.
  {
    const std::string svg = prefix + "torques.svg";
    std::string s = preamble(svg, 3, id + ": applied torque");
    for (int c = 0; c < 3; ++c) {
      const double b = bounds.upper(c);
      // Zoom on the torques when they stay far inside the bounds; the bounds are then in the label.
      double peak = 0.0;
      for (const io::RunRecord& r : e.runs) {
        for (const TrajectorySample& k : r.trajectory.samples) peak = std::max(peak, std::abs(k.applied(c)));
      }
      const bool zoom = peak < 0.3 * b;
      const double range = zoom ? std::max(1.2 * peak, 1e-3 * b) : 1.15 * b;
      s += fmt::format("set ylabel '{} [N m]{}'\nset xlabel 'time [s]'\nset yrange [{}:{}]\nplot ",
                       kTorqueNames[c], zoom ? fmt::format(" (bounds ±{:.3g})", b) : "", -range, range);
      s += zoom
               ? fmt::format("0 with lines lc rgb 'gray' notitle")
               : fmt::format(
                     "{} with lines dt 3 lc rgb 'red' title 'bound', {} with lines dt 3 lc rgb 'red' notitle",
                     b, -b);
      for (const io::RunRecord& r : e.runs) {
        s += fmt::format(", '{}{}.csv' every ::1 using {}:{} with steps lw 1.2 title '{}'", prefix,
                         r.spec->label, kTime, kApplied[c], r.spec->label);
      }
      s += c == 0 ? "\nunset key\n" : "\n";
    }
    s += "unset multiplot\n";
    scripts.push_back(
        {{svg, id + ": applied (saturated, held) torques [N m]; the input bounds are drawn, or given in "
                    "the axis label where the torques stay far inside them."},
         s});
  }
  // Np(t) of the adaptive controllers.
  std::vector<const io::RunRecord*> adaptive;
  for (const io::RunRecord& r : e.runs) {
    if (has_adaptive_horizon(r)) adaptive.push_back(&r);
  }
  if (!adaptive.empty()) {
    const std::string svg = prefix + "horizon.svg";
    std::string s = preamble(svg, 1, id + ": prediction horizon");
    s += "set ylabel 'N_p [samples]'\nset xlabel 'time [s]'\nset yrange [0:*]\nplot ";
    for (std::size_t i = 0; i < adaptive.size(); ++i) {
      s += fmt::format("{}'{}{}.csv' every ::1 using {}:{} with steps lw 1.5 title '{}'", i == 0 ? "" : ", ",
                       prefix, adaptive[i]->spec->label, kTime, kHorizon, adaptive[i]->spec->label);
    }
    s += "\nunset multiplot\n";
    scripts.push_back({{svg, id + ": prediction horizon N_p(t) of the adaptive controllers."}, s});
  }
  // d̂ against the true disturbance.
  std::vector<const io::RunRecord*> observed;
  for (const io::RunRecord& r : e.runs) {
    if (has_observer(r)) observed.push_back(&r);
  }
  if (!observed.empty()) {
    const std::string svg = prefix + "disturbance.svg";
    std::string s = preamble(svg, 3, id + ": disturbance estimate");
    for (int c = 0; c < 3; ++c) {
      s += fmt::format("set ylabel 'd_{} [N m]'\nset xlabel 'time [s]'\nplot ", c + 1);
      s += fmt::format("'{}{}.csv' every ::1 using {}:{} with lines dt 2 lw 2 lc rgb 'black' title 'true d'",
                       prefix, observed.front()->spec->label, kTime, kDisturbance[c]);
      for (const io::RunRecord* r : observed) {
        s += fmt::format(", '{}{}.csv' every ::1 using {}:{} with lines lw 1.5 title '{} estimate'", prefix,
                         r->spec->label, kTime, kDisturbanceEstimate[c], r->spec->label);
      }
      s += c == 0 ? "\nunset key\n" : "\n";
    }
    s += "unset multiplot\n";
    scripts.push_back(
        {{svg, id + ": the observer's estimate d̂ against the true disturbance torque [N m]."}, s});
  }
  return scripts;
}

std::string rmse_distribution_script(const std::string& data_csv, const std::string& svg,
                                     const std::vector<std::string>& controllers) {
  std::string s = preamble(svg, 3, "E4 Monte Carlo: distribution of the RMSE over the draws");
  s += "set style data boxplot\nset style boxplot nooutliers\nset xtics (";
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    s += fmt::format("{}'{}' {}", i == 0 ? "" : ", ", controllers[i], i + 1);
  }
  s += ")\nunset key\n";
  const char* const channels[3] = {"{/Symbol f}", "{/Symbol q}", "{/Symbol y}"};
  for (int c = 0; c < 3; ++c) {
    s += fmt::format("set ylabel '{} RMSE [rad]'\nplot ", channels[c]);
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      s += fmt::format("{}'{}' every ::1 using ({}):(strcol(1) eq '{}' ? ${} : NaN) lw 1.5",
                       i == 0 ? "" : ", ", data_csv, i + 1, controllers[i], c + 2);
    }
    s += "\n";
  }
  s += "unset multiplot\n";
  return s;
}

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script_path,
                        const std::string& script) {
  io::write_file_atomically(script_path, script);
  const std::string command = fmt::format("cd '{}' && gnuplot '{}' 2>&1", dir.string(),
                                          std::filesystem::absolute(script_path).string());
  const int status = std::system((command + " >/dev/null").c_str());
  return status == 0 ? "" : fmt::format("gnuplot exited with status {} on {}", status, script_path.string());
}

}  // namespace afmpc
