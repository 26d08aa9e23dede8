#pragma once
/// Unit quaternions <-> the paper's ZYX Euler angles, and the Euler singularity measure.
///
/// Conventions (the same as PX4's):
///  - Hamilton quaternion q = (w, x, y, z) = w + x i + y j + z k, ij = k, unit norm.
///  - q rotates body-frame vectors into the world frame: v_world = q v_body q^-1 = R(q) v_body
///    (body-to-world; Eigen::Quaterniond::toRotationMatrix() gives R(q)).
///  - Frames: body FRD (x forward, y right, z down) in world NED (x north, y east, z down).
///    The algebra below never uses which way an axis points, so it holds verbatim for body FLU in
///    world ENU: the same q gives the same (phi, theta, psi), each angle then measured about that
///    pair's own x, y, z axes. (One physical attitude has different angles in the two pairs, e.g. a
///    nose-right turn is +psi in NED and -psi in ENU; mixing the pairs is the caller's error.)
///  - ZYX Euler angles, the paper's: q = q_z(psi) q_y(theta) q_x(phi), i.e.
///    R = R_z(psi) R_y(theta) R_x(phi); phi roll, theta pitch, psi yaw [rad].
///    Principal ranges: phi, psi in [-pi, pi], theta in [-pi/2, pi/2].
///  - q and -q are the same rotation; every function here gives the same angles for both.
#include <Eigen/Geometry>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// |cos(theta)| below which an attitude counts as near the Euler singularity (theta = +-pi/2,
/// gimbal lock): |theta| > acos(0.05) = 87.13 deg. There d(phi, psi)/d(attitude) grows as
/// 1/|cos(theta)| (20 at the threshold), and the paper's kinematics divide by cos(theta).
inline constexpr Real kEulerSingularityCos = 0.05;

/// q = q_z(psi) q_y(theta) q_x(phi) [rad], unit; any finite angles (no range restriction).
/// In components, with c_a = cos(a/2), s_a = sin(a/2):
///   w = c_phi c_theta c_psi + s_phi s_theta s_psi,   x = s_phi c_theta c_psi - c_phi s_theta s_psi,
///   y = c_phi s_theta c_psi + s_phi c_theta s_psi,   z = c_phi c_theta s_psi - s_phi s_theta c_psi.
Eigen::Quaternion<Real> quaternion_from_euler(Real phi, Real theta, Real psi) noexcept;

/// The same for y = (phi, theta, psi) [rad], the paper's output order.
Eigen::Quaternion<Real> quaternion_from_euler(const Output& euler) noexcept;

/// (phi, theta, psi) [rad] of q, in the principal ranges. q is normalised first (any finite non-zero
/// q; q and -q give the same angles, as the formulas use only R(q), which is quadratic in q):
///   phi = atan2(R32, R33),  theta = atan2(-R31, hypot(R32, R33)),  psi = atan2(R21, R11).
/// At the singularity, when hypot(R32, R33) < 1e-12 (|theta| within 1e-12 rad of pi/2), only
/// psi - phi (theta = pi/2) or psi + phi (theta = -pi/2) is defined; the documented choice is
/// phi = 0 and psi = atan2(-R12, R22), theta = +-pi/2 exactly. The result then still satisfies
/// quaternion_from_euler(result) = +-q.
/// Precondition: q finite and non-zero (else the result is NaN).
Output euler_from_quaternion(const Eigen::Quaternion<Real>& q) noexcept;

/// |cos(theta)| of q's ZYX pitch, computed without the angles: hypot(R32, R33) (q normalised).
/// 1 for a level attitude, 0 at theta = +-pi/2. NaN for a non-finite or zero q.
Real euler_singularity_measure(const Eigen::Quaternion<Real>& q) noexcept;

/// euler_singularity_measure(q) < cos_threshold (default kEulerSingularityCos).
bool near_euler_singularity(const Eigen::Quaternion<Real>& q,
                            Real cos_threshold = kEulerSingularityCos) noexcept;

/// q with w >= 0 (and, when w = 0, the first non-zero of x, y, z positive): the representative
/// of the rotation whose angle is in [0, pi]. The same rotation as q.
Eigen::Quaternion<Real> canonical(const Eigen::Quaternion<Real>& q) noexcept;

}  // namespace afmpc
