#include "afmpc/observer/disturbance_observer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {
namespace {

bool finite_model(const DiscreteAffineModel& m) noexcept {
  return m.a.allFinite() && m.b.allFinite() && m.r.allFinite();
}

}  // namespace

bool observer_gain(const Input& lambda, const InputMatrix& g, ObserverGain& k) noexcept {
  const Eigen::Matrix3<Real> gtg = g.transpose() * g;
  const Eigen::LLT<Eigen::Matrix3<Real>> llt(gtg);
  // Reject a (numerically) rank-deficient G: the smallest pivot relative to the largest diagonal.
  const Real scale = gtg.diagonal().maxCoeff();
  if (!g.allFinite() || llt.info() != Eigen::Success || !(scale > 0.0) ||
      llt.matrixLLT().diagonal().minCoeff() <= AFMPC_SCALAR_TOLERANCE(1e-8, 3e-4) * std::sqrt(scale)) {
    k.setConstant(NAN);
    return false;
  }
  const ObserverGain pinv = llt.solve(g.transpose());  // (G'G)^{-1} G'
  k = (Input::Ones() - lambda).asDiagonal() * pinv;
  return true;
}

DisturbanceObserver::DisturbanceObserver(const ObserverConfig& config) : config_(config) {
  config_.validate();
}

void DisturbanceObserver::reset() noexcept {
  initialised_ = false;
  pending_ = false;
  have_transition_ = false;
  d_hat_.setZero();
  z_.setZero();
  k_.setConstant(NAN);
}

void DisturbanceObserver::initialise(const State& x) noexcept {
  z_ = k_ * x;  // z_0 = K_0 x_0, so d̂_0 = K_0 x_0 - z_0 = 0
  d_hat_.setZero();
  initialised_ = true;
  have_transition_ = false;
}

std::optional<Input> DisturbanceObserver::estimate(const State& x,
                                                   const DiscreteAffineModel& model) noexcept {
  if (!x.allFinite() || !finite_model(model)) return std::nullopt;
  ObserverGain k;
  if (!observer_gain(config_.lambda, model.b, k)) return std::nullopt;  // G_z = B_z
  const ObserverGain k_previous = k_;
  k_ = k;
  if (!initialised_ || pending_ || !have_transition_) {
    initialise(x);
  } else if (config_.form == ObserverForm::literal) {
    d_hat_ = k_ * x - z_;
  } else {
    // d̂_k = Lambda d̂_{k-1} + (I - Lambda) G_{k-1}^+ (x_k - A_{k-1} x_{k-1} - B_{k-1} u_{k-1} - R_{k-1}).
    const State innovation = x - model_.a * x_ - model_.b * u_ - model_.r;
    d_hat_ = config_.lambda.asDiagonal() * d_hat_ + k_previous * innovation;
  }
  x_ = x;
  model_ = model;
  pending_ = true;
  return d_hat_;
}

bool DisturbanceObserver::record_applied_input(const Input& u_applied) noexcept {
  if (!pending_ || !u_applied.allFinite()) return false;
  if (config_.form == ObserverForm::literal) {
    // z_{k+1} = z_k + K_k ((A_k - I) x_k + B_k u_k + R_k + G_k d̂_k), G_k = B_k.
    const State drift = model_.a * x_ - x_ + model_.b * (u_applied + d_hat_) + model_.r;
    z_ += k_ * drift;
  }
  u_ = u_applied;
  pending_ = false;
  have_transition_ = true;
  return true;
}

Eigen::Matrix3<Real> compensation_gain(const DiscreteAffineModel& model, const InputMatrix& g,
                                       const Eigen::Matrix<Real, kInputDim, kStateDim>& feedback) {
  const StateMatrix loop = StateMatrix::Identity() - model.a - model.b * feedback;
  const Eigen::FullPivLU<StateMatrix> lu_loop(loop);
  if (!(lu_loop.rcond() > AFMPC_SCALAR_TOLERANCE(1e-12, 5e-6))) {
    AFMPC_RAISE(std::invalid_argument(
        "compensation_gain: I - A - B F is singular (no steady state for this feedback)"));
  }
  const OutputMatrix c_phi = output_matrix() * lu_loop.inverse();
  const Eigen::Matrix3<Real> c_phi_b = c_phi * model.b;
  const Eigen::FullPivLU<Eigen::Matrix3<Real>> lu_gain(c_phi_b);
  if (!(lu_gain.rcond() > AFMPC_SCALAR_TOLERANCE(1e-12, 5e-6))) {
    AFMPC_RAISE(
        std::invalid_argument("compensation_gain: C (I - A - B F)^-1 B is singular (outputs not controllable "
                              "in steady state)"));
  }
  return -lu_gain.solve(Eigen::Matrix3<Real>(c_phi * g));
}

}  // namespace afmpc
