#include "afmpc/fuzzy/actuator_lag.hpp"

#include <cassert>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

void validate_actuator_time_constant(Real time_constant_s, const char* field) {
  if (!std::isfinite(time_constant_s) || time_constant_s < 0.0 ||
      time_constant_s > kMaxActuatorTimeConstant) {
    AFMPC_RAISE(ParameterError(field, "0 (off) or in (0, 10] s", "got " + format_number(time_constant_s)));
  }
}

ActuatorLagTerms discretise_actuator_lag(const AffineModel& continuous, Real ts_s, Real time_constant_s) {
  if (!std::isfinite(ts_s) || ts_s <= 0.0) {
    AFMPC_RAISE(ParameterError("ts", "> 0 and finite [s]", "got " + format_number(ts_s)));
  }
  if (!std::isfinite(time_constant_s) || time_constant_s <= 0.0) {
    AFMPC_RAISE(ParameterError("actuator_time_constant_s", "> 0 and finite [s]",
                               "got " + format_number(time_constant_s)));
  }
  // d/dt [x; tau; u; 1] = M [x; tau; u; 1], with u and the constant 1 held over the step.
  constexpr int kTau = kStateDim;
  constexpr int kU = kStateDim + kInputDim;
  constexpr int kOne = kStateDim + 2 * kInputDim;
  constexpr int n = kOne + 1;
  using Augmented = Eigen::Matrix<Real, n, n>;
  Augmented m = Augmented::Zero();
  m.topLeftCorner<kStateDim, kStateDim>() = continuous.a;
  m.block<kStateDim, kInputDim>(0, kTau) = continuous.b;
  m.block<kStateDim, 1>(0, kOne) = continuous.r;
  const Real rate = 1.0 / time_constant_s;
  m.block<kInputDim, kInputDim>(kTau, kTau).diagonal().setConstant(-rate);
  m.block<kInputDim, kInputDim>(kTau, kU).diagonal().setConstant(rate);
  const Augmented phi = (m * ts_s).exp();
  ActuatorLagTerms out;
  out.b_torque = phi.block<kStateDim, kInputDim>(0, kTau);
  out.pole.setConstant(std::exp(-ts_s / time_constant_s));  // phi's (tau, tau) block, without its rounding
  return out;
}

ActuatorLagModel::ActuatorLagModel(const QuadrotorParams& nominal, const FuzzyModel& model,
                                   Real time_constant_s)
    : time_constant_s_(time_constant_s) {
  validate_actuator_time_constant(time_constant_s);
  if (time_constant_s <= 0.0) {
    AFMPC_RAISE(ParameterError("actuator_time_constant_s", "in (0, 10] s for a lag model", "got 0"));
  }
  if (model.discretisation() != Discretisation::zoh) {
    AFMPC_RAISE(
        ParameterError("discretisation", "zoh with a motor lag (actuator_time_constant_s > 0)", "got euler"));
  }
  rules_.reserve(static_cast<std::size_t>(model.rule_count()));
  for (int i = 0; i < model.rule_count(); ++i) {
    State x0 = State::Zero();  // the rule's linearisation point, as FuzzyModel's
    x0(state_index::kPhi) = model.operating_point(i).phi_rad;
    x0(state_index::kTheta) = model.operating_point(i).theta_rad;
    rules_.push_back(discretise_actuator_lag(linearise(nominal, x0, Input::Zero()), model.sample_time_s(),
                                             time_constant_s));
  }
}

void ActuatorLagModel::blend(std::span<const Real> memberships, ActuatorLagTerms& out) const noexcept {
  assert(memberships.size() == rules_.size());
  out.b_torque.setZero();
  for (std::size_t i = 0; i < rules_.size(); ++i)
    out.b_torque.noalias() += memberships[i] * rules_[i].b_torque;
  out.pole = rules_.front().pole;
}

ActuatorLagState::ActuatorLagState(Real time_constant_s, Real sample_time_s) noexcept
    : pole_(std::exp(-sample_time_s / time_constant_s)),
      beta_(-time_constant_s / sample_time_s * std::expm1(-sample_time_s / time_constant_s)) {}

}  // namespace afmpc
