#include "named_registry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

std::optional<double> find_named_value(const std::vector<NamedValue>& values, std::string_view key) {
  for (const NamedValue& v : values) {
    if (v.key == key) return v.value;
  }
  return std::nullopt;
}

void set_named_value(std::vector<NamedValue>& values, std::string_view key, double value) {
  for (NamedValue& v : values) {
    if (v.key == key) {
      v.value = value;
      return;
    }
  }
  values.push_back({std::string(key), value});
}

namespace detail {

bool is_word(const std::string& text, const char* extra) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [extra](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || std::strchr(extra, c) != nullptr;
  });
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void check_declaration(const std::string& name, const std::vector<ParameterSpec>& declared,
                       const std::string& owner, std::span<const char* const> shared_keys) {
  if (!is_word(name, "-"))
    AFMPC_RAISE(std::invalid_argument(owner + ": a name of letters, digits, '_' and '-'"));
  for (const ParameterSpec& p : declared) {
    const std::string what = owner + ", parameter '" + p.key + "': ";
    if (!is_word(p.key)) AFMPC_RAISE(std::invalid_argument(what + "a key of letters, digits and '_'"));
    if (std::find(shared_keys.begin(), shared_keys.end(), p.key) != shared_keys.end())
      AFMPC_RAISE(std::invalid_argument(what + "a shared key of its block cannot be redeclared"));
    if (!(p.lowest <= p.highest) || !std::isfinite(p.lowest) || !std::isfinite(p.highest))
      AFMPC_RAISE(std::invalid_argument(what + "an empty or non-finite range"));
    if (!(p.default_value >= p.lowest && p.default_value <= p.highest))
      AFMPC_RAISE(std::invalid_argument(what + "the default lies outside the range"));
  }
}

void check_given(const std::vector<NamedValue>& given, const std::vector<ParameterSpec>& declared,
                 const std::string& owner) {
  for (const NamedValue& p : given) {
    const auto spec = std::find_if(declared.begin(), declared.end(),
                                   [&](const ParameterSpec& s) { return s.key == p.key; });
    if (spec == declared.end()) {
      std::string own;
      for (const ParameterSpec& s : declared) own += (own.empty() ? "" : ", ") + s.key;
      AFMPC_RAISE(ParameterError(p.key,
                                 "a setting of " + owner + " (its own: " + (own.empty() ? "none" : own) + ")",
                                 owner + " has no setting '" + p.key + "'"));
    }
    const bool whole = !spec->integer || std::floor(p.value) == p.value;
    if (!(p.value >= spec->lowest && p.value <= spec->highest) || !whole) {
      AFMPC_RAISE(ParameterError(p.key,
                                 std::string(spec->integer ? "an integer " : "") + "in [" +
                                     format_number(spec->lowest) + ", " + format_number(spec->highest) +
                                     "] (" + spec->description + ")",
                                 "got " + format_number(p.value)));
    }
  }
}

double declared_value(const std::vector<NamedValue>& given, const std::vector<ParameterSpec>& declared,
                      std::string_view key, const char* reader) {
  for (const ParameterSpec& spec : declared) {
    if (spec.key == key) return find_named_value(given, key).value_or(spec.default_value);
  }
  AFMPC_RAISE(
      std::logic_error(std::string(reader) + " reads '" + std::string(key) + "', which it does not declare"));
}

}  // namespace detail
}  // namespace afmpc
