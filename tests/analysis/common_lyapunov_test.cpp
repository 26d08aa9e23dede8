#include "afmpc/analysis/common_lyapunov.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "afmpc/analysis/lyapunov.hpp"

namespace afmpc {
namespace {

Eigen::MatrixXd m2(double a, double b, double c, double d) {
  Eigen::MatrixXd m(2, 2);
  m << a, b, c, d;
  return m;
}

TEST(CommonLyapunov, CommutingStableTriangularPairIsFeasible) {
  // GIVEN two stable upper-triangular matrices that commute (A2 = 0.5 I + 0.2 A1 ... both are
  // polynomials in N = [[0,1],[0,0]]): they share a common quadratic Lyapunov function.
  const Eigen::MatrixXd a1 = m2(0.6, 0.8, 0.0, 0.6);
  const Eigen::MatrixXd a2 = m2(0.3, -0.5, 0.0, 0.3);
  ASSERT_NEAR((a1 * a2 - a2 * a1).norm(), 0.0, 1e-15);
  const CommonLyapunovResult r = common_lyapunov({a1, a2});
  EXPECT_TRUE(r.feasible()) << to_string(r.status) << " margin " << r.margin;
  EXPECT_GT(r.margin, 1e-6);
  EXPECT_LT(r.max_decrease_eigenvalue, 0.0);
  EXPECT_GT(r.min_p_eigenvalue, 0.0);
  EXPECT_TRUE(r.solver_phase == "pdOPT" || r.solver_phase == "pdFEAS") << r.solver_phase;
}

TEST(CommonLyapunov, SingleStableMatrixIsFeasibleAndUnstableIsNot) {
  EXPECT_TRUE(common_lyapunov({m2(0.9, 5.0, 0.0, -0.8)}).feasible());
  const CommonLyapunovResult r = common_lyapunov({m2(1.05, 0.0, 0.0, 0.5)});
  EXPECT_EQ(r.status, CommonLyapunovResult::Status::infeasible);
  EXPECT_LE(r.margin, 1e-9);
}

TEST(CommonLyapunov, StablePairWithUnstableSwitchingIsInfeasible) {
  // GIVEN two individually stable matrices (spectral radius 0.5) whose alternation diverges:
  // rho(A1 A2) > 1, so no common quadratic (indeed no common) Lyapunov function can exist.
  const Eigen::MatrixXd a1 = m2(0.5, 2.0, 0.0, 0.5);
  const Eigen::MatrixXd a2 = m2(0.5, 0.0, 2.0, 0.5);
  ASSERT_LT(spectral_radius(a1), 1.0);
  ASSERT_LT(spectral_radius(a2), 1.0);
  ASSERT_GT(spectral_radius(a1 * a2), 1.0);
  const CommonLyapunovResult r = common_lyapunov({a1, a2});
  EXPECT_EQ(r.status, CommonLyapunovResult::Status::infeasible) << "margin " << r.margin;
}

TEST(CommonLyapunov, PairwiseVerticesAreDiagonalsAndSymmetricMeans) {
  const std::vector<std::vector<Eigen::MatrixXd>> g = {{m2(1, 0, 0, 1), m2(2, 0, 0, 2)},
                                                       {m2(4, 0, 0, 4), m2(3, 0, 0, 3)}};
  const std::vector<Eigen::MatrixXd> v = pairwise_vertices(g);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0](0, 0), 1.0);
  EXPECT_EQ(v[1](0, 0), 3.0);
  EXPECT_EQ(v[2](0, 0), 3.0);
}

TEST(CommonLyapunov, BadInputThrows) {
  EXPECT_THROW(common_lyapunov({}), std::invalid_argument);
  EXPECT_THROW(common_lyapunov({m2(0.1, 0, 0, 0.1), Eigen::MatrixXd::Identity(3, 3)}), std::invalid_argument);
}

}  // namespace
}  // namespace afmpc
