#include "afmpc/sim/ranges.hpp"

#include <cmath>
#include <string>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc::ranges {
namespace {

struct StateLimit {
  const char* name;
  double limit;
  bool strict;  // |x| < limit rather than <=
  const char* allowed;
};

// In the order of State: [phi, p, theta, q, psi, r].
const StateLimit kStateLimits[kStateDim] = {
    {"phi", kAngleLimit, false, "|phi| <= pi rad (every roll angle has a value in [-pi, pi])"},
    {"p", kRateLimit, false, "|p| <= 100 rad/s (3 x the fastest quadrotors' rate limit)"},
    {"theta", kThetaLimit, true, "|theta| < 1.5 rad (the Euler-angle model is singular at pi/2)"},
    {"q", kRateLimit, false, "|q| <= 100 rad/s (3 x the fastest quadrotors' rate limit)"},
    {"psi", kAngleLimit, false, "|psi| <= pi rad (every yaw angle has a value in [-pi, pi])"},
    {"r", kRateLimit, false, "|r| <= 100 rad/s (3 x the fastest quadrotors' rate limit)"},
};

bool within(const StateLimit& l, double value) {
  return l.strict ? std::abs(value) < l.limit : std::abs(value) <= l.limit;
}

void check_finite(const std::string& field, double value) {
  if (!std::isfinite(value)) throw ParameterError(field, "finite numbers", "got " + format_number(value));
}

}  // namespace

void check_state(const std::string& field, const State& x) {
  for (int i = 0; i < kStateDim; ++i) {
    if (!std::isfinite(x(i))) {
      throw ParameterError(field, "finite numbers",
                           "entry " + std::to_string(i) + " is " + format_number(x(i)));
    }
  }
  for (int i = 0; i < kStateDim; ++i) {
    const StateLimit& l = kStateLimits[i];
    if (!within(l, x(i)))
      throw ParameterError(field, l.allowed, std::string(l.name) + " is " + format_number(x(i)));
  }
}

void check_terms(const std::string& field, const ScalarSignal& signal, double max_frequency_hz) {
  for (std::size_t i = 0; i < signal.terms.size(); ++i) {
    const SignalTerm& t = signal.terms[i];
    const std::string term = field + "[" + std::to_string(i) + "]";
    for (double v :
         {t.value, t.before, t.time_s, t.amplitude, t.frequency_hz, t.phase_rad, t.offset, t.duration_s})
      check_finite(term, v);
    const bool gust = t.kind == SignalTerm::Kind::gust;
    if ((t.kind == SignalTerm::Kind::step || gust) && t.time_s < 0.0) {
      throw ParameterError(term + (gust ? ".gust.time_s" : ".step.time_s"), ">= 0 s (a run starts at t = 0)",
                           "got " + format_number(t.time_s));
    }
    if (gust && !(t.duration_s > 0.0)) {  // the shape divides by the duration
      throw ParameterError(term + ".gust.duration_s", "> 0 s", "got " + format_number(t.duration_s));
    }
    if (t.kind != SignalTerm::Kind::sine) continue;
    if (t.frequency_hz < 0.0) {
      throw ParameterError(term + ".sine.frequency_hz", ">= 0", "got " + format_number(t.frequency_hz));
    }
    if (t.frequency_hz > max_frequency_hz) {
      throw ParameterError(
          term + ".sine.frequency_hz",
          "<= " + format_number(max_frequency_hz) + " Hz (the Nyquist frequency of its sampling)",
          "got " + format_number(t.frequency_hz));
    }
    if (!(std::abs(t.phase_rad) <= kPhaseLimit)) {
      throw ParameterError(term + ".sine.phase_rad", "|phase| <= 2 pi rad (a phase is defined modulo 2 pi)",
                           "got " + format_number(t.phase_rad));
    }
  }
}

void check_reference(const std::string& field, int channel, const ScalarSignal& signal, double t0,
                     double t1) {
  const StateLimit& l = kStateLimits[2 * channel];  // phi, theta, psi are the even entries
  const double bound = signal.magnitude_bound(t0, t1);
  if (!within(l, bound))
    throw ParameterError(field, l.allowed, std::string(l.name) + " can reach " + format_number(bound));
}

}  // namespace afmpc::ranges
