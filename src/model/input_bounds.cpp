#include "afmpc/model/input_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace afmpc {

Input InputBounds::saturate(const Input& u) const {
  Input out;
  for (int i = 0; i < kInputDim; ++i) {
    out(i) = std::isnan(u(i)) ? 0.0 : std::clamp(u(i), -upper(i), upper(i));
  }
  return out;
}

bool InputBounds::contains(const Input& u, Real tolerance) const {
  for (int i = 0; i < kInputDim; ++i) {
    if (!(std::abs(u(i)) <= upper(i) + tolerance)) return false;
  }
  return true;
}

InputBounds input_bounds(const QuadrotorParams& params) {
  const Real w_max2 = params.omega_max * params.omega_max;
  const Real w_min2 = params.omega_min * params.omega_min;
  InputBounds bounds;
  bounds.upper(0) = params.thrust_coefficient * params.arm_length_m * (w_max2 - w_min2);
  bounds.upper(1) = bounds.upper(0);
  bounds.upper(2) = params.drag_coefficient * (2.0 * w_max2 - 2.0 * w_min2);
  return bounds;
}

}  // namespace afmpc
