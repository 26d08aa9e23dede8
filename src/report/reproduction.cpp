#include "afmpc/report/reproduction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/plot_distribution.hpp"
#include "afmpc/report/plots.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/version.hpp"
#include "report_parts.hpp"

namespace afmpc {
namespace {

/// The id of an experiment, its folder and heading: for one of the paper's experiments the scenario
/// name up to its first '-' ("E1", "E4MC"); for any other scenario its file name without extension.
std::string experiment_id(const Scenario& s, const std::filesystem::path& file) {
  return s.paper_experiment.empty() ? file.stem().string() : s.name.substr(0, s.name.find('-'));
}

/// Ids are folder names: a repeated one gets "-2", "-3", ... in file order.
void make_ids_unique(std::vector<ExperimentResult>& experiments) {
  std::set<std::string> seen;
  for (ExperimentResult& e : experiments) {
    std::string id = e.id;
    for (int n = 2; seen.count(id) != 0; ++n) id = e.id + "-" + std::to_string(n);
    e.id = id;
    seen.insert(id);
  }
}

bool is_paper(const ExperimentResult& e) { return !e.scenario.paper_experiment.empty(); }

std::string report_intro(const std::vector<ExperimentResult>& experiments) {
  const bool any_paper = std::any_of(experiments.begin(), experiments.end(), is_paper);
  const bool all_paper = std::all_of(experiments.begin(), experiments.end(), is_paper);
  const std::string produced =
      fmt::format("Produced by `afmpc reproduce` (afmpc {}, commit {}).", kVersion, kGitCommit);
  const std::string folders =
      "Each scenario's folder holds its resolved scenario (`scenario.resolved.yaml`, every setting spelled "
      "out), one CSV per run, and the plots.";
  if (!any_paper) {
    return "# Scenario report\n\n" + produced +
           " None of these scenarios is one of the paper's experiments (a scenario file marks one with "
           "`paper_experiment: E1` .. `E4`), so the report shows their own figures: no paper columns, no "
           "claims. " +
           folders + "\n\n";
  }
  std::string out =
      "# Reproduction of DO-AFMPC (paper §5)\n\n" + produced +
      " Experiments as defined in docs/experiments.md, not tuned; ratio = ours / paper. " + folders +
      "\n\n"
      "Defaults (docs/experiments.md): local models discretised by exact zero-order hold, adaptive "
      "horizon kept in [Nc, 20], observer in increment form with Lambda = 0.5 I and the paper's "
      "add-after compensation. Rows labelled pid, mpc, afmpc, do-afmpc (and fuzzy-mpc-NpX in E1) are "
      "the paper's comparators; every other row is a variant that changes one of those choices (its "
      "label says which) and decides no claim.";
  if (!all_paper) {
    out +=
        " Sections marked *not one of the paper's experiments* are other scenarios of the folder: their own "
        "figures only, no paper columns or claims.";
  }
  return out + "\n\n";
}

/// The tables and claims of one of the paper's experiments.
std::string paper_section(const ExperimentResult& e) {
  using namespace report_detail;
  if (e.monte_carlo) return monte_carlo_table(e) + "\n" + paper_claims(e) + "\n";
  std::string out = e.scenario.paper_experiment == "E1" ? paper_settling_table(e) : paper_rmse_table(e);
  if (const std::string tail = transient_rmse_table(e); !tail.empty()) out += "\n" + tail;
  return out + fmt::format("\n{}\n### Horizon and step time\n\n{}\n", paper_claims(e), timing_table(e));
}

/// Any other scenario: its own figures, nothing of the paper.
std::string neutral_section(const ExperimentResult& e) {
  using namespace report_detail;
  std::string out =
      "*Not one of the paper's experiments* (the scenario file has no `paper_experiment`): our "
      "figures only.\n\n";
  if (e.monte_carlo) return out + monte_carlo_table(e) + "\n";
  out += has_flight_runs(e) ? flight_run_table(e) : neutral_run_table(e);
  return out + fmt::format("\n### Horizon and step time\n\n{}\n", timing_table(e));
}

}  // namespace

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto ext = it->path().extension();
    std::error_code type_ec;
    if (name[0] != '.' && (ext == ".yaml" || ext == ".yml") && it->is_regular_file(type_ec))
      files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ExperimentResult> run_experiments(const ReproductionOptions& options) {
  // The folder's scenarios, then its flight suite (docs/experiments.md "The flight suite F1-F4").
  std::vector<std::filesystem::path> files = scenario_files(options.scenario_dir);
  for (auto& f : scenario_files(options.scenario_dir / kFlightSuiteFolder)) files.push_back(std::move(f));
  std::vector<ExperimentResult> experiments;
  for (const auto& file : files) {  // load all first: a bad file fails before any run
    ExperimentResult e;
    e.file = file;
    e.scenario = io::load_scenario(file);
    e.id = experiment_id(e.scenario, file);
    experiments.push_back(std::move(e));
  }
  make_ids_unique(experiments);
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
  std::string out = report_intro(experiments) + report_detail::ratio_interpretation(experiments) +
                    report_detail::improved_preset_section(experiments);
  for (const ExperimentResult& e : experiments) {
    const QuadrotorParams& n = e.scenario.nominal;
    const QuadrotorParams& p = e.scenario.plant;
    out += fmt::format("## {} — {}\n\n", e.id, e.scenario.name);
    if (!e.scenario.description.empty()) out += e.scenario.description + "\n\n";
    out += fmt::format(
        "Scenario file: `{}`, seed {}; ts = {} s, {} s; nominal J = ({}, {}, {}) kg m², plant J = ({}, {}, "
        "{}) "
        "kg m².\n\n",
        e.file.filename().string(), e.scenario.seed, e.scenario.sample_time_s, e.scenario.duration_s,
        n.inertia_xx, n.inertia_yy, n.inertia_zz, p.inertia_xx, p.inertia_yy, p.inertia_zz);
    out += is_paper(e) ? paper_section(e) : neutral_section(e);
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
