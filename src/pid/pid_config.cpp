#include "afmpc/pid/pid_config.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

void PidConfig::validate() const {
  if (!(closed_loop_pole >= 0.0 && closed_loop_pole < 1.0)) {
    AFMPC_RAISE(ParameterError("closed_loop_pole", "[0, 1)", "got " + format_number(closed_loop_pole)));
  }
}

}  // namespace afmpc
