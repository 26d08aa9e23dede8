#include "afmpc/report/reproduction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/paper_results.hpp"
#include "afmpc/report/plot_distribution.hpp"
#include "afmpc/report/plots.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/version.hpp"

namespace afmpc {
namespace {

std::string experiment_id(const Scenario& s) { return s.name.substr(0, s.name.find('-')); }

const io::RunRecord* find_run(const ExperimentResult& e, std::string_view label) {
  for (const io::RunRecord& r : e.runs) {
    if (r.spec->label == label) return &r;
  }
  return nullptr;
}

std::string rmse_table(const ExperimentResult& e) {
  std::string out =
      "| controller | phi RMSE (ours) | paper | ratio | theta RMSE (ours) | paper | ratio | psi RMSE (ours) "
      "| paper | "
      "ratio |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    const auto paper = paper_rmse(e.id, run.spec->label);
    out += "| " + run.spec->label;
    for (int c = 0; c < 3; ++c) {
      const double ours = run.metrics.rmse(c);
      if (paper) {
        out += fmt::format(" | {:.4f} | {:.4f} | {:.2f}", ours, paper->rmse[static_cast<std::size_t>(c)],
                           ours / paper->rmse[static_cast<std::size_t>(c)]);
      } else {
        out += fmt::format(" | {:.4f} | – | –", ours);
      }
    }
    out += " |\n";
  }
  return out;
}

std::string settling_table(const ExperimentResult& e) {
  std::string out =
      "| controller | Np | roll settling time [s] (ours) | paper | ratio | phi RMSE "
      "|\n|---|---|---|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    const bool fixed =
        run.spec->kind != ControllerKind::pid && run.spec->mpc.horizon.rule == HorizonRule::fixed;
    const int np = run.spec->mpc.horizon.initial;
    std::string paper = "–", ratio = "–";
    const SettlingTime& st = run.metrics.settling;
    if (fixed) {
      for (const PaperSettlingRow& row : kPaperE1) {
        if (row.horizon == np) {
          paper = fmt::format("≈ {:.1f}", row.settling_time_s);
          if (st.settled) ratio = fmt::format("{:.2f}", st.time_s / row.settling_time_s);
        }
      }
    }
    out += fmt::format(
        "| {} | {} | {} | {} | {} | {:.4f} |\n", run.spec->label, fixed ? std::to_string(np) : "adaptive",
        st.settled ? fmt::format("{:.1f}", st.time_s) : "never", paper, ratio, run.metrics.rmse(0));
  }
  return out;
}

/// "DO-AFMPC has the lowest RMSE in every channel" and the paper's percentages, checked.
std::string claims(const ExperimentResult& e) {
  std::string out;
  const io::RunRecord* best = find_run(e, "do-afmpc");
  if (best != nullptr) {
    bool lowest = true;  // against the paper's comparators only, not the variants
    for (const char* label : {"pid", "mpc", "afmpc"}) {
      const io::RunRecord* r = find_run(e, label);
      for (int c = 0; r != nullptr && c < 3; ++c) {
        if (r->metrics.rmse(c) < best->metrics.rmse(c)) lowest = false;
      }
    }
    out += fmt::format("- \"DO-AFMPC has the lowest RMSE in every channel\": **{}**.\n",
                       lowest ? "confirmed" : "not confirmed");
  }
  const io::RunRecord* af = find_run(e, "afmpc");
  const io::RunRecord* mpc = find_run(e, "mpc");
  if (e.id == "E3" && best && af && mpc) {
    const double vs_af = 1.0 - best->metrics.rmse(0) / af->metrics.rmse(0);
    const double vs_mpc = 1.0 - best->metrics.rmse(0) / mpc->metrics.rmse(0);
    out += fmt::format(
        "- \"roll RMSE 36 % below AFMPC\": ours {:.0f} % → **{}**; \"54 % below MPC\": ours {:.0f} % → "
        "**{}** "
        "(confirmed when ours is at least the paper's figure).\n",
        100 * vs_af, vs_af >= 0.36 ? "confirmed" : "not confirmed", 100 * vs_mpc,
        vs_mpc >= 0.54 ? "confirmed" : "not confirmed");
  }
  if (e.id == "E1") {
    std::vector<std::pair<int, double>> fixed;
    for (const io::RunRecord& r : e.runs) {
      if (r.spec->kind != ControllerKind::pid && r.spec->mpc.horizon.rule == HorizonRule::fixed &&
          r.metrics.settling.settled) {
        fixed.emplace_back(r.spec->mpc.horizon.initial, r.metrics.settling.time_s);
      }
    }
    std::sort(fixed.begin(), fixed.end());
    bool falling = fixed.size() >= 2;
    for (std::size_t i = 1; i < fixed.size(); ++i) falling = falling && fixed[i].second < fixed[i - 1].second;
    out += fmt::format("- \"settling time falls as Np grows\": **{}**.\n",
                       falling ? "confirmed" : "not confirmed");
  }
  return out;
}

std::string timing_table(const ExperimentResult& e) {
  std::string out = "| controller | median step [us] | p99 [us] | max [us] |\n|---|---|---|---|\n";
  for (const io::RunRecord& r : e.runs) {
    const TimingStats& t = r.metrics.step_time;
    out += fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} |\n", r.spec->label, t.median_s * 1e6, t.p99_s * 1e6,
                       t.max_s * 1e6);
  }
  return out;
}

/// E4's Monte Carlo: mean and 95th percentile of each RMSE, the paper's E4 figure beside the mean.
std::string monte_carlo_section(const ExperimentResult& e) {
  const MonteCarloSummary& mc = *e.monte_carlo;
  std::string out = fmt::format(
      "{} draws, seed {}; 95th percentile = nearest rank. The paper reports one figure per controller (its "
      "E4 "
      "table); ratio = our mean / paper.\n\n"
      "| controller | phi mean | p95 | paper | ratio | theta mean | p95 | paper | ratio | psi mean | p95 | "
      "paper | "
      "ratio |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      mc.draws, mc.seed);
  for (const ControllerMonteCarlo& c : mc.controllers) {
    const auto paper = paper_rmse("E4", c.label);
    out += "| " + c.label;
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const ChannelStats& s = c.rmse[ch];
      out += paper ? fmt::format(" | {:.4f} | {:.4f} | {:.4f} | {:.2f}", s.mean, s.p95, paper->rmse[ch],
                                 s.mean / paper->rmse[ch])
                   : fmt::format(" | {:.4f} | {:.4f} | – | –", s.mean, s.p95);
    }
    out += " |\n";
  }
  const ControllerMonteCarlo* best = nullptr;
  for (const ControllerMonteCarlo& c : mc.controllers) {
    if (c.label == "do-afmpc") best = &c;
  }
  if (best != nullptr) {
    bool lowest = true;
    for (const ControllerMonteCarlo& c : mc.controllers) {
      for (std::size_t ch = 0; ch < 3; ++ch) {
        if (&c != best && c.rmse[ch].mean < best->rmse[ch].mean) lowest = false;
      }
    }
    out += fmt::format(
        "\n- \"DO-AFMPC maintains the lowest errors under model mismatch\" (mean over the draws): **{}**.\n",
        lowest ? "confirmed" : "not confirmed");
  }
  return out + "\n";
}

}  // namespace

std::vector<ExperimentResult> run_experiments(const ReproductionOptions& options) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(options.scenario_dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > 5 && name[0] == 'e' && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<ExperimentResult> experiments;
  for (const auto& file : files) {  // load all first: a bad file fails before any run
    ExperimentResult e;
    e.file = file;
    e.scenario = io::load_scenario(file);
    e.id = experiment_id(e.scenario);
    experiments.push_back(std::move(e));
  }
  for (ExperimentResult& e : experiments) {
    if (!e.scenario.monte_carlo.empty()) {
      MonteCarloOptions mc;
      if (options.progress) {
        mc.progress = [&](long done, long total) {
          options.progress(fmt::format("{} Monte Carlo draw {}/{}", e.id, done, total));
        };
      }
      e.monte_carlo = run_monte_carlo(e.scenario, mc);
      continue;
    }
    for (const ControllerSpec& spec : e.scenario.controllers) {
      if (options.progress) options.progress(e.id + " " + spec.label);
      auto runs = run_scenario(e.scenario, {spec.label});
      e.runs.push_back(std::move(runs.front()));
    }
  }
  return experiments;
}

std::string reproduction_report(const std::vector<ExperimentResult>& experiments,
                                const ReportFigures& figures) {
  std::string out = "# Reproduction of DO-AFMPC (paper §5)\n\n";
  out += fmt::format(
      "Produced by `afmpc reproduce` (afmpc {}, commit {}). Experiments as defined in docs/experiments.md, "
      "not "
      "tuned; "
      "ratio = ours / paper. Each experiment's folder holds its resolved scenario (`scenario.resolved.yaml`, "
      "every "
      "setting spelled out), one CSV per run, and the plots.\n\n"
      "Defaults (docs/experiments.md): local models discretised by exact zero-order hold, adaptive horizon "
      "kept in "
      "[Nc, 20], observer in increment form with Lambda = 0.5 I and the paper's add-after compensation. Rows "
      "labelled pid, mpc, afmpc, do-afmpc (and fuzzy-mpc-NpX in E1) are the paper's comparators; every other "
      "row "
      "is a variant that changes one of those choices (its label says which) and decides no claim.\n\n",
      kVersion, kGitCommit);
  for (const ExperimentResult& e : experiments) {
    const QuadrotorParams& n = e.scenario.nominal;
    const QuadrotorParams& p = e.scenario.plant;
    out += fmt::format(
        "## {} — {}\n\n{}\n\nScenario file: `{}`, seed {}; ts = {} s, {} s; nominal J = ({}, {}, {}) kg m², "
        "plant J = ({}, {}, {}) kg m².\n\n",
        e.id, e.scenario.name, e.scenario.description, e.file.filename().string(), e.scenario.seed,
        e.scenario.sample_time_s, e.scenario.duration_s, n.inertia_xx, n.inertia_yy, n.inertia_zz,
        p.inertia_xx, p.inertia_yy, p.inertia_zz);
    if (e.monte_carlo) {
      out += monte_carlo_section(e);
    } else {
      out += e.id == "E1" ? settling_table(e) : rmse_table(e);
      out += fmt::format("\n{}\n### Step time\n\n{}\n", claims(e), timing_table(e));
    }
    if (const auto it = figures.by_experiment.find(e.id); it != figures.by_experiment.end()) {
      out += "### Figures\n\n";
      for (const ReportFigure& f : it->second)
        out += fmt::format("![{0}]({1})\n\n*{0}*\n\n", f.caption, f.svg);
    }
  }
  if (!figures.note.empty()) out += "## Plots\n\n" + figures.note + "\n";
  return out;
}

void write_reproduction(const ReproductionOptions& options,
                        const std::vector<ExperimentResult>& experiments) {
  std::filesystem::create_directories(options.out_dir);
  nlohmann::json summary;
  summary["version"] = kVersion;
  for (const ExperimentResult& e : experiments) {
    const auto dir = options.out_dir / e.id;
    std::filesystem::create_directories(dir);
    for (const io::RunRecord& run : e.runs) {
      std::ostringstream csv;
      io::write_trajectory_csv(csv, run.trajectory);
      io::write_file_atomically(dir / (run.spec->label + ".csv"), csv.str());
    }
    io::write_file_atomically(dir / "scenario.resolved.yaml", io::scenario_to_yaml(e.scenario));
    if (e.monte_carlo) {
      io::write_file_atomically(dir / "montecarlo.json", summary_json(*e.monte_carlo));
      io::write_file_atomically(dir / "draws.csv", draws_csv(*e.monte_carlo));
      summary["experiments"][e.id] = nlohmann::json::parse(summary_json(*e.monte_carlo));
    } else {
      summary["experiments"][e.id] = nlohmann::json::parse(io::scenario_metrics_json(e.scenario, e.runs));
    }
  }
  io::write_file_atomically(options.out_dir / "summary.json", summary.dump(2) + "\n");

  ReportFigures figures;
  if (!gnuplot_available()) {
    figures.note =
        "gnuplot was not found on this machine, so no plots were drawn; the tables above are complete.";
  } else {
    for (const ExperimentResult& e : experiments) {
      const std::vector<PlotScript> scripts =
          e.monte_carlo ? std::vector<PlotScript>{rmse_distribution_plot(*e.monte_carlo, e.id, e.id)}
                        : trajectory_plot_scripts(e.id, e.runs, e.id, input_bounds(e.scenario.nominal));
      const DrawnPlots drawn = draw_plots(options.out_dir, scripts);
      for (const PlotFile& p : drawn.drawn) figures.by_experiment[e.id].push_back({p.svg, p.caption});
      for (const std::string& error : drawn.errors) figures.note += "- " + error + "\n";
    }
  }
  io::write_file_atomically(options.out_dir / "report.md", reproduction_report(experiments, figures));
}

}  // namespace afmpc
