#include "afmpc/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "../model/named_registry.hpp"
#include "afmpc/mpc/mpc_timing.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "afmpc/sim/ranges.hpp"
#include "scenario_flight_checks.hpp"

namespace afmpc {
namespace {

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ParameterError(field, "> 0 and finite", "got " + format_number(value));
  }
}

/// value = n step for an integer n >= 1 (relative slack 1e-9, as integer_multiple of the plant).
bool is_multiple(double value, double step) {
  const double ratio = value / step;
  const double n = std::round(ratio);
  return n >= 1.0 && std::abs(ratio - n) <= 1e-9 * std::max(1.0, ratio);
}

void validate_timing(const Scenario& s) {
  require_positive("sample_time_s", s.sample_time_s);
  require_positive("duration_s", s.duration_s);
  require_positive("integration_step_s", s.integration_step_s);
  if (s.sample_time_s < ranges::kMinSampleTime || s.sample_time_s > ranges::kMaxSampleTime) {
    throw ParameterError("sample_time_s", "in [1e-4, 1] s (10 kHz to 1 Hz: an attitude loop's sample time)",
                         "got " + format_number(s.sample_time_s));
  }
  // Below 1 us the plant integration of even a short run takes hours (1e-300 never finishes).
  if (s.integration_step_s < ranges::kMinIntegrationStep) {
    throw ParameterError("integration_step_s", ">= 1e-6 s", "got " + format_number(s.integration_step_s));
  }
  if (s.integration_step_s > s.sample_time_s || !is_multiple(s.sample_time_s, s.integration_step_s)) {
    throw ParameterError("integration_step_s",
                         "<= sample_time_s (" + format_number(s.sample_time_s) + ") and dividing it exactly",
                         "got " + format_number(s.integration_step_s));
  }
  if (!is_multiple(s.duration_s, s.sample_time_s)) {
    throw ParameterError("duration_s", "a multiple of sample_time_s (" + format_number(s.sample_time_s) + ")",
                         "got " + format_number(s.duration_s));
  }
  if (s.duration_s / s.sample_time_s > ranges::kMaxSamples) {
    throw ParameterError("duration_s", "<= 1e7 samples",
                         "got " + format_number(s.duration_s / s.sample_time_s) + " samples");
  }
}

/// The reference samples a controller reads per step: r(t_k) .. r(t_k + (n - 1) ts), as its type
/// declares (an MPC reads up to Np_max prediction steps of m samples; its settings validated).
int preview_samples(const ControllerSpec& c, const Scenario& s) {
  const std::shared_ptr<const ControllerTypeDefinition> type = require_controller_type(c.type);
  if (!type->preview_samples) return 1;
  return type->preview_samples(ControllerBuildArgs(c, s, type->parameters));
}

void validate_settings(const ControllerSpec& c, const ControllerTypeDefinition& type, double sample_time_s) {
  switch (type.block) {
    case SettingsBlock::pid:
      c.pid.validate();
      break;
    case SettingsBlock::px4:
      c.px4.validate();
      break;
    case SettingsBlock::mpc:
      c.mpc.validate();
      (void)resolve_timing(c.mpc, sample_time_s);  // the physical-unit settings at this ts
      break;
    case SettingsBlock::own:
      detail::check_given(c.settings, type.parameters, "controller type '" + type.name + "'");
      break;
  }
}

/// Every term's numbers; reference channels within their attitude limits over every time a
/// controller sees them (the run and the longest preview beyond its end); torques <= 1e6 N m.
void validate_signals(const Scenario& s) {
  static const char* const angle_names[3] = {"phi", "theta", "psi"};
  static const char* const torque_names[3] = {"u1", "u2", "u3"};
  int longest_preview = 1;
  for (const ControllerSpec& c : s.controllers) {
    longest_preview = std::max(longest_preview, preview_samples(c, s));
  }
  const double seen_until = s.duration_s + longest_preview * s.sample_time_s;
  for (int c = 0; c < 3; ++c) {
    const std::string field = std::string("reference.") + angle_names[c];
    ranges::check_terms(field, s.reference.channels[c], 0.5 / s.sample_time_s);
    ranges::check_reference(field, c, s.reference.channels[c], 0.0, seen_until);
  }
  for (int c = 0; c < 3; ++c) {
    const std::string field = std::string("disturbance.") + torque_names[c];
    ranges::check_terms(field, s.disturbance.channels[c], 0.5 / s.integration_step_s);
    const double bound = s.disturbance.channels[c].magnitude_bound(0.0, s.duration_s);
    if (!(bound <= ranges::kTorqueLimit)) {
      throw ParameterError(field, "|d(t)| <= 1e6 N m, like every SI value of the model",
                           "can reach " + format_number(bound));
    }
  }
}

/// A Monte Carlo draw scales the plant and the disturbance: the scales' ends must keep both valid.
/// `scale_plant(p, k)` applies a draw's scale k to the plant parameters p.
template <class ScalePlant>
void check_scaled_plant(const Scenario& s, const std::string& range_name, const UniformRange& r,
                        const ScalePlant& scale_plant) {
  for (const auto& [end, scale] : {std::pair{".min", r.min}, std::pair{".max", r.max}}) {
    QuadrotorParams p = s.plant;
    scale_plant(p, scale);
    try {
      p.validate();
    } catch (const ParameterError& e) {
      throw ParameterError("monte_carlo." + range_name + end,
                           e.allowed() + " for every drawn plant." + e.field(),
                           e.detail() + " for plant." + e.field() + " x " + format_number(scale));
    }
  }
}

void validate_monte_carlo_effects(const Scenario& s) {
  const MonteCarloConfig& mc = s.monte_carlo;
  if (mc.inertia_scale) {
    check_scaled_plant(s, "inertia_scale", *mc.inertia_scale, [](QuadrotorParams& p, double k) {
      p.inertia_xx *= k;
      p.inertia_yy *= k;
      p.inertia_zz *= k;
    });
  }
  if (mc.mass_scale) {
    check_scaled_plant(s, "mass_scale", *mc.mass_scale, [](QuadrotorParams& p, double k) { p.mass_kg *= k; });
  }
  if (mc.thrust_coefficient_scale) {
    check_scaled_plant(s, "thrust_coefficient_scale", *mc.thrust_coefficient_scale,
                       [](QuadrotorParams& p, double k) { p.thrust_coefficient *= k; });
  }
  if (!mc.disturbance_amplitude_scale) return;
  const double scale = mc.disturbance_amplitude_scale->max;
  for (const ScalarSignal& channel : s.disturbance.channels) {
    const double bound = channel.magnitude_bound(0.0, s.duration_s) * scale;
    if (!(bound <= ranges::kTorqueLimit)) {
      throw ParameterError(
          "monte_carlo.disturbance_amplitude_scale.max", "|d(t)| <= 1e6 N m for every drawn disturbance",
          "the disturbance x " + format_number(scale) + " can reach " + format_number(bound));
    }
  }
}

}  // namespace

const char* settings_block_name(SettingsBlock block) {
  switch (block) {
    case SettingsBlock::pid:
      return "pid";
    case SettingsBlock::mpc:
      return "mpc";
    case SettingsBlock::px4:
      return "px4";
    case SettingsBlock::own:
      break;
  }
  return "settings";
}

SettingsBlock ControllerSpec::block() const { return require_controller_type(type)->block; }

std::string ControllerSpec::kind_name() const { return block() == SettingsBlock::pid ? "PID" : type; }

void Scenario::validate() const {
  validate_timing(*this);
  try {
    nominal.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("nominal");
  }
  try {
    plant.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("plant");
  }
  ranges::check_state("initial_state", initial_state);
  try {
    monte_carlo.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("monte_carlo");
  }
  try {
    sweep.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("sweep");
  }
  if (controllers.empty())
    throw ParameterError("controllers", "at least one controller", "the list is empty");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const ControllerSpec& c = controllers[i];
    const std::string prefix = "controllers[" + std::to_string(i) + "]";
    if (c.label.empty()) throw ParameterError(prefix + ".label", "a non-empty name", "got an empty label");
    if (!labels.insert(c.label).second) {
      throw ParameterError(prefix + ".label", "unique labels", "'" + c.label + "' appears twice");
    }
    std::shared_ptr<const ControllerTypeDefinition> type;
    try {
      type = require_controller_type(c.type);
    } catch (const ParameterError& e) {
      throw e.nested_in(prefix);
    }
    try {
      validate_settings(c, *type, sample_time_s);
    } catch (const ParameterError& e) {
      throw e.nested_in(prefix + "." + settings_block_name(type->block));
    }
  }
  validate_signals(*this);
  detail::validate_flight(*this);
  validate_monte_carlo_effects(*this);
}

std::vector<const ControllerSpec*> Scenario::select_controllers(
    const std::vector<std::string>& labels) const {
  std::vector<const ControllerSpec*> selected;
  for (const ControllerSpec& c : controllers) {
    if (labels.empty() || std::find(labels.begin(), labels.end(), c.label) != labels.end())
      selected.push_back(&c);
  }
  for (const std::string& label : labels) {
    if (find_controller(label) == nullptr) {
      std::string known;
      for (const ControllerSpec& c : controllers) known += (known.empty() ? "" : ", ") + c.label;
      throw ParameterError("controller", "one of " + known, "'" + label + "' is not a controller of " + name);
    }
  }
  return selected;
}

const ControllerSpec* Scenario::find_controller(const std::string& label) const {
  for (const ControllerSpec& c : controllers) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

}  // namespace afmpc
