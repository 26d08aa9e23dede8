#pragma once
/// The field a ParameterError names, for tests of validation messages.
#include <string>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc::test {

/// Runs `call`; the field() of the ParameterError it throws, or "(no throw)".
template <class Call>
std::string thrown_field(Call&& call) {
  try {
    call();
  } catch (const ParameterError& e) {
    return e.field();
  }
  return "(no throw)";
}

}  // namespace afmpc::test
