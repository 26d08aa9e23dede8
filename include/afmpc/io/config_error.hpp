#pragma once
/// The error for bad user input: a configuration file, a --set override or a CLI value.
#include <stdexcept>
#include <string>

namespace afmpc::io {

/// what() is one line "<where>: <key>: <problem>", where <where> is "<file>:<line>:<column>",
/// "<file>" (a default value or a whole-file problem) or "--set <key>" for a command-line override.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace afmpc::io
