#include "afmpc/model/dynamics.hpp"

#include <cmath>

namespace afmpc {

using namespace state_index;

State dynamics(const QuadrotorParams& params, const State& x, const Input& u) {
  const Real phi = x(kPhi), p = x(kP), theta = x(kTheta), q = x(kQ), r = x(kR);
  const Real jx = params.inertia_xx, jy = params.inertia_yy, jz = params.inertia_zz;
  const Real s_phi = std::sin(phi), c_phi = std::cos(phi);
  const Real c_theta = std::cos(theta), t_theta = std::tan(theta);
  const Real body_to_euler = q * s_phi + r * c_phi;

  State dx;
  dx(kPhi) = p + body_to_euler * t_theta;
  dx(kP) = (jy - jz) / jx * q * r + u(0) / jx;
  dx(kTheta) = q * c_phi - r * s_phi;
  dx(kQ) = u(1) / jy + (jz - jx) / jy * p * r;
  dx(kPsi) = body_to_euler / c_theta;
  dx(kR) = u(2) / jz + (jx - jy) / jz * p * q;
  return dx;
}

StateMatrix state_jacobian(const QuadrotorParams& params, const State& x, const Input& /*u*/) {
  const Real phi = x(kPhi), p = x(kP), theta = x(kTheta), q = x(kQ), r = x(kR);
  const Real jx = params.inertia_xx, jy = params.inertia_yy, jz = params.inertia_zz;
  const Real s_phi = std::sin(phi), c_phi = std::cos(phi);
  const Real s_theta = std::sin(theta), c_theta = std::cos(theta), t_theta = std::tan(theta);
  const Real a_p = (jy - jz) / jx, a_q = (jz - jx) / jy, a_r = (jx - jy) / jz;
  const Real body_to_euler = q * s_phi + r * c_phi;       // q sin(phi) + r cos(phi)
  const Real body_to_euler_dphi = q * c_phi - r * s_phi;  // its derivative in phi

  StateMatrix a = StateMatrix::Zero();
  a(kPhi, kPhi) = body_to_euler_dphi * t_theta;
  a(kPhi, kP) = 1.0;
  a(kPhi, kTheta) = body_to_euler / (c_theta * c_theta);
  a(kPhi, kQ) = s_phi * t_theta;
  a(kPhi, kR) = c_phi * t_theta;

  a(kP, kQ) = a_p * r;
  a(kP, kR) = a_p * q;

  a(kTheta, kPhi) = -body_to_euler;
  a(kTheta, kQ) = c_phi;
  a(kTheta, kR) = -s_phi;

  a(kQ, kP) = a_q * r;
  a(kQ, kR) = a_q * p;

  a(kPsi, kPhi) = body_to_euler_dphi / c_theta;
  a(kPsi, kTheta) = body_to_euler * s_theta / (c_theta * c_theta);
  a(kPsi, kQ) = s_phi / c_theta;
  a(kPsi, kR) = c_phi / c_theta;

  a(kR, kP) = a_r * q;
  a(kR, kQ) = a_r * p;
  return a;
}

InputMatrix input_jacobian(const QuadrotorParams& params) {
  InputMatrix b = InputMatrix::Zero();
  b(kP, 0) = 1.0 / params.inertia_xx;
  b(kQ, 1) = 1.0 / params.inertia_yy;
  b(kR, 2) = 1.0 / params.inertia_zz;
  return b;
}

AffineModel linearise(const QuadrotorParams& params, const State& x0, const Input& u0) {
  AffineModel model;
  model.a = state_jacobian(params, x0, u0);
  model.b = input_jacobian(params);
  model.r = dynamics(params, x0, u0) - model.a * x0 - model.b * u0;
  return model;
}

}  // namespace afmpc
