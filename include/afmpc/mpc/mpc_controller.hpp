#pragma once
/// The MPC family of paper §3 as one controller composed of small parts (docs/architecture.md):
/// model source (hover or T-S fuzzy) + horizon policy + condenser + QP solver + optional observer.
#include <memory>
#include <optional>
#include <string>

#include "afmpc/control/controller.hpp"
#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/mpc/latency_predictor.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/mpc/mpc_design.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/observer/observer_law.hpp"
#include "afmpc/qp/solver.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc {

/// Receives every QP the controller solves, in order (for `afmpc run --dump-qp`).
class QpSink {
 public:
  virtual ~QpSink() = default;
  virtual void on_qp(const qp::Problem& problem) noexcept = 0;
};

/// MPC = hover model + fixed Np; fuzzy MPC = T-S model + fixed Np; AFMPC = T-S + adaptive Np;
/// DO-AFMPC = AFMPC + disturbance observer (paper §2, §3; docs/experiments.md "Timing and conventions").
///
/// step(y_k, r) does, in order:
///  1. blended model (A, B, R) at the measured premise (phi, theta) on the sample step ts; the
///     observer's d̂_k from y_k and that model (before the QP);
///  2. the present state x̂_k: y_k itself, or, with a measurement latency of L samples
///     (MpcConfig::measurement_latency_samples), y_k = x_{k-L} predicted forward through the torques
///     applied since (LatencyPredictor), and the model re-blended at x̂_k; frozen over the horizon.
///     With a prediction step Tp = m ts (MpcConfig::prediction_step_samples) the QP's model is
///     discretised at Tp, Np and Nc count steps of Tp, each decision move is held for one Tp (move
///     blocking; the first applies now and is re-solved at the next sample), and the observer
///     keeps the model at ts;
///  3. e(k) = ||y(x̂_k) - r(t_k)||; Np <- policy(e(k)) (the updated Np is used by this step's QP);
///     With a motor lag T_a (MpcConfig::actuator_time_constant_s) the QP's model carries the motor
///     torque tau as three more states (ActuatorLagModel, on Tp), started at the controller's own
///     tau_k (ActuatorLagState: the torques applied so far through the lag, at ts; in `paper` mode
///     less the present compensation K_d d̂, which the model takes to cancel d);
///  4. condensed QP (paper §3.1) from x̂_k: amplitude bounds on every move and rate limits
///     |U_0 - u_prev| <= l, |U_i - U_{i-1}| <= l, l = rate_limit_fraction * bound;
///       compensation `paper`:      limits on u_c, u_prev = previous u_c, then u = sat(u_c + K_d d̂);
///       compensation `integrated`: B d̂ in the prediction, limits on the total u, u_prev = previous u;
///  5. dense dual active-set solve, warm-started from the previous active set;
///  6. the observer and the latency history record the torque actually applied: the achieved
///     torque when the loop reports it through observe_applied() before the next step, else the
///     saturated command (recorded at the start of the next step; the same result as recording it
///     at once, since nothing reads them in between). With a latency the observer follows the
///     measurements' time: it records u_{k-L}. With a motor lag they record the mean of the
///     modelled motor torque over the sample (ActuatorLagState::mean_over_sample), and tau advances.
/// With L = 0 step 2 is the identity and the steps are those of the paper (§2, §3).
/// Faults (never thrown): a non-finite measurement or reference returns the last valid command
/// for fault_hold_s, then ramps it to zero within the rate limits; internal state is untouched,
/// and the first valid step afterwards resets the controller (flag `recovered`). A QP that is not
/// solved to optimality gives the solver's last iterate (or u_prev) clamped into the bounds and
/// the rate limits of the first move (flag `qp_not_optimal`).
/// step() performs no heap allocation.
class MpcController final : public Controller {
 public:
  /// Throws ParameterError for invalid parameters or settings (fields of MpcConfig, "sample_time_s",
  /// and those of resolve_timing(), whose sample-count configuration config() then returns).
  MpcController(const QuadrotorParams& nominal, Real sample_time_s, const MpcConfig& config,
                std::string name = "mpc");
  /// The same with a program's own horizon policy instead of the one config.horizon names
  /// (config.horizon is then not used; docs/horizon-policies.md). The policy's Np are prediction
  /// steps of Tp = config.prediction_step_samples ts; its capacity() sizes the condensed QP, and
  /// its initial current() is the Np of the compensation design. Throws ParameterError as above,
  /// and ParameterError("horizon", ...) for a policy outside
  /// 1 <= minimum() <= current() <= capacity() <= kLargestHorizon. A null policy: the one
  /// config.horizon names (the constructor above).
  MpcController(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                std::unique_ptr<HorizonPolicy> policy, std::string name = "mpc");
  /// The same with a program's own observer law instead of the one config.observer names
  /// (docs/extending.md "Observer laws"): it is stepped as step() describes, at the sample time,
  /// with the compensation mode of config.observer (`paper` when config.observer is empty).
  /// A null observer: the law config.observer names (none when it is empty); a null policy: the
  /// rule config.horizon names.
  MpcController(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                std::unique_ptr<HorizonPolicy> policy, std::unique_ptr<ObserverLaw> observer,
                std::string name = "mpc");
  /// From a design made elsewhere (design_mpc(), e.g. on the host for a firmware: docs/embedded.md
  /// "Design data"), with `policy` (not null; checked as above) and the observer law (null: none;
  /// a firmware passes the paper's DisturbanceObserver of design.config.observer): the same
  /// controller as the constructors above with the design's settings. design.config is not
  /// validated again; this constructor links neither the model's discretisation, the feedback
  /// design nor the registries. Throws ParameterError("horizon", ...) for the policy.
  MpcController(MpcDesign design, std::unique_ptr<HorizonPolicy> policy,
                std::unique_ptr<ObserverLaw> observer, std::string name = "mpc");

  Command step(const State& x, const ReferencePreview& reference) noexcept override;
  void reset() noexcept override;
  /// The observer records `achieved_torque_nm` (e.g. after rotor allocation) instead of the
  /// command of the latest step; once per step, non-finite values ignored (docs of step()).
  void observe_applied(const Input& achieved_torque_nm) noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return name_; }
  /// 1 + Np_max m samples: the prediction reads r(t_k + j m ts), j = 1 .. Np.
  [[nodiscard]] int preview_length() const noexcept override {
    return 1 + horizon_->capacity() * config_.prediction_step_samples;
  }

  /// K_d of the compensation u = u_c + K_d d̂ (paper §2; -I for the matched disturbance).
  [[nodiscard]] const Eigen::Matrix3<Real>& compensation_gain() const noexcept { return compensation_gain_; }
  [[nodiscard]] const InputBounds& bounds() const noexcept { return bounds_; }
  [[nodiscard]] const Input& rate_limit() const noexcept { return rate_limit_; }
  [[nodiscard]] const FuzzyModel& model() const noexcept { return model_; }
  [[nodiscard]] const MpcConfig& config() const noexcept { return config_; }
  /// The horizon policy in use (its current() is the Np of the latest step).
  [[nodiscard]] const HorizonPolicy& horizon_policy() const noexcept { return *horizon_; }
  /// The observer law in use, or nullptr without one.
  [[nodiscard]] const ObserverLaw* observer_law() const noexcept { return observer_.get(); }
  /// Every solved QP goes to `sink` (nullptr: none). The sink must outlive the controller's use.
  void set_qp_sink(QpSink* sink) noexcept { qp_sink_ = sink; }

 private:
  Command fault_command(StepFlag flag) noexcept;
  Input fallback_first_move(const Input& lower, const Input& upper) const noexcept;
  /// d̂_k from the observer with the sample model blended_ (zero without an observer or estimate).
  Input estimate_disturbance(const State& x, StepDiagnostics& d) noexcept;
  /// The motor lag's terms of the QP's model at the premise of x̂_k (blended_lag_), or nullptr
  /// without a lag. `memberships`: those of the step's blend at x̂_k (the prediction model on Tp
  /// has the sample model's rules, so they are its memberships too).
  const ActuatorLagTerms* blend_lag(std::span<const Real> memberships) noexcept;
  MpcController(DesignedMpc designed, std::string name)
      : MpcController(std::move(designed.design), std::move(designed.policy), std::move(designed.observer),
                      std::move(name)) {}

  MpcConfig config_;
  std::string name_;
  Real sample_time_s_;
  InputBounds bounds_;
  Input rate_limit_;
  FuzzyModel model_;                            // on the sample step ts
  std::optional<FuzzyModel> prediction_model_;  // on Tp = m ts when m > 1
  std::unique_ptr<HorizonPolicy> horizon_;
  LatencyPredictor latency_;                   // L = 0: the identity
  std::optional<ActuatorLagModel> lag_model_;  // T_a > 0: the motor lag of the QP's model (on Tp)
  ActuatorLagState lag_state_;                 // tau_k, at ts
  Condenser condenser_;
  qp::Solver solver_;
  std::unique_ptr<ObserverLaw> observer_;  // null: no observer
  Compensation compensation_ = Compensation::paper;
  Eigen::Matrix3<Real> compensation_gain_ = -Eigen::Matrix3<Real>::Identity();
  QpSink* qp_sink_ = nullptr;

  // Per-run state.
  DiscreteAffineModel blended_;                    // at ts
  DiscreteAffineModel blended_prediction_;         // at Tp (m > 1)
  ActuatorLagTerms blended_lag_;                   // at Tp, with lag_model_
  Input previous_rate_reference_ = Input::Zero();  // u_prev of the rate limit (u_c or total by mode)
  Input last_command_ = Input::Zero();             // last total command returned
  bool applied_unrecorded_ = false;                // the observer has not yet recorded last_command_'s torque
  int last_problem_size_ = 0;
  int last_horizon_ = 0;
  bool faulted_ = false;
  Real fault_elapsed_s_ = 0.0;
};

}  // namespace afmpc
