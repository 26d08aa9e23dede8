// Settings in physical units (MpcTiming, ObserverConfig::time_constant_s, resolve_timing): one
// configuration gives the same durations at any sample time, and a duration that is not a whole
// number of steps is refused with the nearest valid values.
#include "afmpc/mpc/mpc_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_config.hpp"

namespace afmpc {
namespace {

MpcConfig flight_like() {
  MpcConfig c;
  c.timing.prediction_step_s = 0.04;
  c.timing.prediction_horizon_s = 0.8;
  c.timing.horizon_min_s = 0.4;
  c.timing.horizon_max_s = 0.8;
  c.timing.control_horizon_s = 0.12;
  c.observer = ObserverConfig{};
  c.observer->time_constant_s = 0.2;
  return c;
}

std::string error_of(const MpcConfig& c, double ts) {
  try {
    (void)resolve_timing(c, ts);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(MpcTiming, TheSameDurationsGiveTheSameStepsAtEveryRate) {
  for (const auto& [ts, m] : {std::pair{0.004, 10}, std::pair{0.002, 20}, std::pair{0.001, 40}}) {
    const MpcConfig r = resolve_timing(flight_like(), ts);
    EXPECT_EQ(r.prediction_step_samples, m) << ts;
    EXPECT_EQ(r.horizon.initial, 20) << ts;
    EXPECT_EQ(r.horizon.minimum, 10) << ts;
    EXPECT_EQ(r.horizon.maximum, 20) << ts;
    EXPECT_EQ(r.control_horizon, 3) << ts;
    EXPECT_FALSE(r.timing.any());
    EXPECT_FALSE(r.observer->time_constant_s.has_value());
    // Lambda per sample: after 1 s the error has decayed by exp(-1 / tau) at every rate.
    EXPECT_NEAR(std::pow(r.observer->lambda(0), 1.0 / ts), std::exp(-1.0 / 0.2), 1e-12) << ts;
    EXPECT_EQ(r.observer->lambda(0), std::exp(-ts / 0.2));
    EXPECT_EQ(r.observer->lambda(2), r.observer->lambda(0));
  }
}

TEST(MpcTiming, AConfigurationInSamplesIsUnchanged) {
  MpcConfig c;
  c.control_horizon = 4;
  c.horizon.initial = 7;
  const MpcConfig r = resolve_timing(c, 0.2);
  EXPECT_EQ(r.prediction_step_samples, 1);
  EXPECT_EQ(r.control_horizon, 4);
  EXPECT_EQ(r.horizon.initial, 7);
}

TEST(MpcTiming, DurationsThatAreNotWholeStepsAreRefusedWithTheNearestValidOnes) {
  MpcConfig c = flight_like();
  c.timing.prediction_step_s = 0.0041;
  EXPECT_EQ(
      error_of(c, 0.004),
      "timing.prediction_step_s: got 0.0041 s (1.025 ts) (allowed: an integer multiple of ts = 0.004 s, "
      "e.g. 0.004 or 0.008)");
  c = flight_like();
  c.timing.horizon_min_s = 0.1;
  EXPECT_EQ(
      error_of(c, 0.004),
      "timing.horizon_min_s: got 0.1 s (2.5 Tp) (allowed: an integer multiple of Tp = 0.04 s, e.g. 0.08 or "
      "0.12)");
  c = flight_like();
  c.timing.prediction_step_s = 0.002;  // shorter than ts
  EXPECT_EQ(
      error_of(c, 0.004),
      "timing.prediction_step_s: got 0.002 s (0.5 ts) (allowed: an integer multiple of ts = 0.004 s, e.g. "
      "0.004 or 0.008)");
  c = flight_like();
  c.timing.control_horizon_s = -1.0;
  EXPECT_EQ(error_of(c, 0.004), "timing.control_horizon_s: got -1 (allowed: > 0 and finite [s])");
  // The resolved counts meet the counts' own ranges: Nc = 0.8 / 0.04 = 20 > 16.
  c = flight_like();
  c.timing.control_horizon_s = 0.8;
  EXPECT_EQ(error_of(c, 0.004), "control_horizon: got 20 (allowed: 1 .. 16 (QP solver capacity))");
}

TEST(MpcTiming, AnObserverTimeConstantMustBePositive) {
  MpcConfig c = flight_like();
  c.observer->time_constant_s = 0.0;
  try {
    c.validate();
    FAIL() << "accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(std::string(e.what()), "observer.time_constant_s: got 0 (allowed: > 0 and finite [s])");
  }
}

}  // namespace
}  // namespace afmpc
