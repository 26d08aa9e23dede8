#pragma once
/// Settings of the disturbance observer (paper §2).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "afmpc/model/named_parameters.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// How the estimate d̂ is used by the MPC (docs/architecture.md, docs/experiments.md "Timing and
/// conventions").
enum class Compensation {
  paper,       ///< u = u_c + K_d d̂, then saturated; QP limits and rate limit on u_c
  integrated,  ///< d̂ enters the prediction; QP limits on the total command
};

/// Which recursion computes d̂ (docs/fuzzy-observer-notes.md "Observer error law").
enum class ObserverForm {
  /// The paper's z-form with the gain of the current step: d̂_k = K_k x_k - z_k,
  /// z_{k+1} = z_k + K_k ((A_k - I) x_k + B_k u_k + R_k + G_k d̂_k). Exact error law only while
  /// K_k is constant; with a blended model it picks up (K_{k+1} - K_k) x_{k+1} per step.
  literal,
  /// d̂_{k+1} = Lambda d̂_k + (I - Lambda) G_k^+ (x_{k+1} - A_k x_k - B_k u_k - R_k), the error law
  /// the z-form implements for a constant model, exact for a changing one (default).
  increment,
};

struct ObserverConfig {
  /// The registered law that computes d̂ (observer_law_names(): built in "paper", the
  /// DisturbanceObserver below, and "low_pass"; docs/extending.md). The settings below are shared
  /// by every law; `parameters` holds the law's own.
  std::string law = "paper";
  Input lambda = Input::Constant(0.5);  ///< Lambda = diag(lambda), |lambda_i| < 1 (docs/experiments.md 0.5)
  Compensation compensation = Compensation::paper;
  ObserverForm form = ObserverForm::increment;
  /// tau [s] of the error decay e_{k+1} = Lambda e_k in physical units: when given, the controller
  /// uses lambda = exp(-ts / tau) on every axis at its sample time ts (resolve_timing), so the
  /// observer's bandwidth 1 / tau is the same at any rate (paper §2's Lambda is per sample).
  std::optional<Real> time_constant_s;
  /// The law's own settings (absent keys take the law's defaults).
  std::vector<NamedValue> parameters;

  /// The value of a law's own setting, when given.
  [[nodiscard]] std::optional<double> parameter(std::string_view key) const;
  /// Sets (or replaces) a law's own setting.
  void set_parameter(std::string_view key, double value);
  /// The settings every law shares. Throws ParameterError: "lambda[i]" unless finite with
  /// |lambda_i| < 1; "time_constant_s" unless > 0 and finite; unknown enumerators. The law's name
  /// and its own settings are checked against the registry by validate_observer_law()
  /// (observer_registry.hpp; MpcConfig::validate() calls both), so that a controller built without
  /// the registry (a firmware's DisturbanceObserver) does not link it.
  void validate() const;
};

}  // namespace afmpc
