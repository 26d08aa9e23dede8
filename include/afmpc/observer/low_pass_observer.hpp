#pragma once
/// The observer law `low_pass`: the paper's observer followed by a first-order low-pass on d̂.
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/observer/observer_law.hpp"

namespace afmpc {

/// d̂_f,k = d̂_f,k-1 + beta (d̂_k - d̂_f,k-1),  beta = 1 - exp(-ts / tau_f),  d̂_f,0 = d̂_0 = 0,
/// where d̂_k is the paper's estimate (DisturbanceObserver with the same settings) and tau_f
/// [s] the filter's time constant. The filter restarts whenever the paper observer does (first
/// step, reset(), a skipped record_applied_input()).
/// Why: the paper's d̂ passes (I - Lambda) of every sample's measurement noise into the command
/// u = u_c + K_d d̂; at flight rates the gyro noise dominates it (docs/flight-rates.md "Observer
/// noise"). For white noise n in d̂ the filter's output variance is (1 - a) / (1 + a) of the
/// input's, a = exp(-ts / tau_f), and a constant d̂ passes unchanged (DC gain 1), at the cost of
/// one more lag tau_f in following a changing disturbance.
class LowPassObserver final : public ObserverLaw {
 public:
  /// Throws ParameterError as DisturbanceObserver, and "filter_time_constant_s" unless > 0 and
  /// finite, or "sample_time_s" unless > 0 and finite.
  LowPassObserver(const ObserverConfig& config, double filter_time_constant_s, double sample_time_s);

  std::optional<Input> estimate(const State& x, const DiscreteAffineModel& model) noexcept override;
  bool record_applied_input(const Input& u_applied) noexcept override;
  void reset() noexcept override;
  [[nodiscard]] std::optional<Input> current() const noexcept override;
  /// beta = 1 - exp(-ts / tau_f).
  [[nodiscard]] Real filter_gain() const noexcept { return beta_; }
  /// The unfiltered paper observer inside.
  [[nodiscard]] const DisturbanceObserver& paper() const noexcept { return paper_; }

 private:
  DisturbanceObserver paper_;
  Real beta_;
  Input filtered_ = Input::Zero();
  bool initialised_ = false;
  bool pending_ = false;          // estimate() done, waiting for record_applied_input()
  bool have_transition_ = false;  // the paper observer will continue (not restart) at the next estimate()
};

}  // namespace afmpc
