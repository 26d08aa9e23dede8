#include "afmpc/model/rotor_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>

#include "afmpc/model/rotor_mixer.hpp"
#include "support/parameter_error_field.hpp"

namespace afmpc {
namespace {

struct Rotor {
  double x_m;  // FRD body position
  double y_m;
  double spin;  // +1: CCW seen from above (reaction moment +k_D w about +z down), -1: CW
};

// Column i of E from first principles: thrust k_T w along -z at r_i, moment r_i x f + spin k_D w.
Eigen::Matrix4d from_positions(const QuadrotorParams& p, const std::array<Rotor, 4>& rotors) {
  Eigen::Matrix4d e;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r(rotors[i].x_m, rotors[i].y_m, 0.0);
    const Eigen::Vector3d f(0.0, 0.0, -p.thrust_coefficient);
    const Eigen::Vector3d moment =
        r.cross(f) + Eigen::Vector3d(0.0, 0.0, rotors[i].spin * p.drag_coefficient);
    e.col(i) << p.thrust_coefficient, moment;
  }
  return e;
}

TEST(RotorGeometry, PlusIsThePapersMixerExactly) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const Eigen::Matrix4d e = effectiveness_matrix(p, RotorFrame::plus);
  const Eigen::Matrix<double, 3, 4> torques = e.bottomRows<3>();
  EXPECT_EQ(torques, RotorMixer(p).torque_matrix());
  EXPECT_EQ(Eigen::RowVector4d(e.row(0)), Eigen::RowVector4d::Constant(p.thrust_coefficient));
}

TEST(RotorGeometry, PlusMatchesTheStatedPositionsAndSpins) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const double l = p.arm_length_m;
  const std::array<Rotor, 4> plus{{{-l, 0.0, 1.0}, {0.0, -l, -1.0}, {l, 0.0, 1.0}, {0.0, l, -1.0}}};
  // Entries ~1e-6; the cross product rounds differently from k_T * l: 1e-20 absolute is ~1e-14 relative.
  EXPECT_LT((effectiveness_matrix(p, RotorFrame::plus) - from_positions(p, plus)).cwiseAbs().maxCoeff(),
            1e-20);
}

TEST(RotorGeometry, XMatchesTheStatedPositionsAndSpins) {
  const QuadrotorParams p = QuadrotorParams::paper();
  const double d = p.arm_length_m / std::sqrt(2.0);
  const std::array<Rotor, 4> x{{{-d, -d, 1.0}, {d, -d, -1.0}, {d, d, 1.0}, {-d, d, -1.0}}};
  const Eigen::Matrix4d e = effectiveness_matrix(p, RotorFrame::x);
  EXPECT_LT((e - from_positions(p, x)).cwiseAbs().maxCoeff(), 1e-20);
  // Hand values for the paper's vehicle: k_T l / sqrt(2) = 5.84e-6 * 0.255 / 1.41421356 = 1.0530234e-6.
  EXPECT_NEAR(e(1, 0), 1.0530234e-6, 1e-13);
  EXPECT_NEAR(e(2, 0), -1.0530234e-6, 1e-13);
  EXPECT_EQ(e(3, 1), -p.drag_coefficient);
}

TEST(RotorGeometry, BothFramesAreInvertibleWithOrthogonalRows) {
  const QuadrotorParams p = QuadrotorParams::paper();
  for (const RotorFrame frame : {RotorFrame::plus, RotorFrame::x}) {
    const Eigen::Matrix4d e = effectiveness_matrix(p, frame);
    const Eigen::Matrix4d gram = e * e.transpose();
    // Off-diagonal Gram entries vanish: each torque row sums to zero and the rows are sign patterns.
    EXPECT_LT((gram - Eigen::Matrix4d(gram.diagonal().asDiagonal())).cwiseAbs().maxCoeff(),
              1e-12 * gram.diagonal().minCoeff());
    const Eigen::Matrix4d inverse = e.inverse();
    EXPECT_LT((e * inverse - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12)
        << rotor_frame_name(frame);
  }
}

TEST(RotorGeometry, FrameNamesRoundTripAndUnknownNamesThrowNamingTheField) {
  for (const RotorFrame frame : {RotorFrame::plus, RotorFrame::x}) {
    EXPECT_EQ(parse_rotor_frame(rotor_frame_name(frame)), frame);
  }
  EXPECT_EQ(test::thrown_field([] { (void)parse_rotor_frame("X"); }), "frame");
  try {
    (void)parse_rotor_frame("quad");
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.allowed(), "plus or x");
    EXPECT_NE(std::string(e.what()).find("'quad'"), std::string::npos);
  }
}

}  // namespace
}  // namespace afmpc
