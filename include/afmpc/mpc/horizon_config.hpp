#pragma once
/// Settings of the prediction-horizon policy (paper §3.2). The rule is a name in the horizon-rule
/// registry (horizon_registry.hpp): the built-in rules and any a program registers are chosen the
/// same way, by name, and read the same block.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/model/named_parameters.hpp"

namespace afmpc {

/// The time base a horizon policy works on (docs/flight-rates.md): update() is called once per
/// sample ts, and Np counts prediction steps Tp = m ts. A policy whose settings are durations
/// converts them to prediction steps with these.
struct HorizonTiming {
  double sample_time_s = 0.2;       ///< ts [s] (paper §5: 0.2)
  int prediction_step_samples = 1;  ///< m >= 1 (MpcConfig::prediction_step_samples)
  [[nodiscard]] double prediction_step_s() const noexcept { return sample_time_s * prediction_step_samples; }
};

/// A setting of a registered rule beyond the shared ones below, as the scenario's `mpc.horizon`
/// block gives it (the rule's HorizonRuleDefinition::parameters declare the key, range and default).
using HorizonParameter = NamedValue;

struct HorizonConfig {
  /// The registered rule (horizon_rule_names(): built in fixed, adaptive, adaptive_unbounded and
  /// the rules of horizon_rules.hpp; docs/horizon-policies.md).
  std::string rule = "adaptive";
  int initial = 10;             ///< Np at start (docs/experiments.md: 10)
  int minimum = 3;              ///< Np_min (docs/experiments.md: Nc)
  int maximum = 20;             ///< Np_max (docs/experiments.md: 20)
  double threshold_rad = 0.01;  ///< e(k) threshold (paper §3.2: 0.01)
  int alpha = 1;                ///< step of the rule (paper: 1)
  int allocation_cap = 200;     ///< adaptive_unbounded only: the largest Np storage is sized for
  /// The rule's own settings (absent keys take the rule's defaults).
  std::vector<HorizonParameter> parameters;

  /// The value of a rule's own setting, when given.
  [[nodiscard]] std::optional<double> parameter(std::string_view key) const;
  /// Sets (or replaces) a rule's own setting.
  void set_parameter(std::string_view key, double value);
  /// Largest Np the policy can produce (for preallocation); builds the policy, so throws as validate().
  [[nodiscard]] int capacity(const HorizonTiming& timing = {}) const;
  /// Throws ParameterError: "rule" for a name not registered (the message lists the registered
  /// names); "<key>" for a setting outside its range or not a setting of the rule; and the
  /// errors of the rule's own factory.
  void validate(const HorizonTiming& timing = {}) const;
};

}  // namespace afmpc
