#pragma once
/// The allowed ranges of a scenario's own settings (docs/scenario-format.md gives each with its
/// reason): the timing, the attitude states a run starts from or is asked to reach, the signal
/// terms and the Monte Carlo scales. The structs a scenario holds (QuadrotorParams, MpcConfig,
/// PidConfig, MonteCarloConfig) check their own fields.
#include <numbers>
#include <string>

#include "afmpc/model/types.hpp"
#include "afmpc/sim/signal.hpp"

namespace afmpc::ranges {

/// ts [s]: below 0.1 ms (10 kHz) no attitude loop runs and a QP takes tens of us per sample;
/// above 1 s the paper's vehicle (29 rad/s^2 of authority) turns through its whole pitch range
/// between two samples.
inline constexpr double kMinSampleTime = 1e-4;
inline constexpr double kMaxSampleTime = 1.0;
/// Plant RK4 step [s]: below 1 us even a short run takes hours.
inline constexpr double kMinIntegrationStep = 1e-6;
/// Samples per run (duration_s / sample_time_s).
inline constexpr double kMaxSamples = 1e7;
/// |theta| < 1.5 rad: the Euler-angle model is singular at pi/2 (tan, 1/cos).
inline constexpr double kThetaLimit = 1.5;
/// |phi|, |psi| <= pi rad: every attitude has its roll and yaw in [-pi, pi].
inline constexpr double kAngleLimit = std::numbers::pi;
/// |p|, |q|, |r| <= 100 rad/s: three times the fastest quadrotors' rate limit (2000 deg/s).
inline constexpr double kRateLimit = 100.0;
/// |d(t)| <= 1e6 N m, like every parameter in SI units (model/quadrotor_params.hpp).
inline constexpr double kTorqueLimit = 1e6;
/// |phase| <= 2 pi rad: a phase is defined modulo 2 pi.
inline constexpr double kPhaseLimit = 2.0 * std::numbers::pi;

/// Throws ParameterError(field, ...) naming the first entry of `x` ([phi, p, theta, q, psi, r])
/// outside the limits above ("theta is 1.6").
void check_state(const std::string& field, const State& x);

/// Throws ParameterError(field, ...) unless every term of `signal` has finite numbers, a step
/// or gust time >= 0, a gust duration > 0, a phase within kPhaseLimit and a frequency in
/// [0, max_frequency_hz] (the Nyquist frequency of the sampling that sees the signal). Fields are
/// `field[i].<kind>.<key>`.
void check_terms(const std::string& field, const ScalarSignal& signal, double max_frequency_hz);

/// Throws ParameterError(field, ...) when reference channel `channel` (0 phi, 1 theta, 2 psi)
/// can leave its attitude limit anywhere in t0 <= t <= t1 (ScalarSignal::magnitude_bound).
void check_reference(const std::string& field, int channel, const ScalarSignal& signal, double t0, double t1);

}  // namespace afmpc::ranges
