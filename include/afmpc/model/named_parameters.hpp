#pragma once
/// The settings a registered extension (a horizon rule, an observer law; docs/extending.md)
/// declares beyond the shared keys of its block, and the values a scenario gives for them.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace afmpc {

/// A setting an extension reads beyond its block's shared keys: its key, default and allowed range.
struct ParameterSpec {
  std::string key;             ///< e.g. "dead_band_rad"; letters, digits and '_'
  double default_value = 0.0;  ///< used when the scenario does not give the key
  double lowest = 0.0;         ///< allowed range [lowest, highest], both inclusive
  double highest = 0.0;
  bool integer = false;     ///< the value must be a whole number
  std::string description;  ///< one line with the unit, for docs and messages
};

/// One such setting as a scenario gives it.
struct NamedValue {
  std::string key;
  double value = 0.0;
};

/// The value of `key` in `values`, when given.
[[nodiscard]] std::optional<double> find_named_value(const std::vector<NamedValue>& values,
                                                     std::string_view key);
/// Sets (or replaces) `key` in `values`.
void set_named_value(std::vector<NamedValue>& values, std::string_view key, double value);

}  // namespace afmpc
