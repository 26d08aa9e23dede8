#include "run_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/report/plots.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/version.hpp"
#include "exit_codes.hpp"
#include "output_folder.hpp"
#include "plot_option.hpp"

namespace afmpc::cli {
namespace {

struct RunOptions {
  std::string scenario;
  std::vector<std::string> controllers;
  std::string out;
  std::vector<std::string> sets;
  std::string dump_qp;
  bool plot = true;
  bool force = false;
};

/// Appends every QP of a run to a qpset file; an I/O failure is kept and reported after the run
/// (on_qp runs inside the noexcept controller step).
class QpFileSink final : public QpSink {
 public:
  QpFileSink(const std::string& path, const std::string& description) : writer_(path, description) {}
  void on_qp(const qp::Problem& problem) noexcept override {
    if (!error_.empty()) return;
    try {
      writer_.write(problem);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  void check() const {
    if (!error_.empty()) throw std::runtime_error(error_);
  }
  [[nodiscard]] std::size_t records() const { return writer_.records_written(); }

 private:
  io::QpDumpWriter writer_;
  std::string error_;
};

/// Columns a UTF-8 string takes on a terminal (one per code point; the labels hold no wide characters).
std::size_t display_width(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xC0U) != 0x80U ? 1 : 0;
  return n;
}

/// One screen per run: whole-run RMSE (the paper's), the RMSE after the scenario's transient when it
/// sets one, the settling time labelled with its channels and band, saturation and step time.
void print_summary(const Scenario& scenario, const std::vector<io::RunRecord>& runs) {
  const MetricsConfig& mc = scenario.metrics;
  const bool tail = mc.transient_s > 0.0;
  const std::string settle_header = "settle " + mc.settling.describe() + " [s]";
  const std::size_t settle_width = display_width(settle_header);
  std::cout << fmt::format("{} ({} s, ts = {} s)\n", scenario.name, scenario.duration_s,
                           scenario.sample_time_s);
  std::string groups = fmt::format("{:<22} {:>32}", "", "RMSE, whole run [rad]");
  if (tail) groups += fmt::format(" {:>32}", fmt::format("RMSE, t >= {} s [rad]", mc.transient_s));
  std::cout << groups << "\n";
  std::string header = fmt::format("{:<22} {:>10} {:>10} {:>10}", "controller", "phi", "theta", "psi");
  if (tail) header += fmt::format(" {:>10} {:>10} {:>10}", "phi", "theta", "psi");
  std::cout << header
            << fmt::format(" {:>{}} {:>8} {:>11}\n", settle_header, settle_width, "sat [%]", "step [us]");
  for (const io::RunRecord& run : runs) {
    const RunMetrics& m = run.metrics;
    const std::string settle = m.settling.settled ? fmt::format("{:.1f}", m.settling.time_s) : "never";
    std::string row =
        fmt::format("{:<22} {:>10.4f} {:>10.4f} {:>10.4f}", run.spec->label, m.rmse(0), m.rmse(1), m.rmse(2));
    const Output& t = m.rmse_after_transient;
    if (tail) row += fmt::format(" {:>10.4f} {:>10.4f} {:>10.4f}", t(0), t(1), t(2));
    std::cout << row
              << fmt::format(" {:>{}} {:>8.1f} {:>11.1f}\n", settle, settle_width, 100.0 * m.saturation.any,
                             m.step_time.median_s * 1e6);
  }
}

int run(const RunOptions& options) {
  std::vector<io::Override> overrides;
  for (const std::string& s : options.sets) overrides.push_back(io::parse_override(s));
  const Scenario scenario = io::load_scenario(options.scenario, overrides);
  // Checked before the run; without --out the default folder is replaced (output_folder.hpp).
  OutputFolder folder(options.out.empty() ? std::filesystem::path("results") / scenario.name
                                          : std::filesystem::path(options.out),
                      options.force || options.out.empty(), options.dump_qp);
  std::unique_ptr<QpFileSink> sink;
  if (!options.dump_qp.empty()) {
    if (options.controllers.size() != 1) {
      throw io::ConfigError(
          "--dump-qp: select exactly one controller with --controller (the file holds one run's QPs)");
    }
    const ControllerSpec* spec = scenario.find_controller(options.controllers.front());
    if (spec == nullptr) {
      // Reject an unknown label before the dump file is created (run_scenario would only
      // reject it after QpFileSink had opened the file, leaving an empty dump behind).
      (void)run_scenario(scenario, options.controllers, nullptr);
    }
    if (spec != nullptr && !spec->uses_mpc()) {
      throw io::ConfigError("--dump-qp: controller '" + spec->label + "' is a " + spec->kind_name() +
                            " controller and solves no QP");
    }
    try {
      sink = std::make_unique<QpFileSink>(
          options.dump_qp, "afmpc run " + options.scenario + " --controller " + options.controllers.front() +
                               ", QPs in solve order");
    } catch (const std::runtime_error& e) {  // a path the user gave that cannot be written
      throw io::ConfigError(std::string("--dump-qp ") + e.what());
    }
  }
  const std::vector<io::RunRecord> runs = run_scenario(scenario, options.controllers, sink.get());
  if (sink) {
    sink->check();
    std::cout << sink->records() << " QPs written to " << options.dump_qp << "\n";
  }

  const std::filesystem::path& out = folder.path();
  folder.prepare();
  for (const io::RunRecord& run : runs) {
    std::ostringstream csv;
    io::write_trajectory_csv(csv, run.trajectory);
    io::write_file_atomically(out / (run.spec->label + ".csv"), csv.str());
  }
  io::write_file_atomically(out / "metrics.json", io::scenario_metrics_json(scenario, runs));
  io::write_file_atomically(out / "timing.json", io::timing_json(scenario, runs));
  io::write_file_atomically(out / "scenario.resolved.yaml", "# afmpc " + std::string(kVersion) +
                                                                ": resolved from " + options.scenario + "\n" +
                                                                io::scenario_to_yaml(scenario));
  if (options.plot)
    draw_figures(out, trajectory_plot_scripts(scenario.name, runs, "", input_bounds(scenario.nominal)));
  print_summary(scenario, runs);
  std::cout << "results in " << out.string() << "\n";
  folder.seal();  // after the last file of the run: lists them all
  return kOk;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario's controllers in closed loop");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML, docs/scenario-format.md)")->required();
  cmd->add_option("--controller", options->controllers, "Controller label to run (repeatable; default: all)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--out", options->out, "Output folder (default: results/<scenario name>)");
  cmd->add_flag("--force", options->force, kForceHelp);
  cmd->add_option("--dump-qp", options->dump_qp, "Write every QP of the run, in order, to FILE (qpset v1)");
  cmd->add_option("--set", options->sets,
                  "Override a scenario value: KEY=VALUE with a dotted key path (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  add_plot_option(*cmd, options->plot);
  cmd->callback([options]() { throw CLI::RuntimeError(run(*options)); });
}

}  // namespace afmpc::cli
