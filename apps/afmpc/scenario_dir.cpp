#include "scenario_dir.hpp"

#include <system_error>

#include "afmpc/io/config_error.hpp"
#include "afmpc/report/reproduction.hpp"

namespace afmpc::cli {
namespace {

namespace fs = std::filesystem;

/// Why `dir` is not a scenario folder, or "" when it is one.
std::string unfit_reason(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "no such folder";
  if (!holds_scenarios(dir)) return "holds no scenario file (*.yaml, *.yml)";
  return "";
}

}  // namespace

std::vector<ScenarioDirCandidate> default_scenario_dirs() {
  std::vector<ScenarioDirCandidate> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.is_absolute()) {
    out.push_back({(exe.parent_path() / AFMPC_SCENARIOS_FROM_BIN).lexically_normal(),
                   "<folder of the afmpc executable>/" AFMPC_SCENARIOS_FROM_BIN});
  }
  out.push_back({fs::path(".") / "scenarios", "in the current folder"});
  return out;
}

bool holds_scenarios(const fs::path& dir) { return !scenario_files(dir).empty(); }

fs::path find_scenario_dir() {
  std::string searched;
  for (const ScenarioDirCandidate& c : default_scenario_dirs()) {
    const std::string reason = unfit_reason(c.path);
    if (reason.empty()) return c.path;
    searched += "\n  " + c.path.string() + " (" + c.what + "): " + reason;
  }
  throw io::ConfigError("reproduce: no folder of scenario files (*.yaml, *.yml) found; searched:" + searched +
                        "\npass --scenarios DIR, or run afmpc from a folder that has scenarios/");
}

std::string scenario_search_help() {
  std::string out =
      "Without --scenarios, the scenarios are the *.yaml / *.yml files of the first of these folders that "
      "has "
      "some:";
  int i = 0;
  std::string found;
  for (const ScenarioDirCandidate& c : default_scenario_dirs()) {
    out += "\n  " + std::to_string(++i) + ". " + c.what + ": " + c.path.string();
    if (found.empty() && unfit_reason(c.path).empty()) found = c.path.string();
  }
  out += "\n  (cmake --install puts them in <prefix>/" AFMPC_SCENARIOS_INSTALL_DIR
         "; a build tree links <build>/" AFMPC_SCENARIOS_INSTALL_DIR " to the source's scenarios/)";
  return out + "\nfound: " + (found.empty() ? "none (pass --scenarios DIR)" : found);
}

}  // namespace afmpc::cli
