// Randomised correctness of the dual active-set solver: KKT residuals, known optima,
// warm start against cold start.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>

#include "afmpc/qp/solver.hpp"
#include "random_qp.hpp"

namespace afmpc::qp {
namespace {

using test::Rng;

constexpr std::uint64_t kSeed = 20240603;
constexpr double kKktTolerance = 1e-9;

TEST(QpSolverRandom, ThousandsOfFeasibleQpsSolveOptimalWithSmallKktResiduals) {
  // GIVEN 3000 random strictly convex QPs, n in [1, 30], m in [0, 4n], built feasible around x*
  // WHEN each is solved cold THEN the status is optimal, the KKT residuals are < 1e-9 and x = x*.
  Solver solver(30, 120);
  int count = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 3000; ++trial) {
    Rng rng(test::trial_seed(kSeed, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(1, 30);
    const int m = rng.integer(0, 4 * n);
    const auto qp = test::random_qp(rng, n, m);
    const Status status = solver.solve(qp.problem);
    ASSERT_EQ(status, Status::optimal) << "trial " << trial << " n=" << n << " m=" << m;
    const auto k = kkt_residuals(qp.problem, solver.result());
    ASSERT_LT(k.worst(), kKktTolerance)
        << "trial " << trial << " stat " << k.stationarity << " prim " << k.primal_feasibility << " dual "
        << k.dual_feasibility << " comp " << k.complementarity;
    // The optimum is unique (H SPD); cond(H) <= ~1e3 here, so x matches x* to 1e-7.
    ASSERT_LT((Eigen::VectorXd(solver.result().x) - qp.solution).cwiseAbs().maxCoeff(), 1e-7)
        << "trial " << trial;
    EXPECT_TRUE(solver.result().primal_feasible);
    worst = std::max(worst, k.worst());
    ++count;
  }
  EXPECT_EQ(count, 3000);
  std::printf("worst KKT residual over 3000 random QPs: %.3g\n", worst);
}

TEST(QpSolverRandom, OverdeterminedDegenerateActiveSetsSolveOptimal) {
  // GIVEN QPs where more than n constraints are active at x* (dependent active normals) and
  // some active constraints have zero multipliers THEN still optimal with small KKT residuals.
  Solver solver(30, 120);
  test::RandomQpOptions options;
  options.cap_active = false;
  options.p_active = 0.45;
  options.p_zero_multiplier = 0.3;
  for (int trial = 0; trial < 1000; ++trial) {
    Rng rng(test::trial_seed(kSeed + 1, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(1, 30);
    const int m = rng.integer(0, 4 * n);
    const auto qp = test::random_qp(rng, n, m, options);
    ASSERT_EQ(solver.solve(qp.problem), Status::optimal) << "trial " << trial << " n=" << n << " m=" << m;
    const auto k = kkt_residuals(qp.problem, solver.result());
    ASSERT_LT(k.worst(), kKktTolerance) << "trial " << trial;
    ASSERT_LT((Eigen::VectorXd(solver.result().x) - qp.solution).cwiseAbs().maxCoeff(), 1e-7)
        << "trial " << trial;
  }
}

TEST(QpSolverRandom, MpcShapedQpsUpToThirtyVariablesSolveOptimal) {
  // GIVEN condensed-MPC-shaped QPs with Nc in {3, 10} (n = 9, 30): box bounds + rate rows.
  for (const int nc : {3, 10}) {
    Solver solver(3 * nc, 3 * nc);
    for (int trial = 0; trial < 300; ++trial) {
      Rng rng(test::trial_seed(kSeed + 2, static_cast<std::uint64_t>(trial + 1000 * nc)));
      const auto p = test::mpc_shaped_qp(rng, nc);
      ASSERT_EQ(solver.solve(p), Status::optimal) << "nc " << nc << " trial " << trial;
      ASSERT_LT(kkt_residuals(p, solver.result()).worst(), kKktTolerance);
    }
  }
}

/// Small perturbation of f and of the bounds/rows' sides, keeping the QP feasible around x*.
test::RandomQp perturbed(Rng& rng, const test::RandomQp& base, double size) {
  test::RandomQp out = base;
  const int n = base.problem.num_variables();
  for (int i = 0; i < n; ++i) out.problem.gradient[i] += size * rng.uniform(-1.0, 1.0);
  return out;
}

TEST(QpSolverRandom, WarmStartMatchesColdInFewerIterations) {
  // GIVEN sequences of 20 QPs whose gradient drifts (the previous active set is a good but not
  // always correct guess, sometimes wrong: bigger jumps every 5th step)
  // WHEN solved cold and warm THEN the solutions agree to 1e-9 and warm needs fewer iterations.
  Solver cold(30, 120);
  Solver warm(30, 120);
  long cold_iterations = 0;
  long warm_iterations = 0;
  int solves = 0;
  for (int seq = 0; seq < 150; ++seq) {
    Rng rng(test::trial_seed(kSeed + 3, static_cast<std::uint64_t>(seq)));
    const int n = rng.integer(2, 30);
    const int m = rng.integer(0, 4 * n);
    test::RandomQp qp = test::random_qp(rng, n, m);
    warm.reset_warm_start();
    for (int step = 0; step < 20; ++step) {
      const double size = step % 5 == 4 ? 1.0 : 0.05;
      if (step > 0) qp = perturbed(rng, qp, size);
      ASSERT_EQ(cold.solve(qp.problem, Start::cold), Status::optimal);
      ASSERT_EQ(warm.solve(qp.problem, Start::warm, step == 0 ? Hessian::changed : Hessian::unchanged),
                Status::optimal)
          << "seq " << seq << " step " << step;
      const Eigen::VectorXd xc = cold.result().x;
      const Eigen::VectorXd xw = warm.result().x;
      ASSERT_LT((xc - xw).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + xc.cwiseAbs().maxCoeff()))
          << "seq " << seq << " step " << step;
      ASSERT_LT(kkt_residuals(qp.problem, warm.result()).worst(), kKktTolerance);
      if (step > 0) {
        cold_iterations += cold.result().iterations;
        warm_iterations += warm.result().iterations;
        ++solves;
      }
    }
  }
  std::printf("mean iterations over %d perturbed solves: cold %.2f, warm %.2f\n", solves,
              static_cast<double>(cold_iterations) / solves, static_cast<double>(warm_iterations) / solves);
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(QpSolverRandom, WarmStartFromAnUnrelatedActiveSetStillConverges) {
  // GIVEN a warm start from the active set of a different QP of the same size (wrong set)
  // THEN the warm solve still reaches the cold optimum.
  Solver cold(30, 120);
  Solver warm(30, 120);
  for (int trial = 0; trial < 300; ++trial) {
    Rng rng(test::trial_seed(kSeed + 4, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(1, 30);
    const int m = rng.integer(0, 4 * n);
    const auto first = test::random_qp(rng, n, m);
    const auto second = test::random_qp(rng, n, m);
    ASSERT_EQ(warm.solve(first.problem), Status::optimal);
    ASSERT_EQ(warm.solve(second.problem, Start::warm), Status::optimal) << "trial " << trial;
    ASSERT_EQ(cold.solve(second.problem), Status::optimal);
    const Eigen::VectorXd xc = cold.result().x;
    const Eigen::VectorXd xw = warm.result().x;
    ASSERT_LT((xc - xw).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + xc.cwiseAbs().maxCoeff())) << "trial " << trial;
    ASSERT_LT(kkt_residuals(second.problem, warm.result()).worst(), kKktTolerance);
  }
}

}  // namespace
}  // namespace afmpc::qp
