#include "reproduce_command.hpp"

#include <unistd.h>

#include <functional>
#include <iostream>
#include <memory>

#include "afmpc/io/config_error.hpp"
#include "afmpc/report/reproduction.hpp"
#include "exit_codes.hpp"
#include "output_folder.hpp"
#include "scenario_dir.hpp"

namespace afmpc::cli {
namespace {

struct ReproduceOptions {
  std::string out;        // "": results, replaced like --force (output_folder.hpp)
  std::string scenarios;  // "": the search of scenario_dir.hpp
  bool force = false;
};

int reproduce(const ReproduceOptions& o) {
  ReproductionOptions options;
  options.scenario_dir = o.scenarios.empty() ? find_scenario_dir() : std::filesystem::path(o.scenarios);
  if (!holds_scenarios(options.scenario_dir)) {
    throw io::ConfigError("--scenarios " + options.scenario_dir.string() +
                          ": holds no scenario file (*.yaml, *.yml)");
  }
  OutputFolder folder(o.out.empty() ? std::filesystem::path("results") : std::filesystem::path(o.out),
                      o.force || o.out.empty());
  options.out_dir = folder.path();
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (terminal) {
    options.progress = [](std::string_view what) {
      std::cerr << "\r\33[2Kafmpc reproduce: running " << what << std::flush;
    };
  }
  const auto experiments = run_experiments(options);
  if (terminal) std::cerr << "\r\33[2K";
  folder.prepare();
  write_reproduction(options, experiments);
  std::cout << "report: " << (options.out_dir / "report.md").string() << "\n";
  folder.seal();
  return kOk;
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Run the paper's experiments E1-E4 and the flight suite F1-F4, and write the report");
  cmd->add_option("--out", options->out, "Output folder (default: results)");
  cmd->add_flag("--force", options->force, kForceHelp);
  cmd->add_option("--scenarios", options->scenarios,
                  "Folder of scenario files *.yaml / *.yml (default: the search below)")
      ->check(CLI::ExistingDirectory);
  cmd->footer(std::function<std::string()>(scenario_search_help));  // computed for --help only
  cmd->callback([options]() { throw CLI::RuntimeError(reproduce(*options)); });
}

}  // namespace afmpc::cli
