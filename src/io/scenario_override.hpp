#pragma once
// Internal to io: key paths ("controllers[1].mpc.horizon") and applying `--set KEY=VALUE`
// overrides to a scenario's YAML tree before it is read.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io::detail {

/// Splits a well-formed key path "a.b[2].c" into {"a", "b", "[2]", "c"} (no checks: for the
/// field names of the library's own ParameterErrors).
std::vector<std::string> split_key(const std::string& key);

/// The key path of an override as Field paths spell it ("controllers[1].mpc"); throws
/// ConfigError "--set KEY: ..." when the path is malformed (empty part, bad index).
std::string normalise_key(const std::string& key);

/// Sets the override's value at its key path in `root` (a map), creating missing maps on the
/// way. A scalar controller entry (`- pid`) on the path becomes the map `{type: pid}` first, so
/// `controllers[1].label=mine` works on `controllers: [pid, mpc]`. Throws ConfigError
/// "--set KEY: ..." naming the part of the path that does not fit the file: a key into a list or
/// a scalar, an index into a map, a scalar or a missing value, an index past the end, or a
/// value that is not YAML.
void apply_override(YAML::Node& root, const Override& override_value);

}  // namespace afmpc::io::detail
