#include "afmpc/model/dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "afmpc/model/input_bounds.hpp"
#include "support/test_params.hpp"

namespace afmpc {
namespace {

using namespace state_index;

/// Uniform in [lo, hi) from the top 53 bits of mt19937_64 (portable across standard libraries).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

/// A random point with |phi|, |psi| < pi, |theta| < 1.2, rates within 5 rad/s, u within the bounds.
struct Point {
  State x;
  Input u;
};
Point random_point(std::mt19937_64& rng, const QuadrotorParams& params) {
  const Input upper = input_bounds(params).upper;
  Point pt;
  pt.x << uniform(rng, -std::numbers::pi, std::numbers::pi), uniform(rng, -5, 5), uniform(rng, -1.2, 1.2),
      uniform(rng, -5, 5), uniform(rng, -std::numbers::pi, std::numbers::pi), uniform(rng, -5, 5);
  for (int i = 0; i < 3; ++i) pt.u(i) = uniform(rng, -upper(i), upper(i));
  return pt;
}

/// |a - b| / max(1, |a|): relative for large entries, absolute for entries below 1.
double relative_error(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(a)); }

constexpr int kRandomPoints = 2000;

TEST(Dynamics, StateJacobianMatchesCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(20240601);
  const double h = 1e-6;
  double worst = 0.0;
  for (int trial = 0; trial < kRandomPoints; ++trial) {
    const QuadrotorParams params = trial % 2 == 0 ? QuadrotorParams::paper() : test::asymmetric_params();
    const Point pt = random_point(rng, params);
    const StateMatrix analytic = state_jacobian(params, pt.x, pt.u);
    for (int j = 0; j < kStateDim; ++j) {
      State plus = pt.x, minus = pt.x;
      plus(j) += h;
      minus(j) -= h;
      const State column = (dynamics(params, plus, pt.u) - dynamics(params, minus, pt.u)) / (2.0 * h);
      for (int i = 0; i < kStateDim; ++i) {
        const double err = relative_error(analytic(i, j), column(i));
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-6) << "trial " << trial << " entry (" << i << ", " << j
                             << ") x = " << pt.x.transpose();
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(Dynamics, InputJacobianMatchesCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(77);
  const double h = 1e-6;
  for (int trial = 0; trial < kRandomPoints; ++trial) {
    const QuadrotorParams params = trial % 2 == 0 ? QuadrotorParams::paper() : test::asymmetric_params();
    const Point pt = random_point(rng, params);
    const InputMatrix analytic = input_jacobian(params);
    for (int j = 0; j < kInputDim; ++j) {
      Input plus = pt.u, minus = pt.u;
      plus(j) += h;
      minus(j) -= h;
      const State column = (dynamics(params, pt.x, plus) - dynamics(params, pt.x, minus)) / (2.0 * h);
      for (int i = 0; i < kStateDim; ++i) {
        ASSERT_LT(relative_error(analytic(i, j), column(i)), 1e-6) << "trial " << trial;
      }
    }
  }
}

TEST(Dynamics, InputJacobianIsInverseInertiaOnTheRateRows) {
  const QuadrotorParams params = test::asymmetric_params();
  InputMatrix expected = InputMatrix::Zero();
  expected(kP, 0) = 1.0 / params.inertia_xx;
  expected(kQ, 1) = 1.0 / params.inertia_yy;
  expected(kR, 2) = 1.0 / params.inertia_zz;
  EXPECT_EQ(input_jacobian(params), expected);
}

TEST(Dynamics, AffineTermReproducesTheDynamicsAtTheLinearisationPoint) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < kRandomPoints; ++trial) {
    const QuadrotorParams params = trial % 2 == 0 ? QuadrotorParams::paper() : test::asymmetric_params();
    const Point pt = random_point(rng, params);
    const AffineModel m = linearise(params, pt.x, pt.u);
    const State f = dynamics(params, pt.x, pt.u);
    const State affine = m.a * pt.x + m.b * pt.u + m.r;
    // R = f - A x0 - B u0, so the only error is the rounding of the sums (entries of A x0 <= ~100).
    for (int i = 0; i < kStateDim; ++i)
      EXPECT_LT(relative_error(f(i), affine(i)), 1e-12) << "trial " << trial;
  }
}

TEST(Dynamics, LinearisationErrorIsSecondOrderInTheDisplacement) {
  // GIVEN a random point and a random unit direction (dx, du)
  // WHEN the displacement is halved
  // THEN the error of the affine model f(x0 + e dx, u0 + e du) - (A x + B u + R) drops ~4x.
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const QuadrotorParams params = trial % 2 == 0 ? QuadrotorParams::paper() : test::asymmetric_params();
    const Point pt = random_point(rng, params);
    const AffineModel m = linearise(params, pt.x, pt.u);
    State dx;
    Input du;
    for (int i = 0; i < kStateDim; ++i) dx(i) = uniform(rng, -1, 1);
    for (int i = 0; i < kInputDim; ++i) du(i) = uniform(rng, -0.1, 0.1);
    auto error = [&](double eps) {
      const State x = pt.x + eps * dx;
      const Input u = pt.u + eps * du;
      return (dynamics(params, x, u) - (m.a * x + m.b * u + m.r)).norm();
    };
    const double e1 = error(1e-3), e2 = error(5e-4);
    EXPECT_LT(e1, 1e-3) << "trial " << trial;  // |f''| <= ~1e3 near |theta| = 1.2: e <= 1e3 eps^2
    EXPECT_GT(e1 / e2, 3.5) << "trial " << trial;
    EXPECT_LT(e1 / e2, 4.5) << "trial " << trial;
  }
}

TEST(Dynamics, HoverIsAnEquilibriumAndTheHoverLinearisationIsTheDoubleIntegrator) {
  const QuadrotorParams params = QuadrotorParams::paper();
  const AffineModel m = linearise(params, State::Zero(), Input::Zero());
  EXPECT_EQ(dynamics(params, State::Zero(), Input::Zero()), State::Zero());
  StateMatrix expected = StateMatrix::Zero();
  expected(kPhi, kP) = 1.0;
  expected(kTheta, kQ) = 1.0;
  expected(kPsi, kR) = 1.0;
  EXPECT_EQ(m.a, expected);
  EXPECT_EQ(m.r, State::Zero());
}

}  // namespace
}  // namespace afmpc
