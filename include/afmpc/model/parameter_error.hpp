#pragma once
/// The error thrown when a configuration value is outside its allowed range.
#include <stdexcept>
#include <string>

#include "afmpc/model/format_number.hpp"  // format_number, for the "got ..." of every message

namespace afmpc {

/// Thrown at construction/validation time for a bad configuration value.
/// `field()` is the dotted name of the offending field (e.g. "inertia_xx") relative to the
/// struct that was validated, and `allowed()` the allowed range in words (e.g. "> 0").
/// The `io` layer maps the field to a file, line and key path.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string field, std::string allowed, const std::string& detail)
      : std::invalid_argument(field + ": " + detail + " (allowed: " + allowed + ")"),
        field_(std::move(field)),
        allowed_(std::move(allowed)),
        detail_(detail) {}

  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] const std::string& allowed() const noexcept { return allowed_; }
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

  /// The same error with `prefix.` prepended to the field path (for nested structs).
  [[nodiscard]] ParameterError nested_in(const std::string& prefix) const {
    return ParameterError(prefix + "." + field_, allowed_, detail_);
  }

 private:
  std::string field_;
  std::string allowed_;
  std::string detail_;
};

}  // namespace afmpc
