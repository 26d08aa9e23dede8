#include "afmpc/mpc/mpc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afmpc {
namespace {

/// The condenser of `config`, sized for the policy's range of Np.
CondenserConfig condenser_config(const MpcConfig& config, const HorizonPolicy& policy) {
  return CondenserConfig::from(config, policy.capacity(), policy.minimum());
}

SolveStatus to_solve_status(qp::Status status) {
  switch (status) {
    case qp::Status::optimal:
      return SolveStatus::optimal;
    case qp::Status::iteration_limit:
      return SolveStatus::iteration_limit;
    case qp::Status::primal_infeasible:
      return SolveStatus::infeasible;
    case qp::Status::not_positive_definite:
    case qp::Status::invalid_problem:
      return SolveStatus::not_positive_definite;
  }
  return SolveStatus::not_positive_definite;
}

/// Whether the samples the step reads are finite: r(t_k) and every stride-th sample up to `needed`
/// (the prediction reads r(t_k + j m ts), j = 1 .. Np; O(Np), not O(Np m)).
bool finite_preview(const ReferencePreview& reference, int needed, int stride) {
  if (reference.empty()) return false;
  const std::size_t n = std::min<std::size_t>(reference.size(), static_cast<std::size_t>(needed));
  for (std::size_t j = 0; j < n; j += static_cast<std::size_t>(stride)) {
    if (!reference.at(j).allFinite()) return false;
  }
  return true;
}

/// The cost probe of one step (HorizonCostProbe): condenses and solves, cold, the step's QP at a
/// candidate Np with the controller's condenser and solver; the step's own QP is condensed and
/// solved after the choice.
class StepCostProbe final : public HorizonCostProbe {
 public:
  StepCostProbe(Condenser& condenser, qp::Solver& solver, const DiscreteAffineModel& model,
                const ActuatorLagTerms* lag, const StepInputs& inputs, const ReferencePreview& reference)
      : condenser_(condenser),
        solver_(solver),
        model_(model),
        lag_(lag),
        inputs_(inputs),
        reference_(reference) {}

  Real optimal_cost(int prediction_horizon) noexcept override {
    condenser_.prepare(model_, prediction_horizon, lag_);
    const qp::Problem& problem = condenser_.update(inputs_, reference_);
    if (solver_.solve(problem, qp::Start::cold, qp::Hessian::changed) != qp::Status::optimal)
      return std::numeric_limits<Real>::infinity();
    return condenser_.cost(solver_.result().x.head(problem.num_variables()));
  }

 private:
  Condenser& condenser_;
  qp::Solver& solver_;
  const DiscreteAffineModel& model_;
  const ActuatorLagTerms* lag_;
  const StepInputs& inputs_;
  const ReferencePreview& reference_;
};

}  // namespace

MpcController::MpcController(const QuadrotorParams& nominal, Real sample_time_s, const MpcConfig& config,
                             std::string name)
    : MpcController(nominal, sample_time_s, config, nullptr, std::move(name)) {}

MpcController::MpcController(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                             std::unique_ptr<HorizonPolicy> policy, std::string name)
    : MpcController(nominal, sample_time_s, config, std::move(policy), nullptr, std::move(name)) {}

MpcController::MpcController(const QuadrotorParams& nominal, double sample_time_s, const MpcConfig& config,
                             std::unique_ptr<HorizonPolicy> policy, std::unique_ptr<ObserverLaw> observer,
                             std::string name)
    : MpcController(design_mpc(nominal, sample_time_s, config, std::move(policy), std::move(observer)),
                    std::move(name)) {}

MpcController::MpcController(MpcDesign design, std::unique_ptr<HorizonPolicy> policy,
                             std::unique_ptr<ObserverLaw> observer, std::string name)
    : config_(std::move(design.config)),
      name_(std::move(name)),
      sample_time_s_(design.sample_time_s),
      bounds_(design.bounds),
      rate_limit_(config_.rate_limit_fraction * bounds_.upper),
      model_(std::move(design.model)),
      prediction_model_(std::move(design.prediction_model)),
      horizon_(checked_horizon_policy(std::move(policy))),
      latency_(config_.measurement_latency_samples),
      condenser_(condenser_config(config_, *horizon_)),
      solver_(kInputDim * config_.control_horizon, kInputDim * config_.control_horizon,
              qp::Settings{.max_iterations = config_.max_qp_iterations}),
      observer_(std::move(observer)),
      compensation_gain_(design.compensation_gain) {
  if (config_.observer) compensation_ = config_.observer->compensation;
  if (design.lag_model) {
    lag_model_.emplace(std::move(*design.lag_model));
    lag_state_ = ActuatorLagState(config_.actuator_time_constant_s, sample_time_s_);
  }
  reset();
}

void MpcController::reset() noexcept {
  horizon_->reset();
  if (observer_) observer_->reset();
  latency_.reset();
  lag_state_.reset();
  solver_.reset_warm_start();
  previous_rate_reference_.setZero();
  last_command_.setZero();
  applied_unrecorded_ = false;
  last_problem_size_ = 0;
  last_horizon_ = 0;
  faulted_ = false;
  fault_elapsed_s_ = 0.0;
}

Command MpcController::fault_command(StepFlag flag) noexcept {
  // Hold the last valid command for fault_hold_s, then ramp it to zero within the rate limits.
  if (faulted_) fault_elapsed_s_ += sample_time_s_;
  faulted_ = true;
  if (fault_elapsed_s_ >= config_.fault_hold_s) {
    for (int i = 0; i < kInputDim; ++i) {
      last_command_(i) =
          std::clamp(0.0, last_command_(i) - rate_limit_(i), last_command_(i) + rate_limit_(i));
    }
  }
  Command command;
  command.torque = bounds_.saturate(last_command_);
  command.diagnostics.flags = flag;
  return command;
}

Input MpcController::fallback_first_move(const Input& lower, const Input& upper) const noexcept {
  const qp::Result& r = solver_.result();
  Input candidate = previous_rate_reference_;
  if (r.x.size() >= kInputDim && r.x.head<kInputDim>().allFinite()) candidate = r.x.head<kInputDim>();
  Input out;
  for (int i = 0; i < kInputDim; ++i) {
    const Real lo = std::max(lower(i), previous_rate_reference_(i) - rate_limit_(i));
    const Real hi = std::min(upper(i), previous_rate_reference_(i) + rate_limit_(i));
    out(i) = lo <= hi ? std::clamp(candidate(i), lo, hi) : std::clamp(candidate(i), lower(i), upper(i));
  }
  return out;
}

void MpcController::observe_applied(const Input& achieved_torque_nm) noexcept {
  if (!applied_unrecorded_ || !achieved_torque_nm.allFinite()) return;
  // With a motor lag, the models without it are told the mean motor torque over the sample.
  Input applied = achieved_torque_nm;
  if (lag_model_) {
    applied = lag_state_.mean_over_sample(achieved_torque_nm);
    lag_state_.advance(achieved_torque_nm);
  }
  // With a latency of L samples the observer follows the measurements' time: its transition
  // x_{k-L} -> x_{k+1-L} was driven by u_{k-L} (LatencyPredictor::record_applied).
  const Input& at_measurement = latency_.record_applied(applied);
  if (observer_) observer_->record_applied_input(at_measurement);
  applied_unrecorded_ = false;
}

Input MpcController::estimate_disturbance(const State& x, StepDiagnostics& d) noexcept {
  if (!observer_) return Input::Zero();
  const std::optional<Input> estimate = observer_->estimate(x, blended_);
  if (!estimate) return Input::Zero();
  d.disturbance_estimate_valid = true;
  d.disturbance_estimate = *estimate;
  return *estimate;
}

// The step's memberships hold every rule (StepDiagnostics::memberships), as the lag's blend needs.
static_assert(kMaxRules >= kMaxFuzzyRules);

const ActuatorLagTerms* MpcController::blend_lag(std::span<const Real> memberships) noexcept {
  if (!lag_model_) return nullptr;
  lag_model_->blend(memberships, blended_lag_);
  return &blended_lag_;
}

Command MpcController::step(const State& x, const ReferencePreview& reference) noexcept {
  // Every path returns `command`, so it is built in the caller's frame (no copy of its diagnostics
  // on this frame, which is on the deepest path of the step: the QP solve is below it).
  Command command;
  observe_applied(last_command_);  // no feedback arrived for the previous step: its own command
  if (!x.allFinite() || !finite_preview(reference, preview_length(), config_.prediction_step_samples)) {
    command = fault_command(StepFlag::non_finite_measurement);
    return command;
  }
  StepFlag flags = StepFlag::none;
  if (faulted_) {  // measurements are valid again: start afresh rather than from poisoned state
    reset();
    flags |= StepFlag::recovered;
  }
  StepDiagnostics& d = command.diagnostics;

  // 1. Blended model at the measured premise (phi, theta) on the sample step, and the disturbance
  // estimate d̂_k from the measurement and that model (before the QP).
  const std::span<Real> memberships(d.memberships.data(),
                                    static_cast<std::size_t>(std::min(model_.rule_count(), kMaxRules)));
  if (!model_.blend(x, blended_, memberships)) {
    command = fault_command(StepFlag::non_finite_measurement);
    return command;
  }
  d.rule_count = static_cast<int>(memberships.size());
  const Input d_hat = estimate_disturbance(x, d);

  // 2. The present state: the measurement predicted through the latency (x itself when L = 0),
  // and the models at it: on the sample step, and on the prediction step Tp for the QP (the same
  // model when Tp = ts).
  const bool late = latency_.latency_samples() > 0;
  const State present = late ? latency_.predict(x, blended_, d_hat) : x;
  if ((late && !(present.allFinite() && model_.blend(present, blended_, memberships))) ||
      (prediction_model_ && !prediction_model_->blend(present, blended_prediction_))) {
    command = fault_command(StepFlag::non_finite_measurement);
    return command;
  }
  const DiscreteAffineModel& predict_model = prediction_model_ ? blended_prediction_ : blended_;

  // 3. What the QP depends on besides Np.
  const bool integrated = observer_ && compensation_ == Compensation::integrated;
  StepInputs inputs;
  inputs.state = present;
  inputs.previous_input = previous_rate_reference_;
  inputs.lower = bounds_.lower();
  inputs.upper = bounds_.upper;
  inputs.rate_limit = rate_limit_;
  inputs.step_samples = config_.prediction_step_samples;
  if (integrated) inputs.offset = predict_model.b * d_hat;  // G_z d̂ with G_z = B_z, over Tp
  const ActuatorLagTerms* lag = blend_lag(memberships);
  if (lag != nullptr) {
    inputs.actuator_torque = observer_ && !integrated
                                 ? Input(lag_state_.torque() - compensation_gain_ * d_hat)
                                 : lag_state_.torque();
  }

  // 4. Horizon from the tracking error of the present state (a policy that compares horizons
  // solves this step's QP at its candidates first).
  d.tracking_error = (output_of(present) - reference.current()).norm();
  const bool probes = horizon_->compares_costs();
  int np = 0;
  if (probes) {
    StepCostProbe probe(condenser_, solver_, predict_model, lag, inputs, reference);
    np = horizon_->update(d.tracking_error, probe);
  } else {
    np = horizon_->update(d.tracking_error);
  }
  if (horizon_->cap_reached()) flags |= StepFlag::horizon_cap_reached;

  // 5. Condensed QP.
  condenser_.prepare(predict_model, np, lag);
  const qp::Problem& problem = condenser_.update(inputs, reference);
  if (qp_sink_ != nullptr) qp_sink_->on_qp(problem);

  // 6. Solve, warm-started while the size is unchanged; H is unchanged for the hover model at the
  // same Np (not after probes, whose QPs the solver factorised last).
  const int size = problem.num_variables();
  const qp::Start start = size == last_problem_size_ ? qp::Start::warm : qp::Start::cold;
  const qp::Hessian hessian =
      (config_.model == PredictionModel::hover && np == last_horizon_ && start == qp::Start::warm && !probes)
          ? qp::Hessian::unchanged
          : qp::Hessian::changed;
  const qp::Status status = solver_.solve(problem, start, hessian);
  last_problem_size_ = size;
  last_horizon_ = np;
  const qp::Result& result = solver_.result();
  d.solve_status = to_solve_status(status);
  d.qp_iterations = result.iterations;
  d.horizon = np;
  d.control_horizon = condenser_.control_horizon();

  Input first_move;
  if (status == qp::Status::optimal) {
    first_move = result.x.head<kInputDim>();
  } else {
    first_move = fallback_first_move(inputs.lower, inputs.upper);
    flags |= StepFlag::qp_not_optimal;
  }
  d.optimiser_command = first_move;

  // Total command: add-after compensation or the QP's total command.
  const Input total =
      (observer_ && !integrated) ? Input(first_move + compensation_gain_ * d_hat) : first_move;
  command.torque = bounds_.saturate(total);
  if (!bounds_.contains(total)) flags |= StepFlag::command_saturated;

  // 7. The observer and the latency history record the torque actually applied (observe_applied or
  // the next step).
  applied_unrecorded_ = observer_ != nullptr || late || lag_model_.has_value();
  previous_rate_reference_ = integrated || !observer_ ? command.torque : first_move;
  last_command_ = command.torque;
  d.flags = flags;
  return command;
}

}  // namespace afmpc
