#include "afmpc/control/attitude_quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

namespace afmpc {
namespace {

constexpr double kPi = std::numbers::pi;

/// Distance between two rotations as quaternions, up to the sign ambiguity q ~ -q.
double rotation_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

/// Uniform double in [-1, 1) from the top 53 bits of mt19937_64 (platform independent).
double uniform_symmetric(std::mt19937_64& rng) {
  return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0;
}

/// A uniformly distributed unit quaternion: rejection sampling in the 4-ball, then normalised.
Eigen::Quaterniond random_unit_quaternion(std::mt19937_64& rng) {
  for (;;) {
    const Eigen::Vector4d v(uniform_symmetric(rng), uniform_symmetric(rng), uniform_symmetric(rng),
                            uniform_symmetric(rng));
    const double n = v.norm();
    if (n > 0.1 && n <= 1.0) return Eigen::Quaterniond(v(0) / n, v(1) / n, v(2) / n, v(3) / n);
  }
}

TEST(QuaternionFromEuler, IsTheProductOfTheThreeElementaryRotationsZyx) {
  for (double phi = -3.0; phi <= 3.0; phi += 0.75) {
    for (double theta = -1.5; theta <= 1.5; theta += 0.5) {
      for (double psi = -3.0; psi <= 3.0; psi += 0.75) {
        const Eigen::Quaterniond expected = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                            Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
        const Eigen::Quaterniond q = quaternion_from_euler(phi, theta, psi);
        EXPECT_LT(rotation_distance(q, expected), 1e-15) << phi << " " << theta << " " << psi;
        EXPECT_NEAR(q.norm(), 1.0, 1e-15);
      }
    }
  }
}

TEST(QuaternionFromEuler, KnownRotationsMoveTheBodyAxesAsFrdInNed) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  // Positive roll puts the right wing (body y) down (world +z in NED).
  EXPECT_LT((quaternion_from_euler(kPi / 2, 0, 0) * y - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Positive pitch raises the nose: body x goes to world -z (up).
  EXPECT_LT((quaternion_from_euler(0, kPi / 2, 0) * x + Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // Positive yaw turns the nose from north (world x) to east (world y).
  EXPECT_LT((quaternion_from_euler(0, 0, kPi / 2) * x - y).norm(), 1e-15);
  // Half-angle components of a pure roll.
  const Eigen::Quaterniond roll = quaternion_from_euler(0.4, 0, 0);
  EXPECT_DOUBLE_EQ(roll.w(), std::cos(0.2));
  EXPECT_DOUBLE_EQ(roll.x(), std::sin(0.2));
}

TEST(EulerFromQuaternion, RoundTripsEulerAnglesAwayFromTheSingularity) {
  // |theta| <= 1.5 rad: the extraction's conditioning 1/cos(theta) <= 14.2.
  for (double phi = -3.1; phi <= 3.1; phi += 0.31) {
    for (double theta = -1.5; theta <= 1.5; theta += 0.25) {
      for (double psi = -3.1; psi <= 3.1; psi += 0.31) {
        const Output back = euler_from_quaternion(quaternion_from_euler(phi, theta, psi));
        EXPECT_NEAR(back(0), phi, 1e-13) << phi << " " << theta << " " << psi;
        EXPECT_NEAR(back(1), theta, 1e-13) << phi << " " << theta << " " << psi;
        EXPECT_NEAR(back(2), psi, 1e-13) << phi << " " << theta << " " << psi;
      }
    }
  }
}

TEST(EulerFromQuaternion, RoundTripsRandomUnitQuaternionsUpToSign) {
  std::mt19937_64 rng(20261214);
  for (int trial = 0; trial < 10000; ++trial) {
    const Eigen::Quaterniond q = random_unit_quaternion(rng);
    const Output e = euler_from_quaternion(q);
    EXPECT_LE(std::abs(e(0)), kPi);
    EXPECT_LE(std::abs(e(1)), kPi / 2);
    EXPECT_LE(std::abs(e(2)), kPi);
    // The error of the angles grows as 1/cos(theta); random draws stay far from it in practice.
    const double tolerance = 1e-14 / std::max(euler_singularity_measure(q), 1e-3);
    EXPECT_LT(rotation_distance(quaternion_from_euler(e), q), std::max(tolerance, 1e-14)) << trial;
  }
}

TEST(EulerFromQuaternion, GivesBitwiseTheSameAnglesForQAndMinusQ) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Quaterniond q = random_unit_quaternion(rng);
    const Eigen::Quaterniond minus(-q.w(), -q.x(), -q.y(), -q.z());
    const Output a = euler_from_quaternion(q), b = euler_from_quaternion(minus);
    EXPECT_EQ(a(0), b(0));
    EXPECT_EQ(a(1), b(1));
    EXPECT_EQ(a(2), b(2));
  }
}

TEST(EulerFromQuaternion, NormalisesANonUnitQuaternion) {
  const Eigen::Quaterniond q = quaternion_from_euler(0.3, -0.2, 1.1);
  const Eigen::Quaterniond scaled(3.0 * q.w(), 3.0 * q.x(), 3.0 * q.y(), 3.0 * q.z());
  EXPECT_LT((euler_from_quaternion(scaled) - Output(0.3, -0.2, 1.1)).norm(), 1e-14);
}

TEST(EulerFromQuaternion, AtGimbalLockPutsTheVerticalRotationIntoYawWithZeroRoll) {
  for (double phi : {-2.0, -0.5, 0.0, 0.7, 2.5}) {
    for (double psi : {-2.5, -0.3, 0.0, 1.0, 3.0}) {
      for (double sign : {1.0, -1.0}) {
        const Eigen::Quaterniond q = quaternion_from_euler(phi, sign * kPi / 2, psi);
        const Output e = euler_from_quaternion(q);
        EXPECT_EQ(e(0), 0.0);
        EXPECT_EQ(e(1), sign * kPi / 2);
        // theta = pi/2: only psi - phi is defined; theta = -pi/2: only psi + phi.
        const double expected_psi = std::remainder(psi - sign * phi, 2.0 * kPi);
        EXPECT_NEAR(std::remainder(e(2) - expected_psi, 2.0 * kPi), 0.0, 1e-12) << phi << " " << psi;
        EXPECT_LT(rotation_distance(quaternion_from_euler(e), q), 1e-12) << phi << " " << psi;
        EXPECT_LT(euler_singularity_measure(q), 1e-15);
        EXPECT_TRUE(near_euler_singularity(q));
      }
    }
  }
}

TEST(EulerFromQuaternion, IsNanForAZeroOrNonFiniteQuaternion) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(euler_from_quaternion(Eigen::Quaterniond(0, 0, 0, 0)).array().isNaN().all());
  EXPECT_TRUE(euler_from_quaternion(Eigen::Quaterniond(nan, 0, 0, 0)).array().isNaN().all());
  EXPECT_TRUE(std::isnan(euler_singularity_measure(Eigen::Quaterniond(0, 0, 0, 0))));
}

TEST(EulerSingularityMeasure, IsTheAbsoluteCosineOfPitch) {
  for (double theta = -kPi / 2; theta <= kPi / 2; theta += 0.05) {
    const Eigen::Quaterniond q = quaternion_from_euler(0.9, theta, -2.2);
    EXPECT_NEAR(euler_singularity_measure(q), std::abs(std::cos(theta)), 1e-15) << theta;
    EXPECT_EQ(near_euler_singularity(q), std::abs(std::cos(theta)) < kEulerSingularityCos) << theta;
  }
  EXPECT_TRUE(near_euler_singularity(quaternion_from_euler(0, 1.55, 0)));  // |cos| = 0.0208
  EXPECT_FALSE(near_euler_singularity(quaternion_from_euler(0, 1.5, 0)));  // |cos| = 0.0707
  EXPECT_TRUE(near_euler_singularity(quaternion_from_euler(0, 1.5, 0), 0.1));
}

TEST(Canonical, HasNonNegativeScalarPartAndTheSameRotation) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Quaterniond q = random_unit_quaternion(rng);
    const Eigen::Quaterniond c = canonical(q);
    EXPECT_GE(c.w(), 0.0);
    EXPECT_LT(rotation_distance(c, q), 1e-16);
  }
  const Eigen::Quaterniond half_turn = canonical(Eigen::Quaterniond(0.0, 0.0, -1.0, 0.0));
  EXPECT_EQ(half_turn.y(), 1.0);
}

}  // namespace
}  // namespace afmpc
