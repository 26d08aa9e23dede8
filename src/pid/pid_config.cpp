#include "afmpc/pid/pid_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

void PidConfig::validate() const {
  if (!(closed_loop_pole >= 0.0 && closed_loop_pole < 1.0)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", closed_loop_pole);
    throw ParameterError("closed_loop_pole", "[0, 1)", std::string("got ") + buffer);
  }
}

}  // namespace afmpc
