#include "afmpc/model/quadrotor_params.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "afmpc/model/error_policy.hpp"

namespace afmpc {
namespace {

// No parameter of a vehicle this model describes comes near 1e6 in SI units; beyond it the
// derived quantities (k_T l omega^2 torque bounds, PID gains ~ J/ts^3) overflow to Inf.
constexpr Real kLargestParameter = 1e6;
// The smallest coefficient of a real vehicle is a micro quadrotor's k_D (about 7e-10 N m s^2 for a
// 27 g one, J about 1.4e-5 kg m^2); 1e-12 stays well below it, and values near 1e-300 make the
// 1/J of the designs overflow (a singular steady-state gain).
constexpr Real kSmallestParameter = 1e-12;

void require_positive(const char* field, Real value) {
  if (!std::isfinite(value) || value <= 0.0) {
    AFMPC_RAISE(ParameterError(field, "> 0 and finite", "got " + format_number(value)));
  }
  if (value > kLargestParameter)
    AFMPC_RAISE(ParameterError(field, "<= 1e6 [SI units]", "got " + format_number(value)));
  if (value < kSmallestParameter)
    AFMPC_RAISE(ParameterError(field, ">= 1e-12 [SI units]", "got " + format_number(value)));
}

}  // namespace

void QuadrotorParams::validate() const {
  require_positive("mass_kg", mass_kg);
  require_positive("arm_length_m", arm_length_m);
  require_positive("thrust_coefficient", thrust_coefficient);
  require_positive("drag_coefficient", drag_coefficient);
  require_positive("inertia_xx", inertia_xx);
  require_positive("inertia_yy", inertia_yy);
  require_positive("inertia_zz", inertia_zz);
  require_positive("gravity", gravity);
  require_positive("omega_min", omega_min);
  if (!std::isfinite(omega_max) || omega_max <= omega_min) {
    AFMPC_RAISE(ParameterError("omega_max", "> omega_min (" + format_number(omega_min) + ") and finite",
                               "got " + format_number(omega_max)));
  }
  if (omega_max > kLargestParameter) {
    AFMPC_RAISE(ParameterError("omega_max", "<= 1e6 [SI units]", "got " + format_number(omega_max)));
  }
}

}  // namespace afmpc
