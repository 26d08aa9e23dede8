#pragma once
/// Fixed-size vector and matrix types of the attitude model (paper §1).
///
/// State order is the paper's x = [phi, p, theta, q, psi, r]: Euler angles [rad] interleaved with
/// the body rates [rad/s]. Input u = [u1, u2, u3] are body torques [N m]; output y = [phi, theta, psi].
#include <Eigen/Core>

#include "afmpc/scalar.hpp"

namespace afmpc {

inline constexpr int kStateDim = 6;
inline constexpr int kInputDim = 3;
inline constexpr int kOutputDim = 3;

using State = Eigen::Matrix<Real, kStateDim, 1>;
using Input = Eigen::Matrix<Real, kInputDim, 1>;
using Output = Eigen::Matrix<Real, kOutputDim, 1>;
using StateMatrix = Eigen::Matrix<Real, kStateDim, kStateDim>;
using InputMatrix = Eigen::Matrix<Real, kStateDim, kInputDim>;
using OutputMatrix = Eigen::Matrix<Real, kOutputDim, kStateDim>;

/// Indices into State, in the paper's order.
namespace state_index {
inline constexpr int kPhi = 0;    ///< roll angle [rad]
inline constexpr int kP = 1;      ///< roll rate [rad/s]
inline constexpr int kTheta = 2;  ///< pitch angle [rad]
inline constexpr int kQ = 3;      ///< pitch rate [rad/s]
inline constexpr int kPsi = 4;    ///< yaw angle [rad]
inline constexpr int kR = 5;      ///< yaw rate [rad/s]
}  // namespace state_index

/// y = C x picks the three angles: C = [e1, e3, e5]'.
inline OutputMatrix output_matrix() {
  OutputMatrix c = OutputMatrix::Zero();
  c(0, state_index::kPhi) = 1.0;
  c(1, state_index::kTheta) = 1.0;
  c(2, state_index::kPsi) = 1.0;
  return c;
}

/// The angles of a state, y = C x.
inline Output output_of(const State& x) {
  return Output(x(state_index::kPhi), x(state_index::kTheta), x(state_index::kPsi));
}

}  // namespace afmpc
