#include "afmpc/model/rotor_mixer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "afmpc/model/input_bounds.hpp"

namespace afmpc {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

TEST(RotorMixer, TorqueMatrixIsThePapers) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const double kl = p.thrust_coefficient * p.arm_length_m, kd = p.drag_coefficient;
  Eigen::Matrix<double, 3, 4> expected;
  expected << 0, kl, 0, -kl, -kl, 0, kl, 0, kd, -kd, kd, -kd;
  EXPECT_EQ(RotorMixer(p).torque_matrix(), expected);
}

TEST(RotorMixer, SpeedsSquaredInvertsTorquesAndThrust) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const RotorMixer mixer(p);
  std::mt19937_64 rng(3);
  const double w_min2 = p.omega_min * p.omega_min, w_max2 = p.omega_max * p.omega_max;
  for (int trial = 0; trial < 1000; ++trial) {
    RotorSpeedsSquared w;
    for (int i = 0; i < 4; ++i) w(i) = uniform(rng, w_min2, w_max2);
    const RotorSpeedsSquared back = mixer.speeds_squared(mixer.torques(w), mixer.thrust(w));
    // Entries ~1e6 (rad/s)^2; the 4x4 inverse has condition ~1e2: 1e-9 relative is generous.
    EXPECT_LT((back - w).cwiseAbs().maxCoeff() / w_max2, 1e-9) << "trial " << trial;
  }
}

TEST(RotorMixer, TorquesOfSpeedsSquaredIsIdentityAtHoverThrust) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const RotorMixer mixer(p);
  const Input upper = input_bounds(p).upper;
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 1000; ++trial) {
    const Input u(uniform(rng, -upper(0), upper(0)), uniform(rng, -upper(1), upper(1)),
                  uniform(rng, -upper(2), upper(2)));
    const RotorSpeedsSquared w = mixer.speeds_squared(u);
    EXPECT_LT((mixer.torques(w) - u).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;
    EXPECT_NEAR(mixer.thrust(w), p.mass_kg * p.gravity, 1e-10);
  }
}

TEST(RotorMixer, HoverRotorSpeedSitsJustAboveTheMinimum) {
  // m g / (4 k_T) = 1.545 * 9.81 / (4 * 5.84e-6) = 648820.6 (rad/s)^2 -> omega = 805.49 rad/s.
  const QuadrotorParams p = QuadrotorParams::paper();
  const RotorMixer mixer(p);
  const RotorSpeedsSquared w = mixer.speeds_squared(Input::Zero());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::sqrt(w(i)), 805.49, 5e-3);
  EXPECT_TRUE(mixer.within_rotor_limits(w));
}

TEST(RotorMixer, RotorLimitCheckRejectsSpeedsOutsideTheRangeAndNegativeSquares) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const RotorMixer mixer(p);
  const double w_min2 = p.omega_min * p.omega_min, w_max2 = p.omega_max * p.omega_max;
  EXPECT_TRUE(mixer.within_rotor_limits(RotorSpeedsSquared(w_min2, w_max2, w_min2, w_max2)));
  EXPECT_FALSE(mixer.within_rotor_limits(RotorSpeedsSquared(w_min2 * 0.999, w_max2, w_min2, w_max2)));
  EXPECT_FALSE(mixer.within_rotor_limits(RotorSpeedsSquared(w_min2, w_max2 * 1.001, w_min2, w_max2)));
  EXPECT_FALSE(mixer.within_rotor_limits(RotorSpeedsSquared(w_min2, w_max2, -1.0, w_max2)));
  EXPECT_FALSE(mixer.within_rotor_limits(RotorSpeedsSquared(w_min2, w_max2, NAN, w_max2)));
}

TEST(RotorMixer, PapersTorqueBoundsAreNotAchievableAtHoverThrust) {
  // The paper's bounds k_T l (w_max^2 - w_min^2) assume one rotor at omega_max and its opposite at
  // omega_min. At the hover thrust m g every rotor sits at 805.49 rad/s, only 0.49 rad/s above
  // omega_min, so at hover thrust the achievable roll torque is
  //   2 k_T l (m g / (4 k_T) - w_min^2) = 2 * 1.4892e-6 * 795.6 = 2.37e-3 N m   (0.28 % of 0.83689)
  // and the achievable yaw torque 4 k_D (m g / (4 k_T) - w_min^2) = 3.7e-4 N m (0.28 % of 0.131277).
  const QuadrotorParams p = QuadrotorParams::paper();
  const RotorMixer mixer(p);
  const InputBounds bounds = input_bounds(p);
  const double w_hover = p.mass_kg * p.gravity / (4.0 * p.thrust_coefficient);
  const double margin = w_hover - p.omega_min * p.omega_min;
  const double roll_at_hover = 2.0 * p.thrust_coefficient * p.arm_length_m * margin;
  const double yaw_at_hover = 4.0 * p.drag_coefficient * margin;
  EXPECT_NEAR(roll_at_hover, 2.37e-3, 1e-5);

  for (int axis = 0; axis < 3; ++axis) {
    Input u = Input::Zero();
    u(axis) = bounds.upper(axis);
    EXPECT_FALSE(mixer.within_rotor_limits(mixer.speeds_squared(u))) << "axis " << axis;
    u(axis) = -bounds.upper(axis);
    EXPECT_FALSE(mixer.within_rotor_limits(mixer.speeds_squared(u))) << "axis " << axis;
  }
  const double limit[3] = {roll_at_hover, roll_at_hover, yaw_at_hover};
  for (int axis = 0; axis < 3; ++axis) {
    Input u = Input::Zero();
    u(axis) = 0.99 * limit[axis];
    EXPECT_TRUE(mixer.within_rotor_limits(mixer.speeds_squared(u))) << "axis " << axis;
    u(axis) = 1.01 * limit[axis];
    EXPECT_FALSE(mixer.within_rotor_limits(mixer.speeds_squared(u))) << "axis " << axis;
  }

  // The bound itself is achievable, but only at a larger collective thrust: roll at the bound with
  // w = (m, w_max^2, m, w_min^2), m = (w_max^2 + w_min^2)/2, i.e. thrust 2 k_T (w_max^2 + w_min^2) = 21.7 N
  // (1.43 m g).
  const double w_min2 = p.omega_min * p.omega_min, w_max2 = p.omega_max * p.omega_max;
  const double mid = 0.5 * (w_max2 + w_min2);
  const RotorSpeedsSquared w(mid, w_max2, mid, w_min2);
  EXPECT_TRUE(mixer.within_rotor_limits(w));
  EXPECT_NEAR(mixer.torques(w)(0), bounds.upper(0), 1e-12);
  EXPECT_NEAR(mixer.thrust(w), 21.70, 5e-3);
}

}  // namespace
}  // namespace afmpc
