#include "afmpc/cascade/attitude_p.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/control/attitude_quaternion.hpp"

namespace afmpc {
namespace {

AttitudeGains default_gains(double yaw_weight = Px4CascadeConfig{}.yaw_weight) {
  const Px4CascadeConfig c;
  AttitudeGains g;
  g.p_per_s = Eigen::Vector3d(c.roll_p, c.pitch_p, c.yaw_p);
  g.yaw_weight = yaw_weight;
  g.rate_max_rad_s = Eigen::Vector3d(c.roll_rate_max_rad_s, c.pitch_rate_max_rad_s, c.yaw_rate_max_rad_s);
  return g;
}

TEST(AttitudeError, OfAPureRollIsTwiceTheSineOfHalfTheAngleForEveryYawWeight) {
  for (double w : {0.0, 0.4, 1.0}) {
    for (double roll : {-1.0, -0.1, 0.02, 0.5}) {
      const Eigen::Vector3d e =
          attitude_error(quaternion_from_euler(0.2, 0, 0.3), quaternion_from_euler(0.2 + roll, 0, 0.3), w);
      EXPECT_NEAR(e(0), 2.0 * std::sin(roll / 2), 1e-15) << w << " " << roll;
      EXPECT_NEAR(e(1), 0.0, 1e-15);
      EXPECT_NEAR(e(2), 0.0, 1e-15);
    }
  }
}

TEST(AttitudeError, WithYawWeightOneIsTheFullQuaternionError) {
  const Eigen::Quaterniond q = quaternion_from_euler(0.1, -0.3, 0.7);
  const Eigen::Quaterniond qd = quaternion_from_euler(-0.4, 0.2, -1.9);
  const Eigen::Vector3d full = 2.0 * canonical(q.conjugate() * qd).vec();
  EXPECT_LT((attitude_error(q, qd, 1.0) - full).norm(), 1e-14);
}

TEST(AttitudeError, CorrectsTheFullTiltWhateverShareOfTheYawErrorIsKept) {
  // GIVEN level and heading north, a desired attitude rolled by 0.3 rad and yawed by 0.5 rad
  const double roll = 0.3, yaw = 0.5;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond qd = quaternion_from_euler(roll, 0, yaw);
  for (double w : {0.0, 0.2, 0.4, 0.7, 1.0}) {
    const Eigen::Vector3d e = attitude_error(q, qd, w);
    // THEN the tilt part (about horizontal axes) has the whole tilt angle for every weight
    EXPECT_NEAR(e.head<2>().norm(), 2.0 * std::sin(roll / 2), 1e-15) << w;
    // AND only the share w of the yaw error is kept, after the tilt (Brescianini et al. 2013)
    EXPECT_NEAR(e(2), 2.0 * std::cos(roll / 2) * std::sin(w * yaw / 2), 1e-15) << w;
  }
}

TEST(AttitudeP, RollRateSetpointOfACombinedErrorIsIndependentOfTheYawWeight) {
  // GIVEN a combined roll and yaw error of a few degrees from a tilted attitude
  const double roll = 0.02, yaw = 0.03;
  const Eigen::Quaterniond q = quaternion_from_euler(0.1, 0.05, -0.2);
  const Eigen::Quaterniond qd = quaternion_from_euler(0.1 + roll, 0.05, -0.2 + yaw);
  const Eigen::Vector3d reference = AttitudeP(default_gains(0.4)).rate_setpoint(q, qd);
  for (double w : {0.0, 0.4, 1.0}) {
    const Eigen::Vector3d w_sp = AttitudeP(default_gains(w)).rate_setpoint(q, qd);
    // THEN the tilt part has the same size for every weight (exactly)
    EXPECT_NEAR(w_sp.head<2>().norm(), reference.head<2>().norm(), 1e-15) << w;
    // AND the roll rate differs only by the second-order coupling of tilt and yaw (<= K roll yaw / 2)
    EXPECT_NEAR(w_sp(0), reference(0), 6.5 * roll * yaw / 2) << w;
  }
  // The yaw gain is compensated by the weight: MC_YAW_P is the effective small-error yaw gain
  // about body z (the Euler yaw error has the body-z share cos(phi) cos(theta)).
  EXPECT_NEAR(reference(2), 2.8 * yaw * std::cos(0.1) * std::cos(0.05), 2.8 * yaw * 0.05);
}

TEST(AttitudeP, ClampsEveryAxisToItsRateLimitAndReportsIt) {
  const AttitudeP law(default_gains());
  bool clamped = false;
  const Eigen::Vector3d w_sp =
      law.rate_setpoint(Eigen::Quaterniond::Identity(), quaternion_from_euler(1.0, -1.0, 2.0), 0.0, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_LE(std::abs(w_sp(0)), 220.0 * kDegToRad);
  EXPECT_LE(std::abs(w_sp(1)), 220.0 * kDegToRad);
  EXPECT_LE(std::abs(w_sp(2)), 200.0 * kDegToRad);
  // The roll error alone asks 6.5 * 2 sin(0.5) = 6.2 rad/s: some axis sits on its limit.
  EXPECT_DOUBLE_EQ((w_sp.cwiseAbs().cwiseQuotient(default_gains().rate_max_rad_s)).maxCoeff(), 1.0);
  (void)law.rate_setpoint(Eigen::Quaterniond::Identity(), quaternion_from_euler(0.01, 0, 0), 0.0, &clamped);
  EXPECT_FALSE(clamped);
}

TEST(AttitudeP, FeedsTheYawRateForwardAboutTheWorldVertical) {
  const AttitudeP law(default_gains());
  const Eigen::Quaterniond q = quaternion_from_euler(0.3, 0.0, 0.0);
  const Eigen::Vector3d w_sp = law.rate_setpoint(q, q, 0.5);
  // World z seen from a body rolled by 0.3 rad: (0, sin 0.3, cos 0.3).
  EXPECT_LT((w_sp - 0.5 * Eigen::Vector3d(0.0, std::sin(0.3), std::cos(0.3))).norm(), 1e-15);
}

TEST(AttitudeError, IsFiniteForOppositeThrustAxes) {
  const Eigen::Vector3d e =
      attitude_error(Eigen::Quaterniond::Identity(), quaternion_from_euler(std::numbers::pi, 0, 0), 0.4);
  EXPECT_TRUE(e.allFinite());
  EXPECT_NEAR(e.norm(), 2.0, 1e-12);  // a half turn: 2 sin(pi/2)
}

}  // namespace
}  // namespace afmpc
