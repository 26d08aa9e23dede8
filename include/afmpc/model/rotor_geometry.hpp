#pragma once
/// Rotor geometry of a quadrotor and its effectiveness matrix [T; u] = E w (paper §1 for `plus`).
///
/// Body frame FRD: x forward, y right, z down (the PX4 / aerospace convention; positive roll is
/// right side down, positive pitch nose up, positive yaw nose right). Every rotor thrusts along -z
/// with f_i = k_T omega_i^2 [N] and its reaction (yaw) moment is +-k_D omega_i^2 [N m] about z.
/// A rotor at (x_i, y_i, 0) gives the moment r_i x f_i = (-y_i f_i, x_i f_i, 0).
///
/// Rotor numbering, positions (l = arm length) and spin directions, seen from above:
///
///   plus (the paper's mixer):          x (the plus arms turned 45 deg clockwise seen from above):
///   1 back   (-l,  0)   CCW            1 back-left   (-l/sqrt2, -l/sqrt2)  CCW
///   2 left   ( 0, -l)   CW             2 front-left  (+l/sqrt2, -l/sqrt2)  CW
///   3 front  (+l,  0)   CCW            3 front-right (+l/sqrt2, +l/sqrt2)  CCW
///   4 right  ( 0, +l)   CW             4 back-right  (-l/sqrt2, +l/sqrt2)  CW
///
/// In both frames the rotors are numbered clockwise seen from above and diagonal rotors spin the
/// same way; a CCW rotor (seen from above) pushes the body nose right (+k_D omega^2 about +z).
/// The x numbering maps to PX4's quad-x motors as 1 -> 2, 2 -> 3, 3 -> 1, 4 -> 4 (same spins).
#include <Eigen/Core>
#include <string_view>

#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

using RotorSpeeds = Eigen::Matrix<Real, 4, 1>;  ///< [omega_1 .. omega_4] [rad/s], numbered as above

/// Arrangement of the four rotors (see the file comment for numbering and positions).
enum class RotorFrame {
  plus,  ///< arms along the body x and y axes: the paper's mixer (§1)
  x,     ///< arms at +-45 deg from the body x axis: moment arm l / sqrt(2) on roll and pitch
};

/// "plus" or "x" -> RotorFrame; anything else throws ParameterError("frame", "plus or x", ...).
[[nodiscard]] RotorFrame parse_rotor_frame(std::string_view name);

/// The name parse_rotor_frame() accepts for `frame` ("plus" or "x").
[[nodiscard]] std::string_view rotor_frame_name(RotorFrame frame) noexcept;

/// The 4x4 effectiveness matrix E with [T; u1; u2; u3] = E w, w = [omega_1^2 .. omega_4^2]
/// [(rad/s)^2], T the collective thrust [N], u the body torques [N m] (FRD):
///   plus:  E = [ k_T    k_T    k_T    k_T  ]      x:  E = [ k_T    k_T    k_T    k_T  ]
///              [ 0      k_T l  0     -k_T l]              [ k_T d  k_T d -k_T d -k_T d]
///              [-k_T l  0      k_T l  0    ]              [-k_T d  k_T d  k_T d -k_T d]
///              [ k_D   -k_D    k_D   -k_D  ]              [ k_D   -k_D    k_D   -k_D  ]
/// with d = l / sqrt(2). The plus rows 2-4 are the paper's M (RotorMixer::torque_matrix()).
/// The rows are mutually orthogonal, so E is invertible for any k_T, k_D, l > 0.
/// Preconditions: params valid (QuadrotorParams::validate); not checked here.
[[nodiscard]] Eigen::Matrix4<Real> effectiveness_matrix(const QuadrotorParams& params,
                                                        RotorFrame frame) noexcept;

}  // namespace afmpc
