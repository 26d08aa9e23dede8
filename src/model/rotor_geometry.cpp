#include "afmpc/model/rotor_geometry.hpp"

#include <numbers>
#include <string>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

RotorFrame parse_rotor_frame(std::string_view name) {
  if (name == "plus") return RotorFrame::plus;
  if (name == "x") return RotorFrame::x;
  AFMPC_RAISE(ParameterError("frame", "plus or x", "got '" + std::string(name) + "'"));
}

std::string_view rotor_frame_name(RotorFrame frame) noexcept {
  switch (frame) {
    case RotorFrame::plus:
      return "plus";
    case RotorFrame::x:
      return "x";
  }
  return "plus";  // unreachable for a valid enumerator
}

Eigen::Matrix4<Real> effectiveness_matrix(const QuadrotorParams& params, RotorFrame frame) noexcept {
  const Real kt = params.thrust_coefficient;
  const Real kd = params.drag_coefficient;
  // The same product as RotorMixer, so the plus matrix equals the paper's mixer bit for bit.
  const Real kl = params.thrust_coefficient * params.arm_length_m;
  Eigen::Matrix4<Real> e;
  e.row(0).setConstant(kt);
  e.row(3) << kd, -kd, kd, -kd;
  if (frame == RotorFrame::x) {
    const Real kx = kl * std::numbers::sqrt2 / 2.0;  // k_T l / sqrt(2)
    e.row(1) << kx, kx, -kx, -kx;
    e.row(2) << -kx, kx, kx, -kx;
  } else {
    e.row(1) << 0.0, kl, 0.0, -kl;
    e.row(2) << -kl, 0.0, kl, 0.0;
  }
  return e;
}

}  // namespace afmpc
