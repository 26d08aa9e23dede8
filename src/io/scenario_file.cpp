#include "afmpc/io/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "block_readers.hpp"
#include "located_validation.hpp"
#include "scenario_override.hpp"
#include "yaml_field.hpp"

namespace afmpc::io {
namespace {

using detail::Field;
using detail::ScenarioDraft;
using detail::Source;

/// A row of the top level: the keys a reader owns and the reader (block_readers.hpp).
struct TopLevelBlock {
  std::vector<const char*> keys;
  detail::BlockReader read;
  // Read after every other row: the controllers, so that a problem of an entry is reported after
  // one of any other block, and a block added below is read before the entries that may use it.
  bool read_last = false;
};

/// The scenario file's top level, composed of one reader per block.
///
/// - The keys of the rows, in row order, are exactly the keys the top level allows (the
///   unknown-key error lists them in this order and suggests the nearest); each reader checks
///   the keys inside its own block (`Field::expect_map`).
/// - The readers run in row order, those marked `read_last` after all others; the first
///   problem found is the one reported. A reader may use what the rows before it have read.
///
/// To add a block `foo:`: write src/io/read_foo.cpp defining
/// `void read_foo(const Field& root, ScenarioDraft& draft)` (it reads `root.child("foo")`, checks
/// the block's keys with `expect_map` and keeps the defaults of what is not set), declare it in
/// block_readers.hpp, and add its row `{{"foo"}, detail::read_foo},` here, below the rows it
/// depends on. The resolved file (scenario_writer.cpp) and the validation of the values
/// (Scenario::validate, reported at their keys by located_validation.cpp) are the block's other
/// two places.
const TopLevelBlock kTopLevelBlocks[] = {
    {{"name", "description"}, detail::read_name},
    {{"sample_time_s", "duration_s", "integration_step_s"}, detail::read_timing},
    {{"seed"}, detail::read_seed},
    {{"nominal", "plant"}, detail::read_plant_params},
    {{"initial_state"}, detail::read_initial_state},
    {{"reference", "disturbance"}, detail::read_signals},
    {{"vehicle", "sensors", "turbulence"}, detail::read_flight},
    {{"controllers", "pid", "mpc"}, detail::read_controllers, true},
    {{"px4"}, detail::read_px4_block},  // the shared px4-cascade settings, layered under the entries'
    {{"monte_carlo"}, detail::read_monte_carlo},
    {{"sweep"}, detail::read_sweep},
    {{"metrics"}, detail::read_metrics},
    {{"paper_experiment"}, detail::read_paper_experiment},
};

ScenarioDraft read_blocks(const Field& root) {
  std::vector<std::string> allowed;
  for (const TopLevelBlock& block : kTopLevelBlocks)
    allowed.insert(allowed.end(), block.keys.begin(), block.keys.end());
  root.expect_map(allowed);
  ScenarioDraft draft;
  for (const bool last : {false, true}) {
    for (const TopLevelBlock& block : kTopLevelBlocks) {
      if (block.read_last == last) block.read(root, draft);
    }
  }
  return draft;
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + text + ": expected KEY=VALUE, e.g. --set mpc.horizon.initial=12");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides) {
  Source source{source_name, {}};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    detail::fail_file(source, "the file is empty; expected a scenario map");
  if (!root.IsMap()) detail::fail_file(source, "expected a map of scenario keys at the top level");
  for (const Override& o : overrides) {
    detail::apply_override(root, o);
    source.overridden_keys.insert(detail::normalise_key(o.key));
  }
  const Field root_field(source, root, "");
  detail::ScenarioDraft draft = read_blocks(root_field);
  detail::validate_with_locations(draft, root_field);
  return std::move(draft.scenario);
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw ConfigError(file.string() + ": no such file");
  if (std::filesystem::is_directory(status))
    throw ConfigError(file.string() + ": is a directory, expected a scenario file");
  // stdio rather than an ifstream: a read error (EIO) must not look like the end of the file,
  // which `ostream << rdbuf()` reports the same way (a failing read passed as "the file is empty").
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw ConfigError(file.string() + ": cannot be read: " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) text.append(buffer, got);
  if (std::ferror(in.get()) != 0)
    throw ConfigError(file.string() + ": cannot be read: " + std::strerror(errno));
  return parse_scenario(text, file.string(), overrides);
}

}  // namespace afmpc::io
