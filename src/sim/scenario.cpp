#include "afmpc/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace afmpc {
namespace {

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ParameterError(field, "> 0 and finite", "got " + format_number(value));
  }
}

bool is_multiple(double value, double step) {
  const double ratio = value / step;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

void validate_signal(const VectorSignal& signal, const std::string& name,
                     const char* const channel_names[3]) {
  for (int c = 0; c < 3; ++c) {
    const auto& terms = signal.channels[c].terms;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const SignalTerm& t = terms[i];
      const std::string field = name + "." + channel_names[c] + "[" + std::to_string(i) + "]";
      for (double v : {t.value, t.before, t.time_s, t.amplitude, t.frequency_hz, t.phase_rad, t.offset}) {
        if (!std::isfinite(v)) throw ParameterError(field, "finite numbers", "got " + format_number(v));
      }
      if (t.kind == SignalTerm::Kind::sine && t.frequency_hz < 0.0) {
        throw ParameterError(field + ".sine.frequency_hz", ">= 0", "got " + format_number(t.frequency_hz));
      }
    }
  }
}

}  // namespace

const char* controller_kind_name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::pid:
      return "pid";
    case ControllerKind::mpc:
      return "mpc";
    case ControllerKind::fuzzy_mpc:
      return "fuzzy-mpc";
    case ControllerKind::afmpc:
      return "afmpc";
    case ControllerKind::do_afmpc:
      return "do-afmpc";
  }
  return "?";
}

MpcConfig mpc_preset(ControllerKind kind) {
  MpcConfig m;
  m.model = kind == ControllerKind::mpc ? PredictionModel::hover : PredictionModel::fuzzy;
  const bool adaptive = kind == ControllerKind::afmpc || kind == ControllerKind::do_afmpc;
  m.horizon.rule = adaptive ? HorizonRule::adaptive : HorizonRule::fixed;
  if (kind == ControllerKind::do_afmpc) m.observer = ObserverConfig{};
  return m;
}

void Scenario::validate() const {
  require_positive("sample_time_s", sample_time_s);
  require_positive("duration_s", duration_s);
  require_positive("integration_step_s", integration_step_s);
  // Below 1 us the plant integration of even a short run takes hours (1e-300 never finishes).
  if (integration_step_s < 1e-6) {
    throw ParameterError("integration_step_s", ">= 1e-6 s", "got " + format_number(integration_step_s));
  }
  if (integration_step_s > sample_time_s || !is_multiple(sample_time_s, integration_step_s)) {
    throw ParameterError("integration_step_s",
                         "<= sample_time_s (" + format_number(sample_time_s) + ") and dividing it exactly",
                         "got " + format_number(integration_step_s));
  }
  if (!is_multiple(duration_s, sample_time_s)) {
    throw ParameterError("duration_s", "a multiple of sample_time_s (" + format_number(sample_time_s) + ")",
                         "got " + format_number(duration_s));
  }
  if (duration_s / sample_time_s > 1e7) {
    throw ParameterError("duration_s", "<= 1e7 samples",
                         "got " + format_number(duration_s / sample_time_s) + " samples");
  }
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
  for (int i = 0; i < kStateDim; ++i) {
    if (!std::isfinite(initial_state(i))) {
      throw ParameterError("initial_state", "finite numbers",
                           "entry " + std::to_string(i) + " is " + format_number(initial_state(i)));
    }
  }
  if (std::abs(initial_state(state_index::kTheta)) >= 1.5) {
    throw ParameterError("initial_state", "|theta| < 1.5 rad (the Euler-angle model is singular at pi/2)",
                         "theta is " + format_number(initial_state(state_index::kTheta)));
  }
  try {
    monte_carlo.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("monte_carlo");
  }
  static const char* const angle_names[3] = {"phi", "theta", "psi"};
  static const char* const torque_names[3] = {"u1", "u2", "u3"};
  validate_signal(reference, "reference", angle_names);
  validate_signal(disturbance, "disturbance", torque_names);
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
    try {
      if (c.kind == ControllerKind::pid) {
        c.pid.validate();
      } else {
        c.mpc.validate();
      }
    } catch (const ParameterError& e) {
      throw e.nested_in(prefix + (c.kind == ControllerKind::pid ? ".pid" : ".mpc"));
    }
  }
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
