#pragma once
/// Prediction-horizon policies (paper §3.2): the interface, the fixed horizon, the adaptive rule
/// kept within bounds, and the paper's literal unbounded rule limited only by an allocation cap.
/// A program adds its own rule by deriving from HorizonPolicy and, to name it in a scenario,
/// registering it (horizon_registry.hpp; examples/custom_horizon_policy.cpp).

#include "afmpc/scalar.hpp"

namespace afmpc {

/// What a policy that compares horizons by their predicted cost can ask of the controller during
/// update() (PredictedCostHorizon): the optimal cost of this step's MPC problem at a candidate Np.
class HorizonCostProbe {
 public:
  /// J*(Np) = min_U J(U) subject to the step's bounds and rate limits, J the cost of paper §3.1
  /// (include/afmpc/mpc/condenser.hpp: tracking error over Np prediction steps plus the input and
  /// move weights), for the measured state, reference and model of this step; +infinity when that
  /// QP is not solved to optimality. Np is clamped to the policy's [minimum(), capacity()].
  virtual Real optimal_cost(int prediction_horizon) noexcept = 0;

 protected:
  ~HorizonCostProbe() = default;
};

/// Chooses the prediction horizon Np of each step from the tracking error
/// e(k) = ||y_k - r(t_k)||_2 [rad] (paper §3.2). Timing (docs/experiments.md): update() is called first
/// in step k (once per sample ts) and the Np it returns, in prediction steps Tp = m ts, is the one
/// the QP of step k uses. update() runs in the controller's hot path: it must not allocate or throw.
class HorizonPolicy {
 public:
  virtual ~HorizonPolicy() = default;

  /// Applies the rule to e(k) and returns the new Np (in [1, capacity()]). A non-finite e(k)
  /// carries no information: Np is left unchanged (and cap_reached() becomes false).
  virtual int update(double tracking_error_rad) noexcept = 0;
  /// Whether the controller is to call the update() with a probe instead (default: no).
  [[nodiscard]] virtual bool compares_costs() const noexcept { return false; }
  /// update() for a policy that compares_costs(): `probe` evaluates candidate horizons of this step
  /// (each evaluation condenses and solves one QP). The default ignores the probe.
  virtual int update(double tracking_error_rad, HorizonCostProbe& /*probe*/) noexcept {
    return update(tracking_error_rad);
  }
  /// Back to the initial Np.
  virtual void reset() noexcept = 0;
  /// The Np of the last update() (the initial Np before any).
  [[nodiscard]] virtual int current() const noexcept = 0;
  /// The largest Np this policy can return (size workspace for it).
  [[nodiscard]] virtual int capacity() const noexcept = 0;
  /// The smallest Np this policy can return: every Np in [minimum(), capacity()] may occur, and
  /// `afmpc certify` covers that set (1 unless the policy knows better).
  [[nodiscard]] virtual int minimum() const noexcept { return 1; }
  /// True when the last update() wanted a larger Np than capacity() and was clipped to it
  /// (only the unbounded rule can; a configured maximum is a bound, not a cap).
  [[nodiscard]] virtual bool cap_reached() const noexcept { return false; }
};

/// Np = initial for ever.
class FixedHorizon final : public HorizonPolicy {
 public:
  explicit FixedHorizon(int horizon);  ///< throws ParameterError("initial", ">= 1") when < 1
  int update(double) noexcept override { return horizon_; }
  void reset() noexcept override {}
  [[nodiscard]] int current() const noexcept override { return horizon_; }
  [[nodiscard]] int capacity() const noexcept override { return horizon_; }
  [[nodiscard]] int minimum() const noexcept override { return horizon_; }

 private:
  int horizon_;
};

/// The paper's rule with Np kept in [minimum, maximum]:
///   e(k) >  threshold: Np <- max(Np - alpha, minimum)   (react faster)
///   e(k) <= threshold: Np <- min(Np + alpha, maximum)   (predict further)
/// With report_cap, `maximum` is an allocation cap rather than a configured bound and hitting it
/// is reported by cap_reached() (the literal, unbounded variant: minimum 1, maximum = cap).
class AdaptiveHorizon final : public HorizonPolicy {
 public:
  /// Throws ParameterError (fields of HorizonConfig) unless 1 <= minimum <= initial <= maximum,
  /// alpha >= 1, threshold > 0 and finite.
  AdaptiveHorizon(int initial, int minimum, int maximum, double threshold_rad, int alpha, bool report_cap);
  int update(double tracking_error_rad) noexcept override;
  void reset() noexcept override;
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return maximum_; }
  [[nodiscard]] int minimum() const noexcept override { return minimum_; }
  [[nodiscard]] bool cap_reached() const noexcept override { return cap_reached_; }

 private:
  int initial_, minimum_, maximum_, alpha_;
  double threshold_rad_;
  bool report_cap_;
  int current_;
  bool cap_reached_ = false;
};

/// Largest Np of any rule (storage is O(Np); beyond this a configuration is a typo).
inline constexpr int kLargestHorizon = 10000;

}  // namespace afmpc
