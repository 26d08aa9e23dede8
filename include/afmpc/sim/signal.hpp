#pragma once
/// Reference and disturbance signals of a scenario: sums of constant, step, sine and 1-cos gust terms.
#include <array>
#include <vector>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// One additive term of a scalar signal s(t).
struct SignalTerm {
  enum class Kind { constant, step, sine, gust };
  Kind kind = Kind::constant;
  double value = 0.0;      ///< constant: s = value;  step: s = value for t >= time_s
  double before = 0.0;     ///< step: s = before for t < time_s
  double time_s = 0.0;     ///< step: switching time [s];  gust: start time [s]
  double amplitude = 0.0;  ///< sine: s = amplitude sin(2 pi frequency_hz t + phase_rad) + offset;  gust: peak
  double frequency_hz = 0.0;  ///< sine [Hz]
  double phase_rad = 0.0;     ///< sine [rad]
  double offset = 0.0;        ///< sine
  double duration_s = 0.0;    ///< gust: length of the 1-cos pulse [s] (> 0 for a gust)

  [[nodiscard]] double evaluate(double t) const;
  /// The largest |s(t)| over t0 <= t <= t1 (exact: a step counts `before` only when it switches
  /// after t0 and `value` only when it switches by t1; a sine's extremes inside the interval; a
  /// gust's |amplitude| when its middle lies inside, else |s| at the ends of the part of the
  /// interval inside the pulse, 0 when none is).
  [[nodiscard]] double largest_magnitude(double t0, double t1) const;

  /// s = value.
  static SignalTerm constant_term(double value);
  /// s = before for t < time_s, value for t >= time_s.
  static SignalTerm step_term(double time_s, double value, double before = 0.0);
  /// s = amplitude sin(2 pi frequency_hz t + phase_rad) + offset.
  static SignalTerm sine_term(double amplitude, double frequency_hz, double phase_rad = 0.0,
                              double offset = 0.0);
  /// The discrete gust of MIL-F-8785C (the "1 - cosine" shape), with T = duration_s > 0:
  ///   s(t) = amplitude / 2 (1 - cos(2 pi (t - time_s) / T))   for time_s <= t <= time_s + T,
  ///   s(t) = 0                                                otherwise.
  /// It rises from 0 at time_s to `amplitude` at time_s + T/2 and falls back to 0 at time_s + T,
  /// continuous with a continuous first derivative. As a torque, amplitude is in [N m].
  static SignalTerm gust_term(double amplitude, double time_s, double duration_s);
};

/// s(t) = sum of its terms (0 when empty).
struct ScalarSignal {
  std::vector<SignalTerm> terms;
  [[nodiscard]] double evaluate(double t) const;
  /// A bound of |s(t)| over t0 <= t <= t1: the sum of its terms' largest magnitudes (exact for one
  /// term; for several, what they reach if their extremes coincide).
  [[nodiscard]] double magnitude_bound(double t0, double t1) const;
};

/// Three channels: (phi, theta, psi) for references [rad], (u1, u2, u3) for torques [N m].
struct VectorSignal {
  std::array<ScalarSignal, 3> channels;
  [[nodiscard]] Eigen::Vector3d evaluate(double t) const;
};

}  // namespace afmpc
