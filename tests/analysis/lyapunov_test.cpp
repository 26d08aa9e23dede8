#include "afmpc/analysis/lyapunov.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace afmpc {
namespace {

/// Uniform in [-1, 1) from mt19937_64 bits (portable across standard libraries).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0; }

TEST(DiscreteLyapunov, ScalarMatchesClosedForm) {
  // p a^2 - p = -q  ->  p = q / (1 - a^2).
  for (const double a : {0.0, 0.5, -0.9, 0.99}) {
    Eigen::MatrixXd m(1, 1), q(1, 1);
    m << a;
    q << 2.5;
    const Eigen::MatrixXd p = solve_discrete_lyapunov(m, q);
    EXPECT_NEAR(p(0, 0), 2.5 / (1.0 - a * a), 1e-12 * (1.0 + p(0, 0))) << "a = " << a;
  }
}

TEST(DiscreteLyapunov, TwoByTwoTriangularMatchesHandSolution) {
  // M = [[a, b], [0, c]], Q = I. Entries of M'PM - P = -I solved by hand:
  //   p11 = 1/(1-a^2),  p12 = a b p11 / (1 - a c),  p22 = (1 + b^2 p11 + 2 b c p12) / (1 - c^2).
  const double a = 0.5, b = 1.0, c = -0.3;
  Eigen::MatrixXd m(2, 2);
  m << a, b, 0.0, c;
  const Eigen::MatrixXd p = solve_discrete_lyapunov(m, Eigen::MatrixXd::Identity(2, 2));
  const double p11 = 1.0 / (1.0 - a * a);
  const double p12 = a * b * p11 / (1.0 - a * c);
  const double p22 = (1.0 + b * b * p11 + 2.0 * b * c * p12) / (1.0 - c * c);
  EXPECT_NEAR(p(0, 0), p11, 1e-13);
  EXPECT_NEAR(p(0, 1), p12, 1e-13);
  EXPECT_NEAR(p(1, 0), p12, 1e-13);
  EXPECT_NEAR(p(1, 1), p22, 1e-13);
}

TEST(DiscreteLyapunov, RandomStableMatricesHaveSmallResidualAndPositiveSolution) {
  std::mt19937_64 rng(20261212);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 6;
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = uniform(rng);
    const double target = 0.1 + 0.85 * (0.5 * (uniform(rng) + 1.0));  // rho in [0.1, 0.95)
    m *= target / spectral_radius(m);
    Eigen::MatrixXd l(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) l(i, j) = uniform(rng);
    const Eigen::MatrixXd q = l * l.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd p = solve_discrete_lyapunov(m, q);
    EXPECT_LT(discrete_lyapunov_residual(m, p, q), 1e-10) << "trial " << trial;
    EXPECT_GT(min_symmetric_eigenvalue(p), 0.0) << "trial " << trial;
  }
}

TEST(DiscreteLyapunov, UnstableMatrixGivesAnIndefiniteSolution) {
  // rho(M) > 1 with no lambda_i lambda_j = 1: the equation is solvable but P is not > 0.
  Eigen::MatrixXd m(2, 2);
  m << 1.2, 0.0, 0.0, 0.5;
  const Eigen::MatrixXd p = solve_discrete_lyapunov(m, Eigen::MatrixXd::Identity(2, 2));
  EXPECT_LT(discrete_lyapunov_residual(m, p, Eigen::MatrixXd::Identity(2, 2)), 1e-12);
  EXPECT_LT(min_symmetric_eigenvalue(p), 0.0);
}

TEST(DiscreteLyapunov, SingularEquationThrows) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2);  // lambda = 1: I - M'(x)M' = 0
  EXPECT_THROW(solve_discrete_lyapunov(m, Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
  EXPECT_THROW(solve_discrete_lyapunov(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Identity(2, 2)),
               std::invalid_argument);
}

TEST(SpectralRadius, OfARotationTimesScaleIsTheScale) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::MatrixXd m(2, 2);
  m << 0.9 * c, -0.9 * s, 0.9 * s, 0.9 * c;
  EXPECT_NEAR(spectral_radius(m), 0.9, 1e-14);
}

}  // namespace
}  // namespace afmpc
