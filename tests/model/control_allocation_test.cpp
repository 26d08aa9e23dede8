#include "afmpc/model/control_allocation.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "afmpc/model/input_bounds.hpp"
#include "support/allocation_counter.hpp"
#include "support/parameter_error_field.hpp"

namespace afmpc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// The paper's vehicle with a realistic idle speed (the paper's omega_min = 805 rad/s is its hover
/// speed, which leaves no room below hover), so the envelope has room on both sides of hover.
QuadrotorParams flight_params() {
  QuadrotorParams p = QuadrotorParams::paper();
  p.omega_min = 400.0;
  return p;
}

/// Independent feasibility check: is there a per-rotor collective c in [c_min, c_max] with
/// lo <= c + v_i <= hi for every rotor? (Both frames have a uniform collective column.)
bool fits(const Eigen::Vector4d& v, double c_min, double c_max, const QuadrotorParams& p) {
  const double lo = p.omega_min * p.omega_min, hi = p.omega_max * p.omega_max;
  return std::max(c_min, lo - v.minCoeff()) <= std::min(c_max, hi - v.maxCoeff());
}

/// Largest s in [0, 1] with fits(s * v) by bisection (v * 0 fits by assumption).
template <class Fits>
double largest_fitting_scale(const Fits& fits_at) {
  if (fits_at(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits_at(mid) ? lo : hi) = mid;
  }
  return lo;
}

struct Case {
  RotorFrame frame;
  bool airmode;
};
const Case kCases[] = {
    {RotorFrame::plus, false}, {RotorFrame::plus, true}, {RotorFrame::x, false}, {RotorFrame::x, true}};

/// Rotor speeds drawn uniformly in [omega_min + margin, omega_max - margin] [rad/s].
Eigen::Vector4d random_speeds(std::mt19937_64& rng, const QuadrotorParams& p, double margin) {
  Eigen::Vector4d omega;
  for (int i = 0; i < 4; ++i) omega(i) = uniform(rng, p.omega_min + margin, p.omega_max - margin);
  return omega;
}

TEST(ControlAllocation, InsideTheEnvelopeAchievedEqualsDemandedAndNoFlagIsSet) {
  // GIVEN demands produced by rotor speeds strictly inside the limits, THEN they are reproduced.
  const QuadrotorParams p = flight_params();
  for (const Case c : kCases) {
    const ControlAllocator allocator(p, {c.frame, c.airmode});
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 2000; ++trial) {
      const Eigen::Vector4d omega = random_speeds(rng, p, 1e-3);
      const Eigen::Vector4d demand = allocator.effectiveness() * omega.cwiseAbs2();
      const Allocation a = allocator.allocate(demand(0), demand.tail<3>());
      // Thrust ~10 N, torques ~1 N m, rotor speeds ~1e3 rad/s: 1e-9 relative covers the 4x4 solve.
      EXPECT_NEAR(a.thrust_n, demand(0), 1e-9 * demand(0)) << trial;
      EXPECT_LT((a.torque_nm - demand.tail<3>()).cwiseAbs().maxCoeff(), 1e-9) << trial;
      EXPECT_LT((a.omega_cmd - omega).cwiseAbs().maxCoeff(), 1e-6) << trial;
      EXPECT_FALSE(a.saturation.any()) << trial;
    }
  }
}

TEST(ControlAllocation, JustOutsideTheEnvelopeTheAchievedTorqueStaysCloseToTheDemand) {
  // Yaw may use the room a roll/pitch-saturated rotor needs, so crossing the envelope's face
  // gives up a little, not a whole group: torques 1 % beyond a fitting demand lose at most about
  // 1 % of that demand (a scheme that mixed roll/pitch without yaw first would lose far more).
  const QuadrotorParams p = flight_params();
  for (const Case c : kCases) {
    const ControlAllocator allocator(p, {c.frame, c.airmode});
    const Input scale =
        allocator.torque_authority(0.5 * (allocator.min_thrust_n() + allocator.max_thrust_n()));
    std::mt19937_64 rng(17);
    for (int trial = 0; trial < 2000; ++trial) {
      const Eigen::Vector4d fitting = allocator.effectiveness() * random_speeds(rng, p, 0.0).cwiseAbs2();
      const Input demand = 1.01 * fitting.tail<3>();
      const Allocation a = allocator.allocate(fitting(0), demand);
      const Input loss = (a.torque_nm - demand).cwiseQuotient(scale);
      EXPECT_LT(loss.cwiseAbs().maxCoeff(),
                0.02 * (demand.cwiseQuotient(scale)).cwiseAbs().maxCoeff() + 1e-12)
          << trial << " " << rotor_frame_name(c.frame) << c.airmode;
    }
  }
}

TEST(ControlAllocation, YawIsCutToTheLargestThatFitsWhileRollAndPitchAreKeptExactly) {
  const QuadrotorParams p = flight_params();
  const double hover = p.mass_kg * p.gravity;
  const Input demand(0.1, -0.05, 5.0);  // yaw far beyond the ~0.25 N m the rotors can give
  for (const Case c : kCases) {
    const ControlAllocator allocator(p, {c.frame, c.airmode});
    const Allocation a = allocator.allocate(hover, demand);
    EXPECT_NEAR(a.torque_nm(0), demand(0), 1e-12);
    EXPECT_NEAR(a.torque_nm(1), demand(1), 1e-12);
    EXPECT_GT(a.torque_nm(2), 0.0);
    EXPECT_TRUE(a.saturation.yaw);
    EXPECT_FALSE(a.saturation.roll_pitch);
    // THEN the yaw kept is the largest any allowed collective admits (bisection cross-check).
    const Eigen::Matrix4d inverse = allocator.effectiveness().inverse();
    const double c_demand = hover * inverse(0, 0);
    const double c_max = c.airmode ? kInf : c_demand;
    const double y_star = largest_fitting_scale([&](double y) {
      return fits(inverse * Eigen::Vector4d(0.0, demand(0), demand(1), y * demand(2)), 0.0, c_max, p);
    });
    EXPECT_NEAR(a.torque_nm(2), y_star * demand(2), 1e-9) << rotor_frame_name(c.frame) << c.airmode;
    if (!c.airmode) {
      EXPECT_LE(a.thrust_n, hover * (1.0 + 1e-12)) << "airmode off never raises thrust";
    }
  }
}

TEST(ControlAllocation, RollAndPitchBeyondReachAreScaledTogetherKeepingTheirDirection) {
  const QuadrotorParams p = flight_params();
  const double hover = p.mass_kg * p.gravity;
  const Input demand(4.0, 2.0, 0.0);  // roll/pitch ~3x the authority at hover, no yaw
  for (const Case c : kCases) {
    const ControlAllocator allocator(p, {c.frame, c.airmode});
    const Allocation a = allocator.allocate(hover, demand);
    EXPECT_TRUE(a.saturation.roll_pitch);
    EXPECT_NEAR(a.torque_nm(0) / a.torque_nm(1), 2.0, 1e-9);
    EXPECT_LT(a.torque_nm(0), demand(0));
    EXPECT_GT(a.torque_nm(1), 0.0);
    const Eigen::Matrix4d inverse = allocator.effectiveness().inverse();
    const double c_max = c.airmode ? kInf : hover * inverse(0, 0);
    const double s_star = largest_fitting_scale([&](double s) {
      return fits(inverse * Eigen::Vector4d(0.0, s * demand(0), s * demand(1), 0.0), 0.0, c_max, p);
    });
    EXPECT_NEAR(a.torque_nm(0), s_star * demand(0), 1e-9) << rotor_frame_name(c.frame) << c.airmode;
    EXPECT_FALSE(a.saturation.yaw);
    EXPECT_NEAR(a.torque_nm(2), 0.0, 1e-9);
  }
}

TEST(ControlAllocation, AirmodeRaisesTheCollectiveNearIdleToKeepRollAuthority) {
  // GIVEN a collective 5 % above idle and a roll demand far above the authority there
  // (plus: 2 k_T l (w_c - w_lo) = 2 * 1.4892e-6 * 8000 = 0.0238 N m).
  const QuadrotorParams p = flight_params();
  const double thrust = 1.05 * 4.0 * p.thrust_coefficient * p.omega_min * p.omega_min;
  const Input demand(0.3, 0.0, 0.0);
  const Allocation off = ControlAllocator(p, {RotorFrame::plus, false}).allocate(thrust, demand);
  const Allocation on = ControlAllocator(p, {RotorFrame::plus, true}).allocate(thrust, demand);
  // THEN without airmode the thrust is kept and roll is cut to the authority at that collective,
  EXPECT_NEAR(off.torque_nm(0),
              2.0 * p.thrust_coefficient * p.arm_length_m * 0.05 * p.omega_min * p.omega_min, 1e-12);
  EXPECT_NEAR(off.thrust_n, thrust, 1e-12 * thrust);
  EXPECT_TRUE(off.saturation.roll_pitch);
  EXPECT_FALSE(off.saturation.thrust);
  // AND with airmode roll is achieved by raising the collective just enough (one rotor at idle).
  EXPECT_NEAR(on.torque_nm(0), demand(0), 1e-12);
  EXPECT_GT(on.thrust_n, thrust);
  EXPECT_TRUE(on.saturation.thrust);
  EXPECT_FALSE(on.saturation.roll_pitch);
  EXPECT_NEAR(on.omega_cmd.minCoeff(), p.omega_min, 1e-9);
}

TEST(ControlAllocation, BothModesLowerTheCollectiveNearFullThrottleToKeepRollAuthority) {
  const QuadrotorParams p = flight_params();
  const double thrust = 0.98 * 4.0 * p.thrust_coefficient * p.omega_max * p.omega_max;
  const Input demand(0.3, 0.0, 0.0);
  for (const bool airmode : {false, true}) {
    const Allocation a = ControlAllocator(p, {RotorFrame::plus, airmode}).allocate(thrust, demand);
    EXPECT_NEAR(a.torque_nm(0), demand(0), 1e-12);
    EXPECT_LT(a.thrust_n, thrust);
    EXPECT_NEAR(a.omega_cmd.maxCoeff(), p.omega_max, 1e-9);
    EXPECT_TRUE(a.saturation.thrust);
  }
}

TEST(ControlAllocation, ThrustOutsideItsRangeIsClampedAndFlagged) {
  const QuadrotorParams p = flight_params();
  const ControlAllocator allocator(p, {RotorFrame::x, true});
  for (const double thrust : {-5.0, 0.0, 1e3}) {
    const Allocation a = allocator.allocate(thrust, Input::Zero());
    const double expected = std::clamp(thrust, allocator.min_thrust_n(), allocator.max_thrust_n());
    EXPECT_NEAR(a.thrust_n, expected, 1e-12 * expected);
    EXPECT_TRUE(a.saturation.thrust);
    EXPECT_LT(a.torque_nm.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ControlAllocation, ArbitraryDemandsKeepRotorLimitsPriorityAndDirection) {
  // Property over random demands far outside the envelope, every frame and mode.
  const QuadrotorParams p = flight_params();
  for (const Case c : kCases) {
    const ControlAllocator allocator(p, {c.frame, c.airmode});
    const Input reach =
        3.0 * allocator.torque_authority(0.5 * (allocator.min_thrust_n() + allocator.max_thrust_n()));
    std::mt19937_64 rng(29);
    for (int trial = 0; trial < 2000; ++trial) {
      const double thrust = uniform(rng, 0.5 * allocator.min_thrust_n(), 1.2 * allocator.max_thrust_n());
      const Input u(uniform(rng, -reach(0), reach(0)), uniform(rng, -reach(1), reach(1)),
                    uniform(rng, -reach(2), reach(2)));
      const Allocation a = allocator.allocate(thrust, u);
      EXPECT_GE(a.omega_cmd.minCoeff(), p.omega_min) << trial;
      EXPECT_LE(a.omega_cmd.maxCoeff(), p.omega_max) << trial;
      // Roll/pitch: same direction, never more than demanded; yaw: same sign, never more.
      const double cross = a.torque_nm(0) * u(1) - a.torque_nm(1) * u(0);
      EXPECT_NEAR(cross, 0.0, 1e-9 * (1.0 + u.head<2>().squaredNorm())) << trial;
      EXPECT_GE(a.torque_nm.head<2>().dot(u.head<2>()), -1e-12) << trial;
      EXPECT_LE(a.torque_nm.head<2>().norm(), u.head<2>().norm() * (1.0 + 1e-9) + 1e-12) << trial;
      EXPECT_GE(a.torque_nm(2) * u(2), -1e-12) << trial;
      EXPECT_LE(std::abs(a.torque_nm(2)), std::abs(u(2)) * (1.0 + 1e-9) + 1e-12) << trial;
      if (!c.airmode) {
        const double most = std::max(thrust, allocator.min_thrust_n());
        EXPECT_LE(a.thrust_n, most * (1.0 + 1e-12)) << trial;
      }
      // The flags say what was given up.
      if (!a.saturation.roll_pitch) {
        EXPECT_NEAR((a.torque_nm - u).head<2>().norm(), 0.0, 1e-9) << trial;
      }
      if (!a.saturation.yaw) {
        EXPECT_NEAR(a.torque_nm(2), u(2), 1e-9) << trial;
      }
      if (!a.saturation.thrust) {
        EXPECT_NEAR(a.thrust_n, thrust, 1e-9 * thrust) << trial;
      }
    }
  }
}

TEST(ControlAllocation, NonFiniteDemandGivesZeroTorqueOrHoverThrustAndIsFlagged) {
  const QuadrotorParams p = flight_params();
  const ControlAllocator allocator(p, {RotorFrame::plus, false});
  const double hover = p.mass_kg * p.gravity;
  const Allocation bad_torque = allocator.allocate(12.0, Input(0.1, kNaN, 0.01));
  EXPECT_TRUE(bad_torque.saturation.non_finite_demand);
  EXPECT_LT(bad_torque.torque_nm.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(bad_torque.thrust_n, 12.0, 1e-12 * 12.0);
  for (const double thrust : {kNaN, kInf, -kInf}) {
    const Allocation bad_thrust = allocator.allocate(thrust, Input(0.1, 0.0, 0.0));
    EXPECT_TRUE(bad_thrust.saturation.non_finite_demand);
    EXPECT_NEAR(bad_thrust.thrust_n, hover, 1e-12 * hover);
    EXPECT_NEAR(bad_thrust.torque_nm(0), 0.1, 1e-12);
    EXPECT_TRUE(bad_thrust.omega_cmd.allFinite());
  }
  EXPECT_FALSE(allocator.allocate(hover, Input(0.1, 0.0, 0.0)).saturation.any());
}

TEST(ControlAllocation, TorqueAuthorityIsThePapersBoundAtMidRangeAndTheExactReach) {
  const QuadrotorParams p = flight_params();
  const ControlAllocator plus(p, {RotorFrame::plus, false});
  const ControlAllocator x(p, {RotorFrame::x, false});
  const double mid = 0.5 * (plus.min_thrust_n() + plus.max_thrust_n());
  const Input paper = input_bounds(p).upper;
  EXPECT_LT((plus.torque_authority(mid) - paper).cwiseAbs().maxCoeff(), 1e-12);
  // The x arms put every rotor on roll and pitch: sqrt(2) times the plus authority; yaw is unchanged.
  EXPECT_NEAR(x.torque_authority(mid)(0), std::sqrt(2.0) * paper(0), 1e-12);
  EXPECT_NEAR(x.torque_authority(mid)(2), paper(2), 1e-12);
  // Demanding exactly the authority on one axis fits; 0.1 % more does not (airmode off).
  const double thrust = 0.3 * plus.max_thrust_n() + 0.7 * plus.min_thrust_n();
  for (const ControlAllocator* allocator : {&plus, &x}) {
    const Input reach = allocator->torque_authority(thrust);
    for (int axis = 0; axis < 3; ++axis) {
      Input u = Input::Zero();
      u(axis) = -reach(axis) * (1.0 - 1e-9);
      EXPECT_FALSE(allocator->allocate(thrust, u).saturation.any()) << axis;
      u(axis) = -reach(axis) * 1.001;
      const Allocation a = allocator->allocate(thrust, u);
      EXPECT_TRUE(a.saturation.roll_pitch || a.saturation.yaw) << axis;
    }
  }
  EXPECT_EQ(plus.torque_authority(plus.min_thrust_n() * 0.99), Input::Zero());
  EXPECT_EQ(plus.torque_authority(kNaN), Input::Zero());
  EXPECT_LT(plus.torque_authority(plus.max_thrust_n()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ControlAllocation, AllocateDoesNotAllocate) {
  const ControlAllocator allocator(flight_params(), {RotorFrame::x, true});
  const test::AllocationCounter counter;
  const Allocation a = allocator.allocate(30.0, Input(5.0, -3.0, 1.0));
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_TRUE(a.saturation.roll_pitch);
}

TEST(ControlAllocation, InvalidParamsThrowNamingTheField) {
  QuadrotorParams p = flight_params();
  p.omega_max = 300.0;
  EXPECT_EQ(test::thrown_field([&] { (void)ControlAllocator(p); }), "omega_max");
}

}  // namespace
}  // namespace afmpc
