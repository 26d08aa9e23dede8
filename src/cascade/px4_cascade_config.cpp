#include "afmpc/cascade/px4_cascade_config.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

// The upper bound of every gain and limit, as for QuadrotorParams: no vehicle is tuned beyond it,
// so a larger value is a unit mistake.
constexpr Real kLargest = 1e6;

void require_in(const char* field, Real v, Real lo, bool lo_open, const char* allowed) {
  const bool above = lo_open ? v > lo : v >= lo;
  if (!(above && v <= kLargest)) AFMPC_RAISE(ParameterError(field, allowed, "got " + format_number(v)));
}

/// (0, inf]: positive, NaN refused, +inf allowed (meaning "off").
void require_positive_or_inf(const char* field, Real v) {
  if (!(v > 0.0)) AFMPC_RAISE(ParameterError(field, "> 0 (inf: off)", "got " + format_number(v)));
}

}  // namespace

void Px4RateGains::validate() const {
  require_in("p", p, 0.0, false, "[0, 1e6]");
  require_in("i", i, 0.0, false, "[0, 1e6]");
  require_in("d", d, 0.0, false, "[0, 1e6]");
  require_in("ff", ff, 0.0, false, "[0, 1e6]");
  require_in("k", k, 0.0, true, "(0, 1e6]");
  require_in("integrator_limit", integrator_limit, 0.0, false, "[0, 1e6]");
}

void Px4CascadeConfig::validate() const {
  require_in("roll_p", roll_p, 0.0, false, "[0, 1e6]");
  require_in("pitch_p", pitch_p, 0.0, false, "[0, 1e6]");
  require_in("yaw_p", yaw_p, 0.0, false, "[0, 1e6]");
  if (!(yaw_weight >= 0.0 && yaw_weight <= 1.0)) {
    AFMPC_RAISE(ParameterError("yaw_weight", "[0, 1]", "got " + format_number(yaw_weight)));
  }
  require_in("roll_rate_max_rad_s", roll_rate_max_rad_s, 0.0, true, "(0, 1e6]");
  require_in("pitch_rate_max_rad_s", pitch_rate_max_rad_s, 0.0, true, "(0, 1e6]");
  require_in("yaw_rate_max_rad_s", yaw_rate_max_rad_s, 0.0, true, "(0, 1e6]");
  const struct {
    const char* name;
    const Px4RateGains& gains;
  } axes[] = {{"roll_rate", roll_rate}, {"pitch_rate", pitch_rate}, {"yaw_rate", yaw_rate}};
  for (const auto& axis : axes) {
    AFMPC_TRY { axis.gains.validate(); }
    AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in(axis.name)); }
  }
  require_positive_or_inf("d_term_cutoff_hz", d_term_cutoff_hz);
  require_positive_or_inf("integrator_attenuation_rate_rad_s", integrator_attenuation_rate_rad_s);
}

}  // namespace afmpc
