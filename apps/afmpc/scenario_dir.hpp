#pragma once
// Where `afmpc reproduce` finds the experiment scenarios when --scenarios is not given.
#include <filesystem>
#include <string>
#include <vector>

namespace afmpc::cli {

/// A default scenario folder and what it is, in search order:
///   1. <folder of the afmpc executable>/../share/afmpc/scenarios (AFMPC_SCENARIOS_FROM_BIN):
///      the installed scenarios; a build tree links the same place to the source's scenarios/.
///   2. ./scenarios in the current folder.
/// `what` says which of these it is, for messages.
struct ScenarioDirCandidate {
  std::filesystem::path path;
  std::string what;
};
std::vector<ScenarioDirCandidate> default_scenario_dirs();

/// True when `dir` is a folder holding a scenario file (report's scenario_files: what reproduce runs).
bool holds_scenarios(const std::filesystem::path& dir);

/// The first default folder that holds experiments; io::ConfigError listing every place
/// searched and why it did not fit when none does.
std::filesystem::path find_scenario_dir();

/// The footer of `afmpc reproduce --help`: the search order and the folder it finds here.
std::string scenario_search_help();

}  // namespace afmpc::cli
