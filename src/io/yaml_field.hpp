#pragma once
// Internal to io: typed, located access to a YAML tree, with one error format for every problem.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "afmpc/io/config_error.hpp"

namespace afmpc::io::detail {

/// A value of an enum and the name a file gives it.
template <typename Value>
using NamedValue = std::pair<const char*, Value>;

/// Where the text came from: the file name and the key paths set on the command line.
struct Source {
  std::string file;
  std::set<std::string> overridden_keys;
};

/// A value at a key path, possibly seen through several layers (a controller entry's overrides
/// over the scenario's shared block): the first layer that defines a key wins.
class Field {
 public:
  struct Layer {
    YAML::Node node;
    std::string path;  // the key path as written in the file, e.g. "mpc.horizon"
  };

  Field(const Source& source, std::vector<Layer> layers) : source_(&source), layers_(std::move(layers)) {}
  Field(const Source& source, YAML::Node node, std::string path)
      : Field(source, std::vector<Layer>{{node, std::move(path)}}) {}

  /// The layers of `top` over those of `bottom` (top wins); the undefined ones are dropped.
  static Field over(const Field& top, const Field& bottom);

  [[nodiscard]] bool defined() const;
  [[nodiscard]] const std::string& path() const;  // of the winning layer

  /// The child at `key`, layered; undefined when no layer has it.
  [[nodiscard]] Field child(const std::string& key) const;
  /// The child at `key`; error "missing required key" (then ` (expected)` when given) if undefined.
  [[nodiscard]] Field required(const std::string& key, const std::string& expected = "") const;
  /// Error "missing required key" at the first of `keys` that is undefined (all checked before
  /// any is read, so a missing key is reported before a bad value of another).
  void require_keys(std::initializer_list<const char*> keys) const;
  /// Element i of a sequence (first defining layer only).
  [[nodiscard]] Field element(std::size_t i) const;
  [[nodiscard]] std::size_t sequence_size() const;  // throws unless a sequence

  /// Error unless every layer is a map whose keys are all in `allowed` (suggests near misses).
  void expect_map(std::initializer_list<const char*> allowed) const;
  void expect_map(const std::vector<std::string>& allowed) const;
  [[nodiscard]] bool is_map() const;
  [[nodiscard]] bool is_sequence() const;
  [[nodiscard]] bool is_scalar() const;
  /// Keys of the winning layer's map, in file order.
  [[nodiscard]] std::vector<std::string> keys() const;

  [[nodiscard]] double as_number() const;  // finite only
  [[nodiscard]] int as_int(int min, int max) const;
  [[nodiscard]] std::uint64_t as_uint64() const;
  [[nodiscard]] bool as_bool() const;
  [[nodiscard]] std::string as_string() const;
  /// The value as flow-style YAML text ("12", "zoh", "[1, 1, 1]"), whatever its kind.
  [[nodiscard]] std::string as_yaml_text() const;
  /// One of `choices` (exact match), else an error listing them.
  [[nodiscard]] std::string as_choice(std::initializer_list<const char*> choices) const;
  [[nodiscard]] std::string as_choice(const std::vector<std::string>& choices) const;
  /// The value paired with the name written, of `choices` in the order the error lists them
  /// (a table of setting_names.hpp, e.g. `as_enum(kDiscretisationNames)`).
  template <typename Value, std::size_t N>
  [[nodiscard]] Value as_enum(const NamedValue<Value> (&choices)[N]) const;

  /// Read into `target` only when defined (keeps the default otherwise).
  void read_number(const char* key, double& target) const;
  void read_int(const char* key, int& target, int min, int max) const;
  void read_bool(const char* key, bool& target) const;
  template <typename Value, std::size_t N>
  void read_enum(const char* key, Value& target, const NamedValue<Value> (&choices)[N]) const;

  [[noreturn]] void fail(const std::string& problem) const;
  /// "<file>:<line>:<col>" or "--set <key>" or "<file>" for this field.
  [[nodiscard]] std::string location() const;

 private:
  [[nodiscard]] const Layer* winning() const;
  [[nodiscard]] std::string scalar_text() const;
  const Source* source_;
  std::vector<Layer> layers_;
};

template <typename Value, std::size_t N>
Value Field::as_enum(const NamedValue<Value> (&choices)[N]) const {
  std::vector<std::string> names;
  for (const auto& choice : choices) names.emplace_back(choice.first);
  const std::string chosen = as_choice(names);  // throws unless one of the names
  for (const auto& [name, value] : choices) {
    if (chosen == name) return value;
  }
  return choices[0].second;  // not reached
}

template <typename Value, std::size_t N>
void Field::read_enum(const char* key, Value& target, const NamedValue<Value> (&choices)[N]) const {
  const Field c = child(key);
  if (c.defined()) target = c.as_enum(choices);
}

/// The items separated by ", " ("a, b, c"), as the messages list allowed keys and values.
std::string join(const std::vector<std::string>& items);

/// "did you mean 'x'?" for the closest allowed key within edit distance 2, else "".
std::string suggestion(const std::string& key, const std::vector<std::string>& allowed);

/// "<file>: <problem>" style error for a whole-file issue.
[[noreturn]] void fail_file(const Source& source, const std::string& problem);

}  // namespace afmpc::io::detail
