#include "afmpc/io/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "afmpc/sim/controller_factory.hpp"
#include "scenario_override.hpp"
#include "yaml_field.hpp"

namespace afmpc::io {
namespace {

using detail::Field;
using detail::Source;
using detail::split_key;

// ---- small typed readers -------------------------------------------------------------------

/// A 3-vector written as one number (every channel) or a list of 3 numbers.
Eigen::Vector3d read_vector3(const Field& f) {
  if (f.is_scalar()) return Eigen::Vector3d::Constant(f.as_number());
  if (f.sequence_size() != 3)
    f.fail("expected 3 numbers or one number, got a list of " + std::to_string(f.sequence_size()));
  return {f.element(0).as_number(), f.element(1).as_number(), f.element(2).as_number()};
}

std::vector<double> read_number_list(const Field& f) {
  std::vector<double> out;
  for (std::size_t i = 0; i < f.sequence_size(); ++i) out.push_back(f.element(i).as_number());
  return out;
}

void read_params(const Field& f, QuadrotorParams& p) {
  if (!f.defined()) return;
  f.expect_map({"mass_kg", "arm_length_m", "thrust_coefficient", "drag_coefficient", "inertia_xx",
                "inertia_yy", "inertia_zz", "omega_min", "omega_max", "gravity"});
  f.read_number("mass_kg", p.mass_kg);
  f.read_number("arm_length_m", p.arm_length_m);
  f.read_number("thrust_coefficient", p.thrust_coefficient);
  f.read_number("drag_coefficient", p.drag_coefficient);
  f.read_number("inertia_xx", p.inertia_xx);
  f.read_number("inertia_yy", p.inertia_yy);
  f.read_number("inertia_zz", p.inertia_zz);
  f.read_number("omega_min", p.omega_min);
  f.read_number("omega_max", p.omega_max);
  f.read_number("gravity", p.gravity);
}

SignalTerm read_term(const Field& f) {
  SignalTerm term;
  if (f.is_scalar()) {
    term.kind = SignalTerm::Kind::constant;
    term.value = f.as_number();
    return term;
  }
  f.expect_map({"constant", "step", "sine"});
  if (f.keys().size() != 1) f.fail("a signal term has exactly one of the keys constant, step, sine");
  if (const Field c = f.child("constant"); c.defined()) {
    term.kind = SignalTerm::Kind::constant;
    term.value = c.as_number();
  } else if (const Field s = f.child("step"); s.defined()) {
    term.kind = SignalTerm::Kind::step;
    s.expect_map({"time_s", "value", "before"});
    if (!s.child("value").defined()) s.child("value").fail("missing required key");
    s.read_number("time_s", term.time_s);
    s.read_number("value", term.value);
    s.read_number("before", term.before);
  } else {
    const Field w = f.child("sine");
    term.kind = SignalTerm::Kind::sine;
    w.expect_map({"amplitude", "frequency_hz", "phase_rad", "offset"});
    for (const char* key : {"amplitude", "frequency_hz"}) {
      if (!w.child(key).defined()) w.child(key).fail("missing required key");
    }
    w.read_number("amplitude", term.amplitude);
    w.read_number("frequency_hz", term.frequency_hz);
    w.read_number("phase_rad", term.phase_rad);
    w.read_number("offset", term.offset);
  }
  return term;
}

ScalarSignal read_signal(const Field& f) {
  ScalarSignal signal;
  if (!f.defined()) return signal;
  if (f.is_sequence()) {
    for (std::size_t i = 0; i < f.sequence_size(); ++i) signal.terms.push_back(read_term(f.element(i)));
  } else {
    signal.terms.push_back(read_term(f));
  }
  return signal;
}

VectorSignal read_vector_signal(const Field& f, const char* const channels[3]) {
  VectorSignal signal;
  if (!f.defined()) return signal;
  f.expect_map({channels[0], channels[1], channels[2], "all"});
  const Field all = f.child("all");
  for (int c = 0; c < 3; ++c) {
    const Field ch = f.child(channels[c]);
    if (all.defined() && ch.defined()) ch.fail("cannot be combined with 'all'");
    signal.channels[c] = read_signal(all.defined() ? all : ch);
  }
  return signal;
}

// ---- Monte Carlo block ---------------------------------------------------------------------

UniformRange read_range(const Field& f) {
  f.expect_map({"min", "max"});
  for (const char* key : {"min", "max"}) {
    if (!f.child(key).defined()) f.child(key).fail("missing required key");
  }
  return {f.child("min").as_number(), f.child("max").as_number()};
}

State read_state(const Field& f) {
  if (f.sequence_size() != kStateDim) {
    f.fail("expected 6 numbers [phi, p, theta, q, psi, r], got " + std::to_string(f.sequence_size()));
  }
  State x;
  for (int i = 0; i < kStateDim; ++i) x(i) = f.element(static_cast<std::size_t>(i)).as_number();
  return x;
}

void read_monte_carlo(const Field& f, MonteCarloConfig& mc) {
  if (!f.defined()) return;
  f.expect_map({"draws", "inertia_scale", "mass_scale", "disturbance_amplitude_scale",
                "disturbance_phase_rad", "initial_state"});
  if (const Field c = f.child("draws"); c.defined())
    mc.draws = c.as_int(1, static_cast<int>(MonteCarloConfig::kMaxDraws));
  if (const Field c = f.child("inertia_scale"); c.defined()) mc.inertia_scale = read_range(c);
  if (const Field c = f.child("mass_scale"); c.defined()) mc.mass_scale = read_range(c);
  if (const Field c = f.child("disturbance_amplitude_scale"); c.defined())
    mc.disturbance_amplitude_scale = read_range(c);
  if (const Field c = f.child("disturbance_phase_rad"); c.defined()) mc.disturbance_phase_rad = read_range(c);
  if (const Field c = f.child("initial_state"); c.defined()) {
    c.expect_map({"min", "max"});
    for (const char* key : {"min", "max"}) {
      if (!c.child(key).defined()) c.child(key).fail("missing required key");
    }
    mc.initial_state = StateRange{read_state(c.child("min")), read_state(c.child("max"))};
  }
}

// ---- metrics block -------------------------------------------------------------------------

/// `metrics: {settling: {channels: [phi, theta], band_rad: 0.05}, transient_s: 2}`; every key is
/// optional (defaults: phi, 0.05 rad, 0 s). `channels` is one name or a list of distinct names;
/// 0 <= transient_s < duration_s (checked once duration_s is itself valid).
void read_metrics(const Field& f, double duration_s, MetricsConfig& m) {
  if (!f.defined()) return;
  f.expect_map({"settling", "transient_s"});
  if (const Field st = f.child("settling"); st.defined()) {
    st.expect_map({"channels", "band_rad"});
    if (const Field c = st.child("channels"); c.defined()) {
      std::array<bool, kOutputDim> selected{false, false, false};
      const auto select = [&](const Field& e) {
        const std::string name = e.as_choice({"phi", "theta", "psi"});
        const std::size_t i = name == "phi" ? 0 : name == "theta" ? 1 : 2;
        if (selected[i]) e.fail("'" + name + "' is listed twice");
        selected[i] = true;
      };
      if (c.is_sequence()) {
        if (c.sequence_size() == 0) c.fail("expected at least one of phi, theta, psi, got an empty list");
        for (std::size_t i = 0; i < c.sequence_size(); ++i) select(c.element(i));
      } else {
        select(c);
      }
      m.settling.channels = selected;
    }
    if (const Field b = st.child("band_rad"); b.defined()) {
      m.settling.band_rad = b.as_number();
      if (m.settling.band_rad < 0.0)
        b.fail("out of range: got " + format_number(m.settling.band_rad) + " (allowed: >= 0)");
    }
  }
  if (const Field t = f.child("transient_s"); t.defined()) {
    m.transient_s = t.as_number();
    const bool duration_valid = std::isfinite(duration_s) && duration_s > 0.0;
    if (m.transient_s < 0.0 || (duration_valid && m.transient_s >= duration_s)) {
      t.fail("out of range: got " + format_number(m.transient_s) +
             " (allowed: 0 <= transient_s < duration_s = " + format_number(duration_s) + ")");
    }
  }
}

// ---- controllers --------------------------------------------------------------------------

void read_pid(const Field& f, PidConfig& pid) {
  if (!f.defined()) return;
  f.expect_map({"closed_loop_pole", "anti_windup"});
  f.read_number("closed_loop_pole", pid.closed_loop_pole);
  f.read_bool("anti_windup", pid.anti_windup);
}

void read_fuzzy(const Field& f, FuzzyModelConfig& fuzzy) {
  if (!f.defined()) return;
  f.expect_map({"phi_points_rad", "theta_points_rad", "sigma_rad", "discretisation"});
  if (const Field c = f.child("phi_points_rad"); c.defined()) fuzzy.phi_points_rad = read_number_list(c);
  if (const Field c = f.child("theta_points_rad"); c.defined()) fuzzy.theta_points_rad = read_number_list(c);
  f.read_number("sigma_rad", fuzzy.sigma_rad);
  if (const Field c = f.child("discretisation"); c.defined()) {
    fuzzy.discretisation =
        c.as_choice({"zoh", "euler"}) == "zoh" ? Discretisation::zoh : Discretisation::euler;
  }
}

void read_horizon(const Field& f, HorizonConfig& h, bool rule_allowed) {
  if (!f.defined()) return;
  f.expect_map({"rule", "initial", "minimum", "maximum", "threshold_rad", "alpha", "allocation_cap"});
  if (const Field c = f.child("rule"); c.defined()) {
    if (!rule_allowed) c.fail("the horizon rule is set by the controller type; set it in a controller entry");
    const std::string rule = c.as_choice({"fixed", "adaptive", "adaptive_unbounded"});
    h.rule = rule == "fixed"      ? HorizonRule::fixed
             : rule == "adaptive" ? HorizonRule::adaptive
                                  : HorizonRule::adaptive_unbounded;
  }
  constexpr int kLargest = 10000;  // HorizonConfig's largest Np (storage is O(Np))
  f.read_int("initial", h.initial, 1, kLargest);
  f.read_int("minimum", h.minimum, 1, kLargest);
  f.read_int("maximum", h.maximum, 1, kLargest);
  f.read_number("threshold_rad", h.threshold_rad);
  f.read_int("alpha", h.alpha, 1, kLargest);
  f.read_int("allocation_cap", h.allocation_cap, 1, kLargest);
}

void read_observer(const Field& f, ObserverConfig& o) {
  if (!f.defined()) return;
  f.expect_map({"lambda", "compensation", "form"});
  if (const Field c = f.child("lambda"); c.defined()) o.lambda = read_vector3(c);
  if (const Field c = f.child("compensation"); c.defined()) {
    o.compensation =
        c.as_choice({"paper", "integrated"}) == "paper" ? Compensation::paper : Compensation::integrated;
  }
  if (const Field c = f.child("form"); c.defined()) {
    o.form = c.as_choice({"increment", "literal"}) == "increment" ? ObserverForm::increment
                                                                  : ObserverForm::literal;
  }
}

/// Reads the MPC block through its layers (entry overrides first, then the shared block).
void read_mpc(const Field& f, MpcConfig& m, ControllerKind kind, bool is_entry_layered) {
  f.expect_map({"output_weight", "input_weight", "move_weight", "control_horizon", "rate_limit_fraction",
                "model", "fuzzy", "horizon", "observer", "max_qp_iterations", "fault_hold_s"});
  if (const Field c = f.child("output_weight"); c.defined()) m.output_weight = read_vector3(c);
  if (const Field c = f.child("input_weight"); c.defined()) m.input_weight = read_vector3(c);
  if (const Field c = f.child("move_weight"); c.defined()) m.move_weight = read_vector3(c);
  f.read_int("control_horizon", m.control_horizon, 1, kMaxControlHorizon);
  f.read_number("rate_limit_fraction", m.rate_limit_fraction);
  f.read_int("max_qp_iterations", m.max_qp_iterations, 0, 1000000);
  f.read_number("fault_hold_s", m.fault_hold_s);
  if (const Field c = f.child("model"); c.defined()) {
    m.model = c.as_choice({"hover", "fuzzy"}) == "hover" ? PredictionModel::hover : PredictionModel::fuzzy;
  }
  read_fuzzy(f.child("fuzzy"), m.fuzzy);
  // The rule may come only from an entry layer: the shared block's layer path starts "mpc.".
  const Field horizon = f.child("horizon");
  const bool rule_from_entry =
      !horizon.child("rule").defined() || horizon.child("rule").path().rfind("controllers", 0) == 0;
  read_horizon(horizon, m.horizon, is_entry_layered && rule_from_entry);
  const Field observer = f.child("observer");
  if (kind == ControllerKind::do_afmpc) {
    read_observer(observer, *m.observer);
  } else if (observer.defined() && observer.path().rfind("controllers", 0) == 0) {
    observer.fail("observer settings apply only to controllers of type do-afmpc");
  }
}

ControllerKind kind_from_name(const Field& f) {
  const std::string name = f.as_choice({"pid", "mpc", "fuzzy-mpc", "afmpc", "do-afmpc"});
  if (name == "pid") return ControllerKind::pid;
  if (name == "mpc") return ControllerKind::mpc;
  if (name == "fuzzy-mpc") return ControllerKind::fuzzy_mpc;
  if (name == "afmpc") return ControllerKind::afmpc;
  return ControllerKind::do_afmpc;
}

/// A label becomes `<out>/<label>.csv`: it must be a plain file name, never a path.
bool is_file_name_label(const std::string& label) {
  if (label.empty() || label.size() > 64 || label.front() == '.') return false;
  return std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '+' || c == '-';
  });
}

struct ParsedScenario {
  Scenario scenario;
  std::vector<Field> controller_fields;  // layered view per controller (entry, shared blocks)
};

ControllerSpec read_controller(const Field& entry, const Field& shared_pid, const Field& shared_mpc,
                               std::vector<Field>& layered_out) {
  ControllerSpec spec;
  Field entry_pid(entry), entry_mpc(entry);
  if (entry.is_scalar()) {
    spec.kind = kind_from_name(entry);
    spec.label = controller_kind_name(spec.kind);
    entry_pid = entry.child("__none__");
    entry_mpc = entry.child("__none__");
  } else {
    entry.expect_map({"type", "label", "pid", "mpc"});
    const Field type = entry.child("type");
    if (!type.defined()) type.fail("missing required key (one of pid, mpc, fuzzy-mpc, afmpc, do-afmpc)");
    spec.kind = kind_from_name(type);
    const Field label = entry.child("label");
    spec.label = label.defined() ? label.as_string() : controller_kind_name(spec.kind);
    if (label.defined() && !is_file_name_label(spec.label)) {
      label.fail(
          "a label names the run's files: 1 to 64 of the characters A-Z a-z 0-9 . _ + -, not starting "
          "with '.'");
    }
    entry_pid = entry.child("pid");
    entry_mpc = entry.child("mpc");
  }
  if (spec.kind == ControllerKind::pid) {
    if (entry_mpc.defined()) entry_mpc.fail("mpc settings do not apply to a pid controller");
    read_pid(shared_pid, spec.pid);
    read_pid(entry_pid, spec.pid);
    layered_out.push_back(Field::over(entry_pid, shared_pid));
  } else {
    if (entry_pid.defined()) entry_pid.fail("pid settings do not apply to an MPC controller");
    spec.mpc = mpc_preset(spec.kind);
    // The shared block first, then the entry's overrides on top.
    if (shared_mpc.defined()) read_mpc(shared_mpc, spec.mpc, spec.kind, false);
    if (entry_mpc.defined()) read_mpc(entry_mpc, spec.mpc, spec.kind, true);
    layered_out.push_back(Field::over(entry_mpc, shared_mpc));
  }
  return spec;
}

// ---- validation errors mapped back to the file -------------------------------------------

/// Finds the deepest defined field along a dotted path starting at `start` and raises the
/// ParameterError there, naming the key as written.
[[noreturn]] void raise_at(const Field& start, const std::vector<std::string>& parts, std::size_t first,
                           const ParameterError& error, const std::string& suffix) {
  Field deepest = start;
  std::string written = start.path();
  bool complete = true;
  for (std::size_t i = first; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.front() == '[') {
      const std::size_t index = std::stoul(part.substr(1, part.size() - 2));
      if (deepest.is_sequence() && index < deepest.sequence_size()) {
        deepest = deepest.element(index);
        written = deepest.path();
        continue;
      }
      if (!deepest.is_sequence() && index == 0) continue;  // a single signal term written without a list
    } else {
      const Field next = deepest.child(part);
      if (next.defined()) {
        deepest = next;
        written = next.path();
        continue;
      }
    }
    complete = false;
    for (std::size_t j = i; j < parts.size(); ++j) {
      written += parts[j].front() == '[' ? parts[j] : (written.empty() ? "" : ".") + parts[j];
    }
    break;
  }
  const std::string problem =
      error.detail() + " (allowed: " + error.allowed() + ")" + (complete ? "" : " [default value]") + suffix;
  throw ConfigError(deepest.location() + ": " + written + ": " + problem);
}

ParsedScenario parse_root(const Field& root) {
  ParsedScenario parsed;
  Scenario& s = parsed.scenario;
  root.expect_map({"name", "description", "sample_time_s", "duration_s", "integration_step_s", "seed",
                   "nominal", "plant", "initial_state", "reference", "disturbance", "controllers", "pid",
                   "mpc", "monte_carlo", "metrics", "paper_experiment"});
  const Field name = root.child("name");
  if (!name.defined()) name.fail("missing required key");
  s.name = name.as_string();
  if (const Field d = root.child("description"); d.defined()) s.description = d.as_string();
  const Field duration = root.child("duration_s");
  if (!duration.defined()) duration.fail("missing required key");
  s.duration_s = duration.as_number();
  root.read_number("sample_time_s", s.sample_time_s);
  root.read_number("integration_step_s", s.integration_step_s);
  if (const Field c = root.child("seed"); c.defined()) s.seed = c.as_uint64();
  read_params(root.child("nominal"), s.nominal);
  s.plant = s.nominal;  // the true plant defaults to the nominal parameters
  read_params(root.child("plant"), s.plant);
  if (const Field c = root.child("initial_state"); c.defined()) {
    if (c.sequence_size() != kStateDim) {
      c.fail("expected 6 numbers [phi, p, theta, q, psi, r], got " + std::to_string(c.sequence_size()));
    }
    for (int i = 0; i < kStateDim; ++i)
      s.initial_state(i) = c.element(static_cast<std::size_t>(i)).as_number();
  }
  static const char* const angle_channels[3] = {"phi", "theta", "psi"};
  static const char* const torque_channels[3] = {"u1", "u2", "u3"};
  s.reference = read_vector_signal(root.child("reference"), angle_channels);
  s.disturbance = read_vector_signal(root.child("disturbance"), torque_channels);
  read_monte_carlo(root.child("monte_carlo"), s.monte_carlo);
  read_metrics(root.child("metrics"), s.duration_s, s.metrics);
  if (const Field c = root.child("paper_experiment"); c.defined())
    s.paper_experiment = c.as_choice({"E1", "E2", "E3", "E4"});

  const Field shared_pid = root.child("pid");
  const Field shared_mpc = root.child("mpc");
  // Check the shared blocks completely even when no controller of the scenario uses them.
  if (shared_pid.defined()) {
    PidConfig unused;
    read_pid(shared_pid, unused);
  }
  if (shared_mpc.defined()) {
    MpcConfig unused = mpc_preset(ControllerKind::do_afmpc);
    read_mpc(shared_mpc, unused, ControllerKind::do_afmpc, false);
  }
  const Field controllers = root.child("controllers");
  if (!controllers.defined())
    controllers.fail("missing required key (a list of pid, mpc, fuzzy-mpc, afmpc, do-afmpc)");
  for (std::size_t i = 0; i < controllers.sequence_size(); ++i) {
    s.controllers.push_back(
        read_controller(controllers.element(i), shared_pid, shared_mpc, parsed.controller_fields));
  }
  return parsed;
}

void validate_with_locations(const ParsedScenario& parsed, const Field& root) {
  try {
    parsed.scenario.validate();
    check_buildable(parsed.scenario);  // a design that fails numerically fails here, at its key
  } catch (const ParameterError& e) {
    std::vector<std::string> parts = split_key(e.field());
    // reference.theta... of a signal written as `all:` is at reference.all.
    if (parts.size() >= 2 && (parts[0] == "reference" || parts[0] == "disturbance") &&
        root.child(parts[0]).child("all").defined()) {
      parts[1] = "all";
    }
    // controllers[i].{pid,mpc}.rest: look the rest up in that controller's layered settings.
    if (parts.size() >= 3 && parts[0] == "controllers" && parts[1].front() == '[') {
      const std::size_t index = std::stoul(parts[1].substr(1, parts[1].size() - 2));
      const std::string suffix = " (controller '" + parsed.scenario.controllers[index].label + "')";
      if (parts[2] == "label") raise_at(root, parts, 0, e, "");
      // Settings all defaults (no pid/mpc block anywhere): at the entry, as a default value.
      if (!parsed.controller_fields[index].defined()) raise_at(root, parts, 0, e, suffix);
      raise_at(parsed.controller_fields[index], parts, 3, e, suffix);
    }
    // plant.* falls back to nominal.* when the plant block does not set the value.
    if (!parts.empty() && parts[0] == "plant" && !root.child("plant").defined()) {
      raise_at(root, parts, 0, e, " (the plant copies the nominal parameters)");
    }
    raise_at(root, parts, 0, e, "");
  }
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + text + ": expected KEY=VALUE, e.g. --set mpc.horizon.initial=12");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name,
                        const std::vector<Override>& overrides) {
  Source source{source_name, {}};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    detail::fail_file(source, "the file is empty; expected a scenario map");
  if (!root.IsMap()) detail::fail_file(source, "expected a map of scenario keys at the top level");
  for (const Override& o : overrides) {
    detail::apply_override(root, o);
    source.overridden_keys.insert(detail::normalise_key(o.key));
  }
  const Field root_field(source, root, "");
  ParsedScenario parsed = parse_root(root_field);
  validate_with_locations(parsed, root_field);
  return std::move(parsed.scenario);
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw ConfigError(file.string() + ": no such file");
  if (std::filesystem::is_directory(status))
    throw ConfigError(file.string() + ": is a directory, expected a scenario file");
  // stdio rather than an ifstream: a read error (EIO) must not look like the end of the file,
  // which `ostream << rdbuf()` reports the same way (a failing read passed as "the file is empty").
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw ConfigError(file.string() + ": cannot be read: " + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) text.append(buffer, got);
  if (std::ferror(in.get()) != 0)
    throw ConfigError(file.string() + ": cannot be read: " + std::strerror(errno));
  return parse_scenario(text, file.string(), overrides);
}

}  // namespace afmpc::io
