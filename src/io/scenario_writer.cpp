// scenario_to_yaml: the resolved scenario, every value spelled out, in the form the readers
// (block_readers.hpp) read back to an equal Scenario.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/model/rotor_geometry.hpp"
#include "setting_names.hpp"

namespace afmpc::io {
namespace {

using detail::name_of;

void emit_number(YAML::Emitter& out, double v) { out << YAML::Value << format_number(v); }

void emit_vector3(YAML::Emitter& out, const char* key, const Eigen::Vector3d& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out << format_number(v(i));
  out << YAML::EndSeq;
}

using NamedNumbers = std::initializer_list<std::pair<const char*, double>>;

/// `name: number` for each of `fields`, in the order given, into the open map.
void emit_numbers(YAML::Emitter& out, NamedNumbers fields) {
  for (const auto& [name, value] : fields) {
    out << YAML::Key << name;
    emit_number(out, value);
  }
}

/// `key: {name: number, ...}`, the numbers in the order given.
void emit_number_map(YAML::Emitter& out, const char* key, NamedNumbers fields) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  emit_numbers(out, fields);
  out << YAML::EndMap;
}

void emit_params(YAML::Emitter& out, const char* key, const QuadrotorParams& p) {
  emit_number_map(out, key,
                  {{"mass_kg", p.mass_kg},
                   {"arm_length_m", p.arm_length_m},
                   {"thrust_coefficient", p.thrust_coefficient},
                   {"drag_coefficient", p.drag_coefficient},
                   {"inertia_xx", p.inertia_xx},
                   {"inertia_yy", p.inertia_yy},
                   {"inertia_zz", p.inertia_zz},
                   {"omega_min", p.omega_min},
                   {"omega_max", p.omega_max},
                   {"gravity", p.gravity}});
}

void emit_signal(YAML::Emitter& out, const char* key, const ScalarSignal& s) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const SignalTerm& t : s.terms) {
    out << YAML::Flow << YAML::BeginMap;
    switch (t.kind) {
      case SignalTerm::Kind::constant:
        out << YAML::Key << "constant";
        emit_number(out, t.value);
        break;
      case SignalTerm::Kind::step:
        emit_number_map(out, "step", {{"time_s", t.time_s}, {"value", t.value}, {"before", t.before}});
        break;
      case SignalTerm::Kind::sine:
        emit_number_map(out, "sine",
                        {{"amplitude", t.amplitude},
                         {"frequency_hz", t.frequency_hz},
                         {"phase_rad", t.phase_rad},
                         {"offset", t.offset}});
        break;
      case SignalTerm::Kind::gust:
        emit_number_map(out, "gust",
                        {{"amplitude", t.amplitude}, {"time_s", t.time_s}, {"duration_s", t.duration_s}});
        break;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void emit_vector_signal(YAML::Emitter& out, const char* key, const VectorSignal& s,
                        const char* const names[3]) {
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  for (int c = 0; c < 3; ++c) emit_signal(out, names[c], s.channels[c]);
  out << YAML::EndMap;
}

void emit_list(YAML::Emitter& out, const char* key, const std::vector<double>& values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << format_number(v);
  out << YAML::EndSeq;
}

/// The given physical-unit settings of an mpc block (none: no timing block).
void emit_timing(YAML::Emitter& out, const MpcTiming& t) {
  if (!t.any()) return;
  out << YAML::Key << "timing" << YAML::Value << YAML::BeginMap;
  const auto emit_optional = [&out](const char* key, const std::optional<double>& v) {
    if (!v) return;
    out << YAML::Key << key;
    emit_number(out, *v);
  };
  emit_optional("prediction_step_s", t.prediction_step_s);
  emit_optional("prediction_horizon_s", t.prediction_horizon_s);
  emit_optional("horizon_min_s", t.horizon_min_s);
  emit_optional("horizon_max_s", t.horizon_max_s);
  emit_optional("control_horizon_s", t.control_horizon_s);
  emit_optional("measurement_latency_s", t.measurement_latency_s);
  out << YAML::EndMap;
}

/// The own settings of a registered extension (a horizon rule, an observer law), as given.
void emit_named_values(YAML::Emitter& out, const std::vector<NamedValue>& values) {
  for (const NamedValue& v : values) {
    out << YAML::Key << v.key;
    emit_number(out, v.value);
  }
}

void emit_mpc(YAML::Emitter& out, const MpcConfig& m) {
  out << YAML::Key << "mpc" << YAML::Value << YAML::BeginMap;
  emit_vector3(out, "output_weight", m.output_weight);
  emit_vector3(out, "input_weight", m.input_weight);
  emit_vector3(out, "move_weight", m.move_weight);
  if (m.normalised_weights) {
    out << YAML::Key << "normalised_weights" << YAML::Value << YAML::BeginMap;
    emit_vector3(out, "reference_scale_rad", m.normalised_weights->reference_scale_rad);
    out << YAML::EndMap;
  }
  out << YAML::Key << "control_horizon" << YAML::Value << m.control_horizon;
  out << YAML::Key << "prediction_step_samples" << YAML::Value << m.prediction_step_samples;
  out << YAML::Key << "measurement_latency_samples" << YAML::Value << m.measurement_latency_samples;
  out << YAML::Key << "rate_limit_fraction";
  emit_number(out, m.rate_limit_fraction);
  out << YAML::Key << "model" << YAML::Value << name_of(detail::kPredictionModelNames, m.model);
  out << YAML::Key << "max_qp_iterations" << YAML::Value << m.max_qp_iterations;
  out << YAML::Key << "fault_hold_s";
  emit_number(out, m.fault_hold_s);
  out << YAML::Key << "actuator_time_constant_s";
  emit_number(out, m.actuator_time_constant_s);
  out << YAML::Key << "fuzzy" << YAML::Value << YAML::BeginMap;
  emit_list(out, "phi_points_rad", m.fuzzy.phi_points_rad);
  emit_list(out, "theta_points_rad", m.fuzzy.theta_points_rad);
  out << YAML::Key << "sigma_rad";
  emit_number(out, m.fuzzy.sigma_rad);
  out << YAML::Key << "discretisation" << YAML::Value
      << name_of(detail::kDiscretisationNames, m.fuzzy.discretisation);
  out << YAML::EndMap;
  out << YAML::Key << "horizon" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rule" << YAML::Value << m.horizon.rule;
  out << YAML::Key << "initial" << YAML::Value << m.horizon.initial;
  out << YAML::Key << "minimum" << YAML::Value << m.horizon.minimum;
  out << YAML::Key << "maximum" << YAML::Value << m.horizon.maximum;
  out << YAML::Key << "threshold_rad";
  emit_number(out, m.horizon.threshold_rad);
  out << YAML::Key << "alpha" << YAML::Value << m.horizon.alpha;
  out << YAML::Key << "allocation_cap" << YAML::Value << m.horizon.allocation_cap;
  emit_named_values(out, m.horizon.parameters);  // the rule's own settings that were given
  out << YAML::EndMap;
  emit_timing(out, m.timing);
  if (m.observer) {
    out << YAML::Key << "observer" << YAML::Value << YAML::BeginMap;
    // The law only when it is not the default, so the output of a paper-law scenario is unchanged.
    if (m.observer->law != ObserverConfig{}.law) out << YAML::Key << "law" << YAML::Value << m.observer->law;
    emit_named_values(out, m.observer->parameters);  // the law's own settings that were given
    emit_vector3(out, "lambda", m.observer->lambda);
    if (m.observer->time_constant_s) {
      out << YAML::Key << "time_constant_s";
      emit_number(out, *m.observer->time_constant_s);
    }
    out << YAML::Key << "compensation" << YAML::Value
        << name_of(detail::kCompensationNames, m.observer->compensation);
    out << YAML::Key << "form" << YAML::Value << name_of(detail::kObserverFormNames, m.observer->form);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

/// A px4 number that may be infinite: `off` (read_number_or_off reads it back).
void emit_number_or_off(YAML::Emitter& out, const char* key, double v) {
  out << YAML::Key << key << YAML::Value
      << (std::isinf(v) && v > 0.0 ? std::string("off") : format_number(v));
}

void emit_rate_gains(YAML::Emitter& out, const char* key, const Px4RateGains& g) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  emit_numbers(out, {{"p", g.p},
                     {"i", g.i},
                     {"d", g.d},
                     {"ff", g.ff},
                     {"k", g.k},
                     {"integrator_limit", g.integrator_limit}});
  out << YAML::EndMap;
}

void emit_px4(YAML::Emitter& out, const Px4CascadeConfig& c) {
  out << YAML::Key << "px4" << YAML::Value << YAML::BeginMap;
  emit_numbers(out, {{"roll_p", c.roll_p},
                     {"pitch_p", c.pitch_p},
                     {"yaw_p", c.yaw_p},
                     {"yaw_weight", c.yaw_weight},
                     {"roll_rate_max_rad_s", c.roll_rate_max_rad_s},
                     {"pitch_rate_max_rad_s", c.pitch_rate_max_rad_s},
                     {"yaw_rate_max_rad_s", c.yaw_rate_max_rad_s}});
  out << YAML::Key << "yaw_rate_feedforward" << YAML::Value << (c.yaw_rate_feedforward ? "true" : "false");
  emit_rate_gains(out, "roll_rate", c.roll_rate);
  emit_rate_gains(out, "pitch_rate", c.pitch_rate);
  emit_rate_gains(out, "yaw_rate", c.yaw_rate);
  emit_number_or_off(out, "d_term_cutoff_hz", c.d_term_cutoff_hz);
  emit_number_or_off(out, "integrator_attenuation_rate_rad_s", c.integrator_attenuation_rate_rad_s);
  out << YAML::EndMap;
}

/// An entry's settings: the block its type reads (an own-settings type writes what the entry gave).
void emit_controller_settings(YAML::Emitter& out, const ControllerSpec& c) {
  switch (c.block()) {
    case SettingsBlock::pid:
      out << YAML::Key << "pid" << YAML::Value << YAML::BeginMap << YAML::Key << "closed_loop_pole";
      emit_number(out, c.pid.closed_loop_pole);
      out << YAML::Key << "anti_windup" << YAML::Value << (c.pid.anti_windup ? "true" : "false")
          << YAML::EndMap;
      break;
    case SettingsBlock::px4:
      emit_px4(out, c.px4);
      break;
    case SettingsBlock::mpc:
      emit_mpc(out, c.mpc);
      break;
    case SettingsBlock::own:
      if (c.settings.empty()) break;
      out << YAML::Key << "settings" << YAML::Value << YAML::BeginMap;
      for (const NamedValue& v : c.settings) {
        out << YAML::Key << v.key;
        emit_number(out, v.value);
      }
      out << YAML::EndMap;
      break;
  }
}

void emit_range(YAML::Emitter& out, const char* key, const std::optional<UniformRange>& r) {
  if (!r) return;
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "min";
  emit_number(out, r->min);
  out << YAML::Key << "max";
  emit_number(out, r->max);
  out << YAML::EndMap;
}

void emit_state(YAML::Emitter& out, const char* key, const State& x) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < kStateDim; ++i) out << format_number(x(i));
  out << YAML::EndSeq;
}

/// The flight blocks (read_flight.cpp), each only when the scenario sets it.
void emit_flight(YAML::Emitter& out, const FlightSetup& f) {
  if (const auto& v = f.vehicle) {
    out << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "frame" << YAML::Value << std::string(rotor_frame_name(v->allocation.frame));
    out << YAML::Key << "airmode" << YAML::Value << (v->allocation.airmode ? "true" : "false");
    emit_number_map(out, "motor",
                    {{"spin_up_time_constant_s", v->motor.spin_up_time_constant_s},
                     {"spin_down_time_constant_s", v->motor.spin_down_time_constant_s}});
    if (!v->thrust_n.terms.empty()) emit_signal(out, "thrust_n", v->thrust_n);
    out << YAML::EndMap;
  }
  if (!f.sensors.ideal()) {
    const SensorConfig& s = f.sensors;
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "gyro" << YAML::Value << YAML::BeginMap << YAML::Key << "noise_density";
    emit_number(out, s.gyro.noise_density);
    emit_vector3(out, "bias", s.gyro.bias);
    out << YAML::Key << "bias_random_walk";
    emit_number(out, s.gyro.bias_random_walk);
    out << YAML::EndMap << YAML::Key << "attitude_noise_rad";
    emit_number(out, s.attitude_noise_rad);
    out << YAML::Key << "latency_s";
    emit_number(out, s.latency_s);
    out << YAML::Key << "computation_delay" << YAML::Value << (s.computation_delay ? "true" : "false");
    out << YAML::EndMap;
  }
  if (const auto& t = f.turbulence) {
    out << YAML::Key << "turbulence" << YAML::Value << YAML::BeginMap;
    emit_vector3(out, "intensity_nm", t->intensity_nm);
    out << YAML::Key << "bandwidth_hz";
    emit_number(out, t->bandwidth_hz);
    out << YAML::EndMap;
  }
}

void emit_monte_carlo(YAML::Emitter& out, const MonteCarloConfig& mc) {
  if (mc.empty()) return;
  out << YAML::Key << "monte_carlo" << YAML::Value << YAML::BeginMap;
  if (mc.draws > 0) out << YAML::Key << "draws" << YAML::Value << mc.draws;
  emit_range(out, "inertia_scale", mc.inertia_scale);
  emit_range(out, "mass_scale", mc.mass_scale);
  emit_range(out, "thrust_coefficient_scale", mc.thrust_coefficient_scale);
  emit_range(out, "disturbance_amplitude_scale", mc.disturbance_amplitude_scale);
  emit_range(out, "disturbance_phase_rad", mc.disturbance_phase_rad);
  if (mc.initial_state) {
    out << YAML::Key << "initial_state" << YAML::Value << YAML::BeginMap;
    emit_state(out, "min", mc.initial_state->min);
    emit_state(out, "max", mc.initial_state->max);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

/// The sweep block as read; each grid value is YAML text, loaded back as the node it spells.
void emit_sweep(YAML::Emitter& out, const SweepConfig& sweep) {
  if (sweep.empty()) return;
  out << YAML::Key << "sweep" << YAML::Value << YAML::BeginMap;
  if (!sweep.grid.empty()) {
    out << YAML::Key << "grid" << YAML::Value << YAML::BeginSeq;
    for (const SweepAxis& axis : sweep.grid) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "key" << YAML::Value << axis.key;
      out << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const std::string& value : axis.values) out << YAML::Load(value);
      out << YAML::EndSeq << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (sweep.random_count > 0) {
    out << YAML::Key << "random" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "count" << YAML::Value << sweep.random_count;
    if (sweep.random_seed) out << YAML::Key << "seed" << YAML::Value << *sweep.random_seed;
    out << YAML::Key << "ranges" << YAML::Value << YAML::BeginSeq;
    for (const SweepRange& r : sweep.random) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "key" << YAML::Value << r.key << YAML::Key << "min";
      emit_number(out, r.min);
      out << YAML::Key << "max";
      emit_number(out, r.max);
      out << YAML::Key << "log" << YAML::Value << r.log << YAML::Key << "integer" << YAML::Value << r.integer;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void emit_metrics(YAML::Emitter& out, const MetricsConfig& m) {
  out << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "settling" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "channels" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t c = 0; c < m.settling.channels.size(); ++c) {
    if (m.settling.channels[c]) out << kOutputChannelNames[c];
  }
  out << YAML::EndSeq << YAML::Key << "band_rad";
  emit_number(out, m.settling.band_rad);
  out << YAML::EndMap << YAML::Key << "transient_s";
  emit_number(out, m.transient_s);
  out << YAML::EndMap;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << s.name;
  out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << s.description;
  if (!s.paper_experiment.empty())
    out << YAML::Key << "paper_experiment" << YAML::Value << s.paper_experiment;
  out << YAML::Key << "sample_time_s";
  emit_number(out, s.sample_time_s);
  out << YAML::Key << "duration_s";
  emit_number(out, s.duration_s);
  out << YAML::Key << "integration_step_s";
  emit_number(out, s.integration_step_s);
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  emit_params(out, "nominal", s.nominal);
  emit_params(out, "plant", s.plant);
  out << YAML::Key << "initial_state" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < kStateDim; ++i) out << format_number(s.initial_state(i));
  out << YAML::EndSeq;
  static const char* const angle_channels[3] = {"phi", "theta", "psi"};
  static const char* const torque_channels[3] = {"u1", "u2", "u3"};
  emit_vector_signal(out, "reference", s.reference, angle_channels);
  emit_vector_signal(out, "disturbance", s.disturbance, torque_channels);
  emit_flight(out, s.flight);
  emit_monte_carlo(out, s.monte_carlo);
  emit_sweep(out, s.sweep);
  emit_metrics(out, s.metrics);
  out << YAML::Key << "controllers" << YAML::Value << YAML::BeginSeq;
  for (const ControllerSpec& c : s.controllers) {
    out << YAML::BeginMap;
    out << YAML::Key << "type" << YAML::Value << c.type;
    out << YAML::Key << "label" << YAML::Value << YAML::DoubleQuoted << c.label;
    emit_controller_settings(out, c);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace afmpc::io
