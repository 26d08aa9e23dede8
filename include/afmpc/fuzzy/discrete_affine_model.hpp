#pragma once
/// Discrete-time affine models x+ = A x + B u + R and their discretisation (paper §3).
#include "afmpc/fuzzy/fuzzy_config.hpp"
#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// x_{k+1} = a x_k + b u_k + r over one sample (state [rad, rad/s], input [N m]).
/// The default value is the identity map (a = I, b = 0, r = 0), never an uninitialised model.
struct DiscreteAffineModel {
  StateMatrix a = StateMatrix::Identity();
  InputMatrix b = InputMatrix::Zero();
  State r = State::Zero();

  /// a x + b u + r.
  [[nodiscard]] State step(const State& x, const Input& u) const noexcept { return a * x + b * u + r; }
};

/// Discretises the continuous affine model x' = A x + B u + R under a zero-order hold of u
/// over one sample ts [s]:
///  - Discretisation::zoh:   exp(M ts) = [[Ad, Bd, Rd], [0, I, 0], [0, 0, 1]] with the augmented
///    M = [[A, B, R], [0, 0, 0]] (10 x 10), i.e. Ad = e^{A ts}, Bd = int_0^ts e^{A s} ds B,
///    Rd = int_0^ts e^{A s} ds R (exact for the affine model);
///  - Discretisation::euler: the paper's literal Ad = I + A ts, Bd = B ts, Rd = R ts.
/// Throws ParameterError("ts", ...) unless ts > 0 and finite. Design-time (allocates).
DiscreteAffineModel discretise(const AffineModel& continuous, Real ts_s, Discretisation method);

}  // namespace afmpc
