#include "afmpc/sim/signal.hpp"

#include <cmath>
#include <numbers>

namespace afmpc {

double SignalTerm::evaluate(double t) const {
  switch (kind) {
    case Kind::constant:
      return value;
    case Kind::step:
      return t >= time_s ? value : before;
    case Kind::sine:
      return amplitude * std::sin(2.0 * std::numbers::pi * frequency_hz * t + phase_rad) + offset;
  }
  return 0.0;
}

SignalTerm SignalTerm::constant_term(double value) {
  SignalTerm t;
  t.kind = Kind::constant;
  t.value = value;
  return t;
}

SignalTerm SignalTerm::step_term(double time_s, double value, double before) {
  SignalTerm t;
  t.kind = Kind::step;
  t.time_s = time_s;
  t.value = value;
  t.before = before;
  return t;
}

SignalTerm SignalTerm::sine_term(double amplitude, double frequency_hz, double phase_rad, double offset) {
  SignalTerm t;
  t.kind = Kind::sine;
  t.amplitude = amplitude;
  t.frequency_hz = frequency_hz;
  t.phase_rad = phase_rad;
  t.offset = offset;
  return t;
}

double ScalarSignal::evaluate(double t) const {
  double sum = 0.0;
  for (const SignalTerm& term : terms) sum += term.evaluate(t);
  return sum;
}

Eigen::Vector3d VectorSignal::evaluate(double t) const {
  return {channels[0].evaluate(t), channels[1].evaluate(t), channels[2].evaluate(t)};
}

}  // namespace afmpc
