#include "read_controller_settings.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/mpc/latency_predictor.hpp"
#include "afmpc/observer/observer_registry.hpp"
#include "setting_names.hpp"
#include "value_readers.hpp"

namespace afmpc::io::detail {
namespace {

void read_fuzzy(const Field& f, FuzzyModelConfig& fuzzy) {
  if (!f.defined()) return;
  f.expect_map({"phi_points_rad", "theta_points_rad", "sigma_rad", "discretisation"});
  if (const Field c = f.child("phi_points_rad"); c.defined()) fuzzy.phi_points_rad = read_number_list(c);
  if (const Field c = f.child("theta_points_rad"); c.defined()) fuzzy.theta_points_rad = read_number_list(c);
  f.read_number("sigma_rad", fuzzy.sigma_rad);
  f.read_enum("discretisation", fuzzy.discretisation, kDiscretisationNames);
}

/// An optional number (validated when the controller is built).
void read_optional_number(const Field& f, const char* key, std::optional<double>& target) {
  if (!f.child(key).defined()) return;
  double value = 0.0;
  f.read_number(key, value);
  target = value;
}

/// The keys of an `mpc.horizon` block: the shared ones and every registered rule's own.
std::vector<std::string> horizon_keys() {
  std::vector<std::string> keys = {"rule",          "initial", "minimum",       "maximum",
                                   "threshold_rad", "alpha",   "allocation_cap"};
  for (std::string& key : horizon_parameter_keys()) keys.push_back(std::move(key));
  return keys;
}

void read_horizon(const Field& f, HorizonConfig& h, bool rule_allowed) {
  if (!f.defined()) return;
  f.expect_map(horizon_keys());
  if (const Field c = f.child("rule"); c.defined()) {
    if (!rule_allowed) c.fail("the horizon rule is set by the controller type; set it in a controller entry");
    h.rule = c.as_choice(horizon_rule_names());
  }
  constexpr int kLargest = kLargestHorizon;  // storage is O(Np)
  f.read_int("initial", h.initial, 1, kLargest);
  f.read_int("minimum", h.minimum, 1, kLargest);
  f.read_int("maximum", h.maximum, 1, kLargest);
  f.read_number("threshold_rad", h.threshold_rad);
  f.read_int("alpha", h.alpha, 1, kLargest);
  f.read_int("allocation_cap", h.allocation_cap, 1, kLargest);
  // A rule's own settings: read here, their ranges checked against the rule (make_horizon_policy).
  for (const std::string& key : horizon_parameter_keys()) {
    if (const Field c = f.child(key); c.defined()) h.set_parameter(key, c.as_number());
  }
}

/// The keys of an `mpc.observer` block: the shared ones and every registered law's own.
std::vector<std::string> observer_keys() {
  std::vector<std::string> keys = {"law", "lambda", "time_constant_s", "compensation", "form"};
  for (std::string& key : observer_parameter_keys()) keys.push_back(std::move(key));
  return keys;
}

void read_observer(const Field& f, ObserverConfig& o) {
  if (!f.defined()) return;
  f.expect_map(observer_keys());
  if (const Field c = f.child("law"); c.defined()) o.law = c.as_choice(observer_law_names());
  // A law's own settings: read here, their ranges checked against the law (validate_observer_law).
  for (const std::string& key : observer_parameter_keys()) {
    if (const Field c = f.child(key); c.defined()) o.set_parameter(key, c.as_number());
  }
  if (const Field c = f.child("lambda"); c.defined()) o.lambda = read_vector3(c);
  read_optional_number(f, "time_constant_s", o.time_constant_s);
  f.read_enum("compensation", o.compensation, kCompensationNames);
  f.read_enum("form", o.form, kObserverFormNames);
}

/// `normalised_weights: {reference_scale_rad: [s1, s2, s3]}` (scales validated when the
/// controller is built); a block without the key keeps the scale it inherits, 1 rad by default.
void read_weight_normalisation(const Field& f, std::optional<WeightNormalisation>& n) {
  if (!f.defined()) return;
  f.expect_map({"reference_scale_rad"});
  WeightNormalisation out = n.value_or(WeightNormalisation{});
  if (const Field c = f.child("reference_scale_rad"); c.defined()) out.reference_scale_rad = read_vector3(c);
  n = out;
}

void read_timing(const Field& f, MpcTiming& t) {
  if (!f.defined()) return;
  f.expect_map({"prediction_step_s", "prediction_horizon_s", "horizon_min_s", "horizon_max_s",
                "control_horizon_s", "measurement_latency_s"});
  read_optional_number(f, "prediction_step_s", t.prediction_step_s);
  read_optional_number(f, "prediction_horizon_s", t.prediction_horizon_s);
  read_optional_number(f, "horizon_min_s", t.horizon_min_s);
  read_optional_number(f, "horizon_max_s", t.horizon_max_s);
  read_optional_number(f, "control_horizon_s", t.control_horizon_s);
  read_optional_number(f, "measurement_latency_s", t.measurement_latency_s);
}

/// A rate map of a px4 block: `p`, `i`, `d`, `ff`, `k`, `integrator_limit`.
void read_rate_gains(const Field& f, Px4RateGains& gains) {
  if (!f.defined()) return;
  f.expect_map({"p", "i", "d", "ff", "k", "integrator_limit"});
  f.read_number("p", gains.p);
  f.read_number("i", gains.i);
  f.read_number("d", gains.d);
  f.read_number("ff", gains.ff);
  f.read_number("k", gains.k);
  f.read_number("integrator_limit", gains.integrator_limit);
}

/// Whether the winning layer of `f` is a controller entry's (the shared block's paths start "mpc.").
bool written_in_entry(const Field& f) { return f.path().rfind("controllers", 0) == 0; }

}  // namespace

void keep_own_horizon_parameters(const Field& entry_mpc, HorizonConfig& h) {
  const std::shared_ptr<const HorizonRuleDefinition> rule = find_horizon_rule(h.rule);
  const Field entry_horizon = entry_mpc.child("horizon");
  const auto own = [&](const std::string& key) {
    return rule && std::any_of(rule->parameters.begin(), rule->parameters.end(),
                               [&](const HorizonParameterSpec& s) { return s.key == key; });
  };
  for (const HorizonParameter& p : h.parameters) {
    const Field written = entry_horizon.child(p.key);
    if (own(p.key) || !written.defined()) continue;
    // The entry's own key for another rule: name the rule in force and where it comes from.
    std::string keys;
    for (const HorizonParameterSpec& s : rule ? rule->parameters : std::vector<HorizonParameterSpec>{})
      keys += (keys.empty() ? "" : ", ") + s.key;
    const Field rule_field = entry_horizon.child("rule");
    const std::string source = rule_field.defined() ? rule_field.path() : entry_horizon.path() + ".rule";
    written.fail("not a setting of rule '" + h.rule + "' (" + source +
                 (rule_field.defined() ? "" : ", the type's") +
                 "; its own: " + (keys.empty() ? "none" : keys) + ")");
  }
  // Settings of other rules from the shared block configure the entries whose rule has them.
  std::erase_if(h.parameters, [&](const HorizonParameter& p) { return !own(p.key); });
}

void read_pid(const Field& f, PidConfig& pid) {
  if (!f.defined()) return;
  f.expect_map({"closed_loop_pole", "anti_windup"});
  f.read_number("closed_loop_pole", pid.closed_loop_pole);
  f.read_bool("anti_windup", pid.anti_windup);
}

void read_px4(const Field& f, Px4CascadeConfig& px4) {
  if (!f.defined()) return;
  f.expect_map({"roll_p", "pitch_p", "yaw_p", "yaw_weight", "roll_rate_max_rad_s", "pitch_rate_max_rad_s",
                "yaw_rate_max_rad_s", "yaw_rate_feedforward", "roll_rate", "pitch_rate", "yaw_rate",
                "d_term_cutoff_hz", "integrator_attenuation_rate_rad_s"});
  f.read_number("roll_p", px4.roll_p);
  f.read_number("pitch_p", px4.pitch_p);
  f.read_number("yaw_p", px4.yaw_p);
  f.read_number("yaw_weight", px4.yaw_weight);
  f.read_number("roll_rate_max_rad_s", px4.roll_rate_max_rad_s);
  f.read_number("pitch_rate_max_rad_s", px4.pitch_rate_max_rad_s);
  f.read_number("yaw_rate_max_rad_s", px4.yaw_rate_max_rad_s);
  f.read_bool("yaw_rate_feedforward", px4.yaw_rate_feedforward);
  read_rate_gains(f.child("roll_rate"), px4.roll_rate);
  read_rate_gains(f.child("pitch_rate"), px4.pitch_rate);
  read_rate_gains(f.child("yaw_rate"), px4.yaw_rate);
  if (const Field c = f.child("d_term_cutoff_hz"); c.defined()) px4.d_term_cutoff_hz = read_number_or_off(c);
  if (const Field c = f.child("integrator_attenuation_rate_rad_s"); c.defined())
    px4.integrator_attenuation_rate_rad_s = read_number_or_off(c);
}

void read_mpc(const Field& f, MpcConfig& m, bool is_entry_layered) {
  f.expect_map({"output_weight", "input_weight", "move_weight", "control_horizon", "prediction_step_samples",
                "measurement_latency_samples", "rate_limit_fraction", "model", "fuzzy", "horizon", "observer",
                "max_qp_iterations", "fault_hold_s", "timing", "actuator_time_constant_s",
                "normalised_weights"});
  if (const Field c = f.child("output_weight"); c.defined()) m.output_weight = read_vector3(c);
  if (const Field c = f.child("input_weight"); c.defined()) m.input_weight = read_vector3(c);
  if (const Field c = f.child("move_weight"); c.defined()) m.move_weight = read_vector3(c);
  read_weight_normalisation(f.child("normalised_weights"), m.normalised_weights);
  f.read_int("control_horizon", m.control_horizon, 1, kMaxControlHorizon);
  f.read_int("prediction_step_samples", m.prediction_step_samples, 1, kMaxPredictionStepSamples);
  f.read_int("measurement_latency_samples", m.measurement_latency_samples, 0, kMaxLatencySamples);
  read_timing(f.child("timing"), m.timing);
  f.read_number("rate_limit_fraction", m.rate_limit_fraction);
  f.read_int("max_qp_iterations", m.max_qp_iterations, 0, 1000000);
  f.read_number("fault_hold_s", m.fault_hold_s);
  f.read_number("actuator_time_constant_s", m.actuator_time_constant_s);
  f.read_enum("model", m.model, kPredictionModelNames);
  read_fuzzy(f.child("fuzzy"), m.fuzzy);
  const Field horizon = f.child("horizon");
  const bool rule_from_entry = !horizon.child("rule").defined() || written_in_entry(horizon.child("rule"));
  read_horizon(horizon, m.horizon, is_entry_layered && rule_from_entry);
  const Field observer = f.child("observer");
  if (m.observer) {
    read_observer(observer, *m.observer);
  } else if (observer.defined() && written_in_entry(observer)) {
    observer.fail("observer settings apply only to controllers whose type has an observer (do-afmpc)");
  }
}

}  // namespace afmpc::io::detail
