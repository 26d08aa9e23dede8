#pragma once
/// The command a controller returns each sample, with its per-step diagnostics.
#include <array>
#include <cstdint>
#include <limits>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// Maximum number of fuzzy rules whose memberships the diagnostics carry (a 7 x 7 grid).
inline constexpr int kMaxRules = 49;

/// Outcome of the step's optimisation, independent of the QP module's own status type.
enum class SolveStatus : std::uint8_t {
  not_run,                ///< the controller solves no QP (PID), or the step faulted before it
  optimal,                ///< solved to optimality
  iteration_limit,        ///< the solver's iteration cap was reached; fallback used
  infeasible,             ///< the QP was reported infeasible; fallback used
  not_positive_definite,  ///< the Hessian was not positive definite; fallback used
};

/// Fault and event flags of one step (bit set).
enum class StepFlag : std::uint32_t {
  none = 0,
  non_finite_measurement = 1u << 0,  ///< x had a NaN/Inf entry: the fallback command was returned
  qp_not_optimal = 1u << 1,          ///< the QP was not solved to optimality: fallback command
  command_saturated = 1u << 2,       ///< the command was clamped to the input bounds
  horizon_cap_reached = 1u << 3,     ///< an unbounded horizon policy hit its allocation cap
  recovered = 1u << 4,               ///< first valid step after a fault: the controller was reset
};

constexpr StepFlag operator|(StepFlag a, StepFlag b) {
  return static_cast<StepFlag>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
constexpr StepFlag& operator|=(StepFlag& a, StepFlag b) { return a = a | b; }
constexpr bool has_flag(StepFlag set, StepFlag flag) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(flag)) != 0;
}

/// What happened inside one controller step. Fields that do not apply keep their defaults
/// (e.g. horizon = 0 and solve_status = not_run for PID; disturbance_estimate_valid = false
/// without an observer) so "not applicable" is never confused with a plausible zero.
struct StepDiagnostics {
  int horizon = 0;          ///< prediction horizon Np used by this step's QP (0: none)
  int control_horizon = 0;  ///< effective control horizon min(Nc, Np) (0: none)
  SolveStatus solve_status = SolveStatus::not_run;
  int qp_iterations = 0;
  StepFlag flags = StepFlag::none;
  bool disturbance_estimate_valid = false;
  Input disturbance_estimate = Input::Zero();  ///< d̂_k [N m] when valid
  Input optimiser_command = Input::Zero();     ///< u_c, the QP's first move [N m] (MPC family)
  int rule_count = 0;                          ///< number of valid entries in memberships
  std::array<Real, kMaxRules> memberships{};   ///< normalised mu_i(z_k)
  Real tracking_error = std::numeric_limits<Real>::quiet_NaN();  ///< e(k) = ||y_k - r_k|| [rad]
};

/// A controller's output for one sample: the torque to hold over [t_k, t_k + ts) [N m],
/// always finite and within the controller's input bounds, and what happened.
struct Command {
  Input torque = Input::Zero();
  StepDiagnostics diagnostics;
};

}  // namespace afmpc
