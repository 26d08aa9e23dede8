#pragma once
/// Settings of the disturbance observer (paper §2).
#include "afmpc/model/types.hpp"

namespace afmpc {

/// How the estimate d̂ is used by the MPC (DESIGN.md, SCENARIOS.md "Timing and conventions").
enum class Compensation {
  paper,       ///< u = u_c + K_d d̂, then saturated; QP limits and rate limit on u_c
  integrated,  ///< d̂ enters the prediction; QP limits on the total command
};

struct ObserverConfig {
  Input lambda = Input::Constant(0.5);  ///< Lambda = diag(lambda), |lambda_i| < 1 (SCENARIOS.md 0.5)
  Compensation compensation = Compensation::paper;
  void validate() const;  ///< throws ParameterError
};

}  // namespace afmpc
