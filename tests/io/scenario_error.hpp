#pragma once
// Shared by the io tests: the message a scenario text is rejected with.
#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io {

/// The message of the ConfigError that parsing `yaml` (as "test.yaml") raises ("" when it parses).
inline std::string error_of(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  try {
    (void)parse_scenario(yaml, "test.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace afmpc::io
