#pragma once
/// The motor lag in the prediction model: a first-order response of the achieved body torque
/// tau to the commanded torque u on every axis, tau' = (u - tau) / T_a (docs/flight-rates.md
/// "Motor lag in the prediction").
///
/// With it the attitude model x' = A x + B tau + R (paper §1, linearised per rule) becomes the
/// augmented model of z = [x; tau] driven by u. Discretised exactly over a step Tp with u held
/// (zero-order hold):
///   x_{j+1}   = A_d x_j + B_tau tau_j + (B_d - B_tau) u_j + R_d,
///   tau_{j+1} = a tau_j + (1 - a) u_j,   a = exp(-Tp / T_a),
/// where A_d, B_d, R_d are the ZOH model without the lag (discretise()), so that tau_j = u_j gives
/// that model back, and B_tau = int_0^Tp e^{A_c s} B_c e^{-(Tp - s) / T_a} ds is the effect over
/// the step of the torque present at its start.
#include <span>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/dynamics.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// The lag's part of one discrete model over Tp (see the file comment).
struct ActuatorLagTerms {
  InputMatrix b_torque = InputMatrix::Zero();  ///< B_tau: effect of tau_j on x_{j+1}
  Input pole = Input::Zero();                  ///< a = exp(-Tp / T_a), in (0, 1)
};

/// Largest accepted motor time constant T_a [s].
inline constexpr Real kMaxActuatorTimeConstant = 10.0;

/// Throws ParameterError(field, "0 (off) or in (0, 10] s", ...) unless T_a is 0 or in (0, 10].
void validate_actuator_time_constant(Real time_constant_s, const char* field = "actuator_time_constant_s");

/// B_tau and a of the continuous model over ts under a zero-order hold of u (exact: the exponential
/// of the 13 x 13 block matrix of [x; tau; u; 1]). Design-time (allocates); throws ParameterError
/// unless ts > 0 and T_a > 0, both finite.
ActuatorLagTerms discretise_actuator_lag(const AffineModel& continuous, Real ts_s, Real time_constant_s);

/// The lag terms of every rule of a T-S model (FuzzyModel, paper §3), on the model's own step, and
/// their blend with the same memberships: B_tau = sum_i mu_i B_tau_i (a is the same for every rule).
/// Construction linearises each rule at its operating point as FuzzyModel does (allocates); blend()
/// is noexcept and allocation-free.
class ActuatorLagModel {
 public:
  /// Throws ParameterError: validate_actuator_time_constant(T_a) with T_a > 0, and "discretisation"
  /// unless `model` is discretised by zoh (the lag is exact only with the exact model).
  ActuatorLagModel(const QuadrotorParams& nominal, const FuzzyModel& model, Real time_constant_s);

  [[nodiscard]] int rule_count() const noexcept { return static_cast<int>(rules_.size()); }
  [[nodiscard]] const ActuatorLagTerms& rule_terms(int rule) const { return rules_.at(rule); }
  [[nodiscard]] Real time_constant_s() const noexcept { return time_constant_s_; }

  /// out = sum_i mu_i terms_i for the memberships of FuzzyModel::blend() (size rule_count()).
  void blend(std::span<const Real> memberships, ActuatorLagTerms& out) const noexcept;

 private:
  std::vector<ActuatorLagTerms> rules_;
  Real time_constant_s_ = 0.0;
};

/// The controller's model of the torque the motors produce, advanced every sample ts by the
/// torque sent: tau_{k+1} = a tau_k + (1 - a) u_k with a = exp(-ts / T_a). mean_over_sample() is
/// the mean of tau(t) over the sample that starts now when u_k is held,
///   tau_bar = beta tau_k + (1 - beta) u_k,   beta = (T_a / ts) (1 - a),
/// the torque that a model without the lag should be told was applied (the observer's record).
class ActuatorLagState {
 public:
  ActuatorLagState() = default;
  /// T_a > 0 [s] and ts > 0 [s], validated by the caller.
  ActuatorLagState(Real time_constant_s, Real sample_time_s) noexcept;

  [[nodiscard]] const Input& torque() const noexcept { return torque_; }  ///< tau_k [N m]
  [[nodiscard]] Input mean_over_sample(const Input& sent) const noexcept {
    return beta_ * torque_ + (1.0 - beta_) * sent;
  }
  void advance(const Input& sent) noexcept { torque_ = pole_ * torque_ + (1.0 - pole_) * sent; }
  void reset() noexcept { torque_.setZero(); }

 private:
  Input torque_ = Input::Zero();
  Real pole_ = 0.0;
  Real beta_ = 0.0;
};

}  // namespace afmpc
