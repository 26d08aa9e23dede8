#include "afmpc/fuzzy/fuzzy_config.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {
namespace {

void validate_axis(const char* field, const std::vector<Real>& points) {
  if (points.empty() || points.size() > 7) {
    AFMPC_RAISE(ParameterError(field, "1 to 7 points", "got " + std::to_string(points.size()) + " points"));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string item = std::string(field) + "[" + std::to_string(i) + "]";
    if (!std::isfinite(points[i]) || !(std::abs(points[i]) < std::numbers::pi_v<Real> / 2.0)) {
      AFMPC_RAISE(ParameterError(item, "finite, |value| < pi/2 rad", "got " + format_number(points[i])));
    }
    if (i > 0 && !(points[i] > points[i - 1])) {
      AFMPC_RAISE(ParameterError(
          item, "> the previous point (" + format_number(points[i - 1]) + "), strictly increasing",
          "got " + format_number(points[i])));
    }
  }
}

}  // namespace

void FuzzyModelConfig::validate() const {
  validate_axis("phi_points_rad", phi_points_rad);
  validate_axis("theta_points_rad", theta_points_rad);
  if (!std::isfinite(sigma_rad) || sigma_rad <= 0.0) {
    AFMPC_RAISE(ParameterError("sigma_rad", "> 0 and finite", "got " + format_number(sigma_rad)));
  }
  // Below 1 mrad the blend is a hard switch and 1/(2 sigma^2) overflows for tiny widths (NaN
  // memberships); above 10 rad every membership over |angle| < pi/2 is within 5 % of the others.
  if (sigma_rad < 1e-3 || sigma_rad > 10.0) {
    AFMPC_RAISE(ParameterError("sigma_rad", "in [0.001, 10] rad", "got " + format_number(sigma_rad)));
  }
  if (discretisation != Discretisation::zoh && discretisation != Discretisation::euler) {
    AFMPC_RAISE(ParameterError("discretisation", "zoh or euler", "got an unknown enumerator"));
  }
}

}  // namespace afmpc
