// libFuzzer target: the scenario loader on arbitrary text. Any input must either parse to a
// valid scenario or be rejected with ConfigError; anything else (a crash, another exception,
// a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "afmpc/io/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const afmpc::Scenario scenario = afmpc::io::parse_scenario(text, "fuzz.yaml");
    // A parsed scenario is valid and writes back to YAML that parses again.
    scenario.validate();
    (void)afmpc::io::parse_scenario(afmpc::io::scenario_to_yaml(scenario), "resolved.yaml");
  } catch (const afmpc::io::ConfigError&) {
    // rejected with a message: the expected outcome for bad input
  }
  return 0;
}
