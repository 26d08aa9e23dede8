// The `reference` and `disturbance` signal maps: per channel (or `all:`) a number, one term or
// a list of terms that are summed.
#include <string>

#include "block_readers.hpp"

namespace afmpc::io::detail {
namespace {

SignalTerm read_constant(const Field& f) {
  SignalTerm term;
  term.kind = SignalTerm::Kind::constant;
  term.value = f.as_number();
  return term;
}

SignalTerm read_step(const Field& f) {
  SignalTerm term;
  term.kind = SignalTerm::Kind::step;
  f.expect_map({"time_s", "value", "before"});
  f.require_keys({"value"});
  f.read_number("time_s", term.time_s);
  f.read_number("value", term.value);
  f.read_number("before", term.before);
  return term;
}

SignalTerm read_sine(const Field& f) {
  SignalTerm term;
  term.kind = SignalTerm::Kind::sine;
  f.expect_map({"amplitude", "frequency_hz", "phase_rad", "offset"});
  f.require_keys({"amplitude", "frequency_hz"});
  f.read_number("amplitude", term.amplitude);
  f.read_number("frequency_hz", term.frequency_hz);
  f.read_number("phase_rad", term.phase_rad);
  f.read_number("offset", term.offset);
  return term;
}

/// The 1-cos gust A/2 (1 - cos(2 pi (t - t0)/T)) on [t0, t0 + T] (sim/signal.hpp).
SignalTerm read_gust(const Field& f) {
  f.expect_map({"amplitude", "time_s", "duration_s"});
  f.require_keys({"amplitude", "time_s", "duration_s"});
  SignalTerm term;
  term.kind = SignalTerm::Kind::gust;
  f.read_number("amplitude", term.amplitude);
  f.read_number("time_s", term.time_s);
  f.read_number("duration_s", term.duration_s);
  return term;
}

/// The kinds of a signal term: the key that names one (`{sine: {...}}`) and its reader. A new
/// kind is a reader above and a row here.
struct TermKind {
  const char* key;
  SignalTerm (*read)(const Field& settings);
};
constexpr TermKind kTermKinds[] = {
    {"constant", read_constant}, {"step", read_step}, {"sine", read_sine}, {"gust", read_gust}};

SignalTerm read_term(const Field& f) {
  if (f.is_scalar()) return read_constant(f);
  std::vector<std::string> keys;
  for (const TermKind& kind : kTermKinds) keys.emplace_back(kind.key);
  f.expect_map(keys);
  if (f.keys().size() != 1) f.fail("a signal term has exactly one of the keys " + join(keys));
  for (const TermKind& kind : kTermKinds) {
    if (const Field settings = f.child(kind.key); settings.defined()) return kind.read(settings);
  }
  return read_constant(f);  // not reached: expect_map allows only the kinds' keys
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

}  // namespace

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

void read_signals(const Field& root, ScenarioDraft& draft) {
  static const char* const angle_channels[3] = {"phi", "theta", "psi"};
  static const char* const torque_channels[3] = {"u1", "u2", "u3"};
  draft.scenario.reference = read_vector_signal(root.child("reference"), angle_channels);
  draft.scenario.disturbance = read_vector_signal(root.child("disturbance"), torque_channels);
}

}  // namespace afmpc::io::detail
