// The 1-cos discrete gust term of sim/signal: its analytic shape, its exact largest magnitude over
// intervals that cut it, and the range check of its fields.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/ranges.hpp"
#include "afmpc/sim/signal.hpp"

namespace afmpc {
namespace {

constexpr double kAmplitude = 0.3;  // [N m]
constexpr double kStart = 2.0;      // [s]
constexpr double kDuration = 0.8;   // [s]

SignalTerm gust() { return SignalTerm::gust_term(kAmplitude, kStart, kDuration); }

TEST(GustTerm, IsZeroAtItsEndsAndOutsideAndPeaksAtMidDuration) {
  const SignalTerm g = gust();
  EXPECT_EQ(g.evaluate(kStart), 0.0);                       // 1 - cos(0) = 0 exactly
  EXPECT_NEAR(g.evaluate(kStart + kDuration), 0.0, 1e-15);  // 1 - cos(2 pi (1 + rounding))
  EXPECT_DOUBLE_EQ(g.evaluate(kStart + 0.5 * kDuration), kAmplitude);
  for (double t : {0.0, 1.0, kStart - 1e-9, kStart + kDuration + 1e-9, 10.0, -3.0})
    EXPECT_EQ(g.evaluate(t), 0.0) << "t = " << t;
}

TEST(GustTerm, FollowsTheOneMinusCosineShapeInside) {
  // s(start + f T) = A/2 (1 - cos(2 pi f)): A/2 at a quarter and at three quarters of the pulse,
  // A (2 - sqrt 2)/4 at an eighth; symmetric about the middle.
  const SignalTerm g = gust();
  EXPECT_NEAR(g.evaluate(kStart + 0.25 * kDuration), 0.5 * kAmplitude, 1e-15);
  EXPECT_NEAR(g.evaluate(kStart + 0.75 * kDuration), 0.5 * kAmplitude, 1e-15);
  EXPECT_NEAR(g.evaluate(kStart + 0.125 * kDuration), kAmplitude * (2.0 - std::numbers::sqrt2) / 4.0, 1e-15);
  for (double f = 0.0; f <= 0.5; f += 0.05) {
    EXPECT_NEAR(g.evaluate(kStart + f * kDuration), g.evaluate(kStart + (1.0 - f) * kDuration), 1e-14)
        << "f = " << f;
  }
}

TEST(GustTerm, LargestMagnitudeIsExactOnIntervalsCuttingTheGust) {
  const SignalTerm g = gust();
  const double mid = kStart + 0.5 * kDuration;
  const double quarter = kStart + 0.25 * kDuration;
  const double three_quarters = kStart + 0.75 * kDuration;
  EXPECT_EQ(g.largest_magnitude(0.0, kStart), 0.0);                                 // ends where it starts
  EXPECT_EQ(g.largest_magnitude(kStart + kDuration + 0.1, 20.0), 0.0);              // after it
  EXPECT_EQ(g.largest_magnitude(0.0, 20.0), kAmplitude);                            // the whole gust
  EXPECT_EQ(g.largest_magnitude(mid, mid), kAmplitude);                             // only the middle
  EXPECT_EQ(g.largest_magnitude(quarter, three_quarters), kAmplitude);              // contains the middle
  EXPECT_EQ(g.largest_magnitude(0.0, quarter), g.evaluate(quarter));                // rising part: its end
  EXPECT_EQ(g.largest_magnitude(three_quarters, 9.0), g.evaluate(three_quarters));  // falling: its start
  EXPECT_EQ(g.largest_magnitude(kStart + 0.1, quarter), g.evaluate(quarter));
  EXPECT_NEAR(g.largest_magnitude(0.0, quarter), 0.5 * kAmplitude, 1e-15);
  // Across the middle from one side, the larger end counts when the middle is outside.
  EXPECT_EQ(g.largest_magnitude(mid + 0.01, mid + 0.3), g.evaluate(mid + 0.01));
}

TEST(GustTerm, LargestMagnitudeOfANegativeGustIsItsAbsoluteValue) {
  const SignalTerm g = SignalTerm::gust_term(-kAmplitude, kStart, kDuration);
  EXPECT_EQ(g.largest_magnitude(0.0, 20.0), kAmplitude);
  EXPECT_DOUBLE_EQ(g.evaluate(kStart + 0.5 * kDuration), -kAmplitude);
  EXPECT_NEAR(g.largest_magnitude(0.0, kStart + 0.25 * kDuration), 0.5 * kAmplitude, 1e-15);
}

TEST(GustTerm, LargestMagnitudeBoundsADenseSampling) {
  // Over many sub-intervals, no sample of s exceeds the reported magnitude, and the reported
  // magnitude is reached by a sample within the shape's change over one sampling step.
  const SignalTerm g = gust();
  const double dt = 1e-4;
  for (double t0 = 1.9; t0 < 3.0; t0 += 0.037) {
    const double t1 = t0 + 0.21;
    const double bound = g.largest_magnitude(t0, t1);
    double sampled = 0.0;
    for (double t = t0; t <= t1; t += dt) sampled = std::max(sampled, std::abs(g.evaluate(t)));
    sampled = std::max(sampled, std::abs(g.evaluate(t1)));
    EXPECT_LE(sampled, bound + 1e-15) << "t0 = " << t0;
    // |s'| <= pi A / T, so a sample lies within pi A dt / T of the supremum.
    EXPECT_GE(sampled, bound - std::numbers::pi * kAmplitude * dt / kDuration) << "t0 = " << t0;
  }
}

TEST(GustTerm, RangeCheckNamesANonPositiveDurationAndANegativeStart) {
  ScalarSignal s;
  s.terms = {SignalTerm::constant_term(0.1), SignalTerm::gust_term(0.2, 1.0, 0.0)};
  try {
    ranges::check_terms("disturbance.u1", s, 500.0);
    FAIL() << "a zero duration was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "disturbance.u1[1].gust.duration_s");
  }
  s.terms[1] = SignalTerm::gust_term(0.2, -1.0, 0.5);
  try {
    ranges::check_terms("disturbance.u1", s, 500.0);
    FAIL() << "a negative start was accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "disturbance.u1[1].gust.time_s");
  }
  s.terms[1] = gust();
  EXPECT_NO_THROW(ranges::check_terms("disturbance.u1", s, 500.0));
}

TEST(GustTerm, LeavesTheOtherTermsAsTheyWere) {
  // A gust in a sum adds only inside its pulse.
  ScalarSignal s;
  s.terms = {SignalTerm::sine_term(0.1, 0.5), gust()};
  const SignalTerm sine = SignalTerm::sine_term(0.1, 0.5);
  EXPECT_EQ(s.evaluate(1.0), sine.evaluate(1.0));
  EXPECT_EQ(s.evaluate(kStart + 0.5 * kDuration),
            sine.evaluate(kStart + 0.5 * kDuration) + gust().evaluate(kStart + 0.5 * kDuration));
  EXPECT_EQ(s.magnitude_bound(0.0, 20.0), 0.1 + kAmplitude);
}

}  // namespace
}  // namespace afmpc
