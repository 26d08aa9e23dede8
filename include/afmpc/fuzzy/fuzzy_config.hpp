#pragma once
/// Settings of the T-S fuzzy model (paper §3, docs/experiments.md "AFMPC").
#include <vector>

#include "afmpc/scalar.hpp"

namespace afmpc {

/// How a continuous local affine model x' = A x + B u + R becomes x+ = Ad x + Bd u + Rd.
enum class Discretisation {
  zoh,    ///< exact zero-order hold: exp([A B R; 0 0 0] ts) (default)
  euler,  ///< the paper's literal A = I + A ts, B = B ts, R = R ts
};

/// Operating-point grid over the premise variables (phi, theta) and Gaussian memberships.
struct FuzzyModelConfig {
  std::vector<Real> phi_points_rad{-0.5, 0.0, 0.5};    ///< grid in phi [rad]
  std::vector<Real> theta_points_rad{-0.5, 0.0, 0.5};  ///< grid in theta [rad]
  Real sigma_rad = 0.25;                               ///< Gaussian width [rad], > 0
  Discretisation discretisation = Discretisation::zoh;
  /// Throws ParameterError: 1..7 points per axis, strictly increasing, finite, |point| < pi/2;
  /// sigma > 0 and finite.
  void validate() const;
};

}  // namespace afmpc
