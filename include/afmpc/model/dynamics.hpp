#pragma once
/// Nonlinear attitude dynamics x' = f(x, u) and its analytic linearisation (paper §1).
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// x' = f(x, u) of paper §1:
///   phi'   = p + (q sin(phi) + r cos(phi)) tan(theta)
///   p'     = (Jyy - Jzz)/Jxx q r + u1/Jxx
///   theta' = q cos(phi) - r sin(phi)
///   q'     = u2/Jyy + (Jzz - Jxx)/Jyy p r
///   psi'   = (q sin(phi) + r cos(phi)) / cos(theta)
///   r'     = u3/Jzz + (Jxx - Jyy)/Jzz p q
/// x in the paper's order [rad, rad/s], u [N m]. Defined for |theta| < pi/2.
State dynamics(const QuadrotorParams& params, const State& x, const Input& u);

/// The continuous-time affine model f(x, u) ~= A x + B u + R around (x0, u0):
/// A = df/dx(x0, u0), B = df/du(x0, u0), R = f(x0, u0) - A x0 - B u0 (the paper's R̄_i).
struct AffineModel {
  StateMatrix a = StateMatrix::Zero();
  InputMatrix b = InputMatrix::Zero();
  State r = State::Zero();
};

/// df/dx at (x, u), analytic.
StateMatrix state_jacobian(const QuadrotorParams& params, const State& x, const Input& u);

/// df/du, analytic (constant: diag(1/Jxx, 1/Jyy, 1/Jzz) in rows p, q, r).
InputMatrix input_jacobian(const QuadrotorParams& params);

/// The affine linearisation of f around (x0, u0).
AffineModel linearise(const QuadrotorParams& params, const State& x0, const Input& u0);

}  // namespace afmpc
