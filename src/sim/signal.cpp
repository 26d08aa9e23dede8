#include "afmpc/sim/signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace afmpc {

double SignalTerm::evaluate(double t) const {
  switch (kind) {
    case Kind::constant:
      return value;
    case Kind::step:
      return t >= time_s ? value : before;
    case Kind::sine:
      return amplitude * std::sin(2.0 * std::numbers::pi * frequency_hz * t + phase_rad) + offset;
    case Kind::gust:
      if (t < time_s || t > time_s + duration_s) return 0.0;
      return 0.5 * amplitude * (1.0 - std::cos(2.0 * std::numbers::pi * (t - time_s) / duration_s));
  }
  return 0.0;
}

namespace {

/// The largest and smallest sin(x) over x0 <= x <= x1.
std::pair<double, double> sine_extremes(double x0, double x1) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const auto reaches = [&](double peak) {  // some peak + 2 pi k lies in [x0, x1]
    const double k = std::ceil((x0 - peak) / kTwoPi);
    return peak + kTwoPi * k <= x1;
  };
  if (!(x1 - x0 < kTwoPi)) return {1.0, -1.0};
  const double high = reaches(std::numbers::pi / 2.0) ? 1.0 : std::max(std::sin(x0), std::sin(x1));
  const double low = reaches(-std::numbers::pi / 2.0) ? -1.0 : std::min(std::sin(x0), std::sin(x1));
  return {high, low};
}

/// The largest |s(t)| of a gust over [t0, t1]: s rises on [start, start + T/2] and falls on
/// [start + T/2, start + T], so it is |amplitude| when the middle is inside, else the larger end.
double gust_magnitude(const SignalTerm& gust, double t0, double t1) {
  const double a = std::max(t0, gust.time_s);
  const double b = std::min(t1, gust.time_s + gust.duration_s);
  if (a > b) return 0.0;
  const double middle = gust.time_s + 0.5 * gust.duration_s;
  if (a <= middle && middle <= b) return std::abs(gust.amplitude);
  return std::max(std::abs(gust.evaluate(a)), std::abs(gust.evaluate(b)));
}

}  // namespace

double SignalTerm::largest_magnitude(double t0, double t1) const {
  switch (kind) {
    case Kind::constant:
      return std::abs(value);
    case Kind::step: {
      const double after = time_s <= t1 ? std::abs(value) : 0.0;
      const double earlier = time_s > t0 ? std::abs(before) : 0.0;
      return std::max(after, earlier);
    }
    case Kind::sine: {
      const double w = 2.0 * std::numbers::pi * frequency_hz;
      const auto [high, low] = sine_extremes(w * t0 + phase_rad, w * t1 + phase_rad);
      return std::max(std::abs(amplitude * high + offset), std::abs(amplitude * low + offset));
    }
    case Kind::gust:
      return gust_magnitude(*this, t0, t1);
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

SignalTerm SignalTerm::gust_term(double amplitude, double time_s, double duration_s) {
  return SignalTerm{.kind = Kind::gust, .time_s = time_s, .amplitude = amplitude, .duration_s = duration_s};
}

double ScalarSignal::evaluate(double t) const {
  double sum = 0.0;
  for (const SignalTerm& term : terms) sum += term.evaluate(t);
  return sum;
}

double ScalarSignal::magnitude_bound(double t0, double t1) const {
  double sum = 0.0;
  for (const SignalTerm& term : terms) sum += term.largest_magnitude(t0, t1);
  return sum;
}

Eigen::Vector3d VectorSignal::evaluate(double t) const {
  return {channels[0].evaluate(t), channels[1].evaluate(t), channels[2].evaluate(t)};
}

}  // namespace afmpc
