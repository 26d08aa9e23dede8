#include "afmpc/mpc/mpc_design.hpp"

#include <cmath>

#include "afmpc/model/error_policy.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/mpc/unconstrained_feedback.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/observer/observer_registry.hpp"

namespace afmpc {
namespace {

FuzzyModel make_model(const QuadrotorParams& nominal, Real ts, const MpcConfig& config) {
  return config.model == PredictionModel::hover ? FuzzyModel::hover(nominal, ts, config.fuzzy.discretisation)
                                                : FuzzyModel(nominal, ts, config.fuzzy);
}

/// The sample-count configuration of `config` at ts (resolve_timing) in absolute weights
/// (resolve_weights), validated.
MpcConfig validated(const MpcConfig& config, const QuadrotorParams& nominal, Real ts) {
  config.validate();
  nominal.validate();
  if (!std::isfinite(ts) || ts <= 0.0)
    AFMPC_RAISE(ParameterError("sample_time_s", "> 0 and finite", "got " + format_number(ts)));
  return resolve_weights(resolve_timing(config, ts), input_bounds(nominal));
}

/// The motor lag of the QP's model, on the model's own step, when the configuration has one.
std::optional<ActuatorLagModel> make_lag_model(const QuadrotorParams& nominal, const MpcConfig& config,
                                               const FuzzyModel& qp_model) {
  if (config.actuator_time_constant_s <= 0.0) return std::nullopt;
  return ActuatorLagModel(nominal, qp_model, config.actuator_time_constant_s);
}

/// The model on the prediction step Tp = m ts, when it differs from the sample-rate model.
std::optional<FuzzyModel> make_prediction_model(const QuadrotorParams& nominal, Real ts,
                                                const MpcConfig& config) {
  if (config.prediction_step_samples == 1) return std::nullopt;
  return make_model(nominal, ts * config.prediction_step_samples, config);
}

/// The policy `config.horizon` names, on the controller's time base.
std::unique_ptr<HorizonPolicy> named_policy(const MpcConfig& config, double ts) {
  AFMPC_TRY { return make_horizon_policy(config.horizon, HorizonTiming{ts, config.prediction_step_samples}); }
  AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("horizon")); }
}

/// K_d from the steady-state condition of paper §2 with the unconstrained MPC law of the hover
/// model (on the prediction step Tp) at Np as the stabilising feedback; G_z = B_z (matched), so
/// this is -I (docs/paper-notes.md).
Eigen::Matrix3<Real> design_compensation_gain(const QuadrotorParams& nominal, double ts,
                                              const MpcConfig& config, const HorizonPolicy& policy) {
  const Real tp = ts * config.prediction_step_samples;  // in double, then rounded
  const FuzzyModel hover = FuzzyModel::hover(nominal, tp, config.fuzzy.discretisation);
  const DiscreteAffineModel& hover_model = hover.local_model(0);
  Condenser condenser(CondenserConfig::from(config, policy.capacity()));
  const FeedbackGain feedback = unconstrained_feedback(condenser, hover_model, policy.current());
  return compensation_gain(hover_model, hover_model.b, feedback);
}

/// The law `config.observer` names at ts (null without an observer), else a program's own.
std::unique_ptr<ObserverLaw> chosen_observer(const MpcConfig& config, double ts,
                                             std::unique_ptr<ObserverLaw> own) {
  if (own || !config.observer) return own;
  AFMPC_TRY { return make_observer_law(*config.observer, ts); }
  AFMPC_CATCH(const ParameterError& e) { AFMPC_RAISE_CAUGHT(e.nested_in("observer")); }
}

}  // namespace

std::unique_ptr<HorizonPolicy> checked_horizon_policy(std::unique_ptr<HorizonPolicy> policy) {
  if (!policy) AFMPC_RAISE(ParameterError("horizon", "a policy", "got none"));
  policy->reset();
  require_policy_bounds(*policy, "horizon", "got ");
  return policy;
}

DesignedMpc design_mpc(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                       std::unique_ptr<HorizonPolicy> policy, std::unique_ptr<ObserverLaw> observer) {
  const auto ts = static_cast<Real>(sample_time_s);
  MpcConfig resolved = validated(config, nominal, ts);
  FuzzyModel model = make_model(nominal, ts, resolved);
  std::optional<FuzzyModel> prediction_model = make_prediction_model(nominal, ts, resolved);
  policy = policy ? checked_horizon_policy(std::move(policy)) : named_policy(resolved, sample_time_s);
  const Eigen::Matrix3<Real> gain = design_compensation_gain(nominal, sample_time_s, resolved, *policy);
  std::optional<ActuatorLagModel> lag =
      make_lag_model(nominal, resolved, prediction_model ? *prediction_model : model);
  observer = chosen_observer(resolved, sample_time_s, std::move(observer));
  return DesignedMpc{.design = MpcDesign{.config = std::move(resolved),
                                         .sample_time_s = ts,
                                         .bounds = input_bounds(nominal),
                                         .model = std::move(model),
                                         .prediction_model = std::move(prediction_model),
                                         .lag_model = std::move(lag),
                                         .compensation_gain = gain},
                     .policy = std::move(policy),
                     .observer = std::move(observer)};
}

}  // namespace afmpc
