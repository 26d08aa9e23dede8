#pragma once
/// The design-time part of an MPC controller (docs/embedded.md "Design data"): what
/// MpcController's construction computes from the plant and the settings before the first step.
/// A firmware builds its controller from a design computed on the host (MpcController(MpcDesign,
/// ...)), so that the discretisation, the feedback design and the registries are not linked.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/mpc/horizon_policy.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/observer/observer_law.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// The design of an MPC controller at one sample time.
struct MpcDesign {
  MpcConfig
      config;  ///< validated, in sample counts (resolve_timing()) and absolute weights (resolve_weights())
  Real sample_time_s = 0.0;                    ///< ts [s]
  InputBounds bounds;                          ///< |u_i| <= bounds.upper_i (paper §1)
  FuzzyModel model;                            ///< the prediction model on ts (T-S, or the hover model)
  std::optional<FuzzyModel> prediction_model;  ///< on Tp = m ts when m = config.prediction_step_samples > 1
  /// The motor lag of the QP's model (on Tp) when config.actuator_time_constant_s > 0.
  std::optional<ActuatorLagModel> lag_model;
  /// K_d of u = u_c + K_d d̂: compensation_gain() with the hover model's unconstrained MPC law at
  /// the policy's initial Np (paper §2; -I for the matched disturbance).
  Eigen::Matrix3<Real> compensation_gain = -Eigen::Matrix3<Real>::Identity();
};

/// A design, the horizon policy it was made for and its observer law.
struct DesignedMpc {
  MpcDesign design;
  std::unique_ptr<HorizonPolicy> policy;  ///< not null
  std::unique_ptr<ObserverLaw> observer;  ///< null: no observer
};

/// What MpcController(nominal, ts, config, policy, observer) computes at construction, in its
/// order: config validated and resolved at ts (ParameterError as that constructor), the policy
/// (null: the one config.horizon names; a program's own is checked as there), the models, K_d and
/// the observer law (null: the one config.observer names, none without config.observer).
/// Design-time (allocates).
DesignedMpc design_mpc(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                       std::unique_ptr<HorizonPolicy> policy = nullptr,
                       std::unique_ptr<ObserverLaw> observer = nullptr);

/// A program's own policy, reset and checked as make_horizon_policy() checks a registered rule's:
/// ParameterError("horizon", ...) for a null policy or one outside
/// 1 <= minimum() <= current() <= capacity() <= kLargestHorizon.
std::unique_ptr<HorizonPolicy> checked_horizon_policy(std::unique_ptr<HorizonPolicy> policy);

}  // namespace afmpc
