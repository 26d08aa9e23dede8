#pragma once
/// Loading and writing scenario files (YAML; the schema is docs/scenario-format.md).
#include <filesystem>
#include <string>
#include <vector>

#include "afmpc/io/config_error.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc::io {

/// One `--set KEY=VALUE` override: a dotted key path into the file ("mpc.horizon.initial",
/// "controllers[1].label", "reference.phi") and a YAML value ("12", "[1, 2, 3]", "zoh").
struct Override {
  std::string key;
  std::string value;
};

/// Parses "KEY=VALUE"; throws ConfigError when there is no '=' or the key is empty.
Override parse_override(const std::string& text);

/// Reads, merges the overrides into, parses and validates a scenario file.
/// Throws ConfigError naming the file, line, column and key (or the --set override) of the
/// first problem: unreadable file, not YAML, unknown or misspelled key, wrong type, missing
/// required key, non-finite or out-of-range value.
Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

/// The same from YAML text; `source_name` stands for the file name in messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides = {});

/// The fully resolved scenario as YAML that load_scenario reads back to an equal Scenario
/// (every controller written out with all its settings), so a run can be repeated exactly.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace afmpc::io
