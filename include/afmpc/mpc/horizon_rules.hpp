#pragma once
/// Horizon rules beyond the paper's (docs/horizon-policies.md), registered as built-ins. Each is a
/// small value class (noexcept, allocation-free update()) and a definition naming its settings.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "afmpc/mpc/horizon_registry.hpp"

namespace afmpc {

/// `hysteresis`: the paper's rule (§3.2) with a dead band between two thresholds,
///   e(k) >  shrink_above: Np <- max(Np - alpha, Np_min)
///   e(k) <  grow_below:   Np <- min(Np + alpha, Np_max)
///   otherwise:            Np unchanged,                    grow_below <= shrink_above.
/// Why: the paper's single threshold turns Np back on every crossing, so an error that hovers
/// about it (steady tracking of a moving reference) makes Np oscillate by alpha every sample,
/// changing the QP's size and cold-starting the solver each time. With a band no error inside it
/// moves Np, so Np reverses only when the error leaves the band on the other side.
class HysteresisHorizon final : public HorizonPolicy {
 public:
  /// Throws ParameterError ("minimum", "maximum", "initial", "alpha", "grow_below_rad",
  /// "shrink_above_rad") unless 1 <= minimum <= initial <= maximum <= kLargestHorizon, alpha >= 1
  /// and 0 < grow_below <= shrink_above, both finite.
  HysteresisHorizon(int initial, int minimum, int maximum, int alpha, double grow_below_rad,
                    double shrink_above_rad);
  int update(double tracking_error_rad) noexcept override;
  void reset() noexcept override { current_ = initial_; }
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return maximum_; }
  [[nodiscard]] int minimum() const noexcept override { return minimum_; }

 private:
  int initial_, minimum_, maximum_, alpha_;
  double grow_below_rad_, shrink_above_rad_;
  int current_;
};

/// `scheduled`: Np scheduled from the error and its rate, with a rate limit on Np:
///   s(k)   = min(1, (e(k) + tau max(0, de(k))) / e_full),  de(k) = (e(k) - e(k-1)) / ts,
///   Np*(k) = round(calm + (transient - calm) s(k)),
///   Np(k)  = Np(k-1) + clamp(Np*(k) - Np(k-1), -max_step, max_step),  within [Np_min, Np_max],
/// with calm = calm_horizon (Np at zero error), transient = transient_horizon (Np at an error of
/// e_full = full_error_rad or more), tau = rate_weight_s [s] and max_step = max_step (Np per
/// sample). Why: the target Np is a function of the error, not of its history, so a constant
/// error gives a constant Np (no walk, no limit cycle); a growing error (de > 0) moves Np towards
/// the transient horizon before the error is large (tau is the look-ahead); the rate limit keeps
/// Np from jumping, so the QP's size changes by at most max_step per sample. The direction is a
/// setting: calm > transient is the paper's reading (short horizons in transients), calm <
/// transient the opposite. The first update has no rate (de = 0).
class ScheduledHorizon final : public HorizonPolicy {
 public:
  struct Settings {
    int initial = 10, minimum = 3, maximum = 20;
    int calm_horizon = 20, transient_horizon = 3;
    double full_error_rad = 0.1;
    double rate_weight_s = 0.0;
    int max_step = 1;
    double sample_time_s = 0.2;  ///< ts, for de(k)
  };
  /// Throws ParameterError naming the field unless the bounds hold as for HysteresisHorizon,
  /// calm and transient lie in [minimum, maximum], full_error_rad > 0, rate_weight_s >= 0,
  /// max_step >= 1 and sample_time_s > 0, all finite.
  explicit ScheduledHorizon(const Settings& settings);
  int update(double tracking_error_rad) noexcept override;
  void reset() noexcept override;
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return s_.maximum; }
  [[nodiscard]] int minimum() const noexcept override { return s_.minimum; }

 private:
  Settings s_;
  int current_;
  double previous_error_rad_ = 0.0;
  bool have_previous_ = false;
};

/// Np chosen among a few candidates by the predicted cost of this step plus a compute penalty:
///   Np(k) = argmin_{c in C} J*_k(c) / c + lambda c,   C = {round(Np_min + i (Np_max - Np_min) / (K - 1))},
/// i = 0 .. K-1, with J*_k(c) the optimal cost of step k's constrained QP at Np = c
/// (HorizonCostProbe), K = candidate_count and lambda = compute_penalty [cost per prediction step
/// of Np]; ties go to the shorter horizon, and Np holds when no candidate's QP is solved or e(k) is
/// not finite. Why J*/c: J*(c) is a sum of c stage costs and cannot fall when c grows (a longer sum
/// of non-negative terms over the same decision), so the raw sum would always choose the shortest
/// candidate; J*/c is the mean predicted stage cost, which a longer horizon lowers when it sees the
/// error decay (a transient) and raises when the held input cannot follow the reference (a sine).
/// lambda c charges each candidate for the condensing its QP needs. Each step condenses and solves
/// K QPs before the step's own, so a step costs about K + 1 times a fixed horizon's.
class PredictedCostHorizon final : public HorizonPolicy {
 public:
  static constexpr int kMaxCandidates = 16;
  /// Throws ParameterError naming the field unless the bounds hold as for HysteresisHorizon,
  /// 2 <= candidate_count <= 16 and compute_penalty >= 0, finite.
  PredictedCostHorizon(int initial, int minimum, int maximum, int candidate_count, double compute_penalty);
  int update(double tracking_error_rad) noexcept override;  ///< no probe: Np holds
  [[nodiscard]] bool compares_costs() const noexcept override { return true; }
  int update(double tracking_error_rad, HorizonCostProbe& probe) noexcept override;
  void reset() noexcept override { current_ = initial_; }
  [[nodiscard]] int current() const noexcept override { return current_; }
  [[nodiscard]] int capacity() const noexcept override { return maximum_; }
  [[nodiscard]] int minimum() const noexcept override { return minimum_; }
  /// The candidates C, shortest first, each once.
  [[nodiscard]] std::span<const int> candidates() const noexcept {
    return {candidates_.data(), static_cast<std::size_t>(count_)};
  }

 private:
  int initial_, minimum_, maximum_;
  double compute_penalty_;
  std::array<int, kMaxCandidates> candidates_{};
  int count_ = 0;
  int current_;
};

/// The definitions of the improved built-in rules (hysteresis, scheduled, predicted_cost), in registration
/// order.
std::vector<HorizonRuleDefinition> improved_horizon_rules();

}  // namespace afmpc
