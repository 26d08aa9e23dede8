#pragma once
/// Text of a double for messages and text files: the shortest that reads back to the same value.
#include <charconv>
#include <string>

namespace afmpc {

/// The shortest decimal text that reads back (std::from_chars, strtod, YAML) to the bitwise
/// same double: 0.2 -> "0.2", 1.0 / 3 -> "0.3333333333333333", 40 -> "40", 1e6 -> "1e+06",
/// 5e-324 -> "5e-324", -0.0 -> "-0"; infinities and NaN as "inf", "-inf", "nan".
/// std::to_chars without a precision: fixed or scientific, whichever is shorter (fixed on a tie).
inline std::string format_number(double value) {
  char buffer[32];  // the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace afmpc
