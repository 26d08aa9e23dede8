#include "afmpc/observer/observer_config.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

void ObserverConfig::validate() const {
  for (int i = 0; i < kInputDim; ++i) {
    if (!std::isfinite(lambda(i)) || !(std::abs(lambda(i)) < 1.0)) {
      AFMPC_RAISE(ParameterError("lambda[" + std::to_string(i) + "]", "finite, |lambda| < 1",
                                 "got " + format_number(lambda(i))));
    }
  }
  if (time_constant_s && !(std::isfinite(*time_constant_s) && *time_constant_s > 0.0)) {
    AFMPC_RAISE(
        ParameterError("time_constant_s", "> 0 and finite [s]", "got " + format_number(*time_constant_s)));
  }
  if (compensation != Compensation::paper && compensation != Compensation::integrated) {
    AFMPC_RAISE(ParameterError("compensation", "paper or integrated", "got an unknown enumerator"));
  }
  if (form != ObserverForm::literal && form != ObserverForm::increment) {
    AFMPC_RAISE(ParameterError("form", "literal or increment", "got an unknown enumerator"));
  }
}

std::optional<double> ObserverConfig::parameter(std::string_view key) const {
  return find_named_value(parameters, key);
}

void ObserverConfig::set_parameter(std::string_view key, double value) {
  set_named_value(parameters, key, value);
}

}  // namespace afmpc
