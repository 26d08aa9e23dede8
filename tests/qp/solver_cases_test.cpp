// Analytic, degenerate, failure-status, shared-instance and allocation tests of the QP solver.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <filesystem>
#include <limits>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/qp/solver.hpp"
#include "random_qp.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc::qp {
namespace {

constexpr double kKktTolerance = 1e-9;

Eigen::VectorXd x_of(const Solver& s) { return s.result().x; }

/// min 1/2 ||x||^2 - c'x with the given bounds/rows (H = I), n = 2.
Problem identity_qp(int m, double c0, double c1) {
  Problem p = Problem::sized(2, m);
  p.hessian.setIdentity();
  p.gradient << -c0, -c1;
  return p;
}

TEST(QpSolver, UnconstrainedEqualsCholeskySolution) {
  test::Rng rng(1);
  for (int n : {1, 5, 9, 30}) {
    Problem p = Problem::sized(n, 0);
    p.hessian = test::random_spd(rng, n, 0.2);
    for (int i = 0; i < n; ++i) p.gradient[i] = rng.uniform(-3, 3);
    Solver s(n, 0);
    ASSERT_EQ(s.solve(p), Status::optimal);
    const Eigen::VectorXd expected = p.hessian.llt().solve(-p.gradient);
    EXPECT_LT((x_of(s) - expected).cwiseAbs().maxCoeff(), 1e-12 * (1 + expected.cwiseAbs().maxCoeff()));
    EXPECT_EQ(s.result().iterations, 0);
    EXPECT_EQ(s.result().active_set_size, 0);
  }
}

TEST(QpSolver, TwoSidedRowAndBoundSignConvention) {
  // min 1/2||x||^2 - 3 x0 - 3 x1, x0 <= 1 (bound), -1 <= x0 + x1 <= 2 (row)
  // The upper row side is active: x = (1, 1), x - c + lam_a (1, 1) = 0 gives lam_a = 2, and the
  // bound x0 <= 1 holds with equality at a zero multiplier.
  Problem p = identity_qp(1, 3, 3);
  p.variable_upper[0] = 1.0;
  p.constraint_matrix << 1, 1;
  p.constraint_lower << -1;
  p.constraint_upper << 2;
  Solver s(2, 1);
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_NEAR(s.result().x[0], 1.0, 1e-14);
  EXPECT_NEAR(s.result().x[1], 1.0, 1e-14);
  EXPECT_NEAR(s.result().multipliers_constraint[0], 2.0, 1e-14);  // upper side active: lambda > 0
  EXPECT_EQ(s.result().activity_constraint[0], Activity::upper);
  // Mirror: lower side active gives a negative multiplier.
  p.gradient << 3, 3;
  p.constraint_upper << 2;
  p.constraint_lower << -2;
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_NEAR(s.result().multipliers_constraint[0], -2.0, 1e-14);
  EXPECT_EQ(s.result().activity_constraint[0], Activity::lower);
  EXPECT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance);
}

TEST(QpSolver, DuplicatedConstraintsAreHandled) {
  // GIVEN the same active row three times and its bound-equivalent (x0 >= 2 as a bound, too)
  Problem p = identity_qp(3, 0, 0);
  p.constraint_matrix << 1, 0, 1, 0, 1, 0;
  p.constraint_lower << 2, 2, 2;
  p.variable_lower[0] = 2;
  Solver s(2, 3);
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_NEAR(s.result().x[0], 2.0, 1e-14);
  EXPECT_NEAR(s.result().x[1], 0.0, 1e-14);
  EXPECT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance);
}

TEST(QpSolver, RedundantEqualitiesAreHandled) {
  // x0 + x1 = 1, x0 - x1 = 0, 2 x0 = 1 (the third is the sum of the first two), x1 fixed by bound
  Problem p = identity_qp(3, 5, -2);
  p.constraint_matrix << 1, 1, 1, -1, 2, 0;
  p.constraint_lower << 1, 0, 1;
  p.constraint_upper << 1, 0, 1;
  p.variable_lower[1] = p.variable_upper[1] = 0.5;
  Solver s(2, 3);
  for (const Start start : {Start::cold, Start::warm}) {
    ASSERT_EQ(s.solve(p, start), Status::optimal);
    EXPECT_NEAR(s.result().x[0], 0.5, 1e-14);
    EXPECT_NEAR(s.result().x[1], 0.5, 1e-14);
    EXPECT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance);
  }
}

TEST(QpSolver, ConstraintActiveAtZeroMultiplier) {
  // The unconstrained minimiser (1, 1) lies exactly on x0 <= 1 and on x0 + x1 >= 2.
  Problem p = identity_qp(1, 1, 1);
  p.variable_upper[0] = 1.0;
  p.constraint_matrix << 1, 1;
  p.constraint_lower << 2;
  Solver s(2, 1);
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_NEAR(s.result().x[0], 1.0, 1e-15);
  EXPECT_NEAR(s.result().x[1], 1.0, 1e-15);
  EXPECT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance);
}

TEST(QpSolver, InfiniteAndHugeBoundsAreIgnored) {
  Problem p = identity_qp(2, 4, -4);
  p.variable_lower << -kInfinity, -1e20;
  p.variable_upper << 1e20, kInfinity;
  p.constraint_matrix << 1, 0, 0, 1;
  p.constraint_lower << -1e21, -kInfinity;
  p.constraint_upper << 1e30, kInfinity;
  Solver s(2, 2);
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_EQ(s.result().x[0], 4.0);
  EXPECT_EQ(s.result().x[1], -4.0);
  EXPECT_EQ(s.result().active_set_size, 0);
}

TEST(QpSolver, IllConditionedHessianCond1e10) {
  // GIVEN H = Q diag(1 .. 1e10) Q' (cond 1e10), n = 9, with active bounds and rows
  test::Rng rng(5);
  const int n = 9;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = rng.uniform(-1, 1);
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(M).householderQ();
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = std::pow(10.0, 10.0 * i / (n - 1));
  Solver s(n, 2 * n);
  for (int trial = 0; trial < 20; ++trial) {
    auto qp = test::random_qp(rng, n, 2 * n);
    qp.problem.hessian = Q * eig.asDiagonal() * Q.transpose();
    qp.problem.hessian = 0.5 * (qp.problem.hessian + qp.problem.hessian.transpose()).eval();
    // (x* of the generator is no longer the optimum with the new H; the KKT residuals judge.)
    ASSERT_EQ(s.solve(qp.problem), Status::optimal) << trial;
    const auto k = kkt_residuals(qp.problem, s.result());
    EXPECT_LT(k.worst(), kKktTolerance)
        << trial << " stat " << k.stationarity << " prim " << k.primal_feasibility;
  }
}

TEST(QpSolver, InfeasibleProblemsAreReported) {
  Solver s(3, 4);
  // (a) bounds contradict a row: x0 + x1 >= 3 with x <= 1
  Problem a = identity_qp(1, 0, 0);
  a.constraint_matrix << 1, 1;
  a.constraint_lower << 3;
  a.variable_upper << 1, 1;
  EXPECT_EQ(s.solve(a), Status::primal_infeasible);
  EXPECT_FALSE(s.result().primal_feasible);
  // (b) conflicting equalities x0 + x1 = 1 and x0 + x1 = 2
  Problem b = identity_qp(2, 0, 0);
  b.constraint_matrix << 1, 1, 1, 1;
  b.constraint_lower << 1, 2;
  b.constraint_upper << 1, 2;
  EXPECT_EQ(s.solve(b), Status::primal_infeasible);
  // (c) equality conflicting with equal bounds: x0 = x1 = 0 and x0 + x1 = 1
  Problem c = identity_qp(1, 0, 0);
  c.variable_lower << 0, 0;
  c.variable_upper << 0, 0;
  c.constraint_matrix << 1, 1;
  c.constraint_lower << 1;
  c.constraint_upper << 1;
  EXPECT_EQ(s.solve(c), Status::primal_infeasible);
  // (d) two rows with the same normal and disjoint ranges: a'x >= 1 and a'x <= -1
  Problem d = identity_qp(2, 0, 0);
  d.constraint_matrix << 1, -2, 1, -2;
  d.constraint_lower << 1, -kInfinity;
  d.constraint_upper << kInfinity, -1;
  EXPECT_EQ(s.solve(d), Status::primal_infeasible);
  // (e) lb > ub given directly, and lA > uA
  Problem e = identity_qp(0, 0, 0);
  e.variable_lower << 1, 0;
  e.variable_upper << 0, 0;
  EXPECT_EQ(s.solve(e), Status::primal_infeasible);
  Problem f = identity_qp(1, 0, 0);
  f.constraint_lower << 1;
  f.constraint_upper << 0;
  f.constraint_matrix << 1, 0;
  EXPECT_EQ(s.solve(f), Status::primal_infeasible);
  // (f) three variables, a triangle of rows that cannot hold together
  Problem g = Problem::sized(3, 3);
  g.hessian.setIdentity();
  g.constraint_matrix << 1, 1, 0, 0, 1, 1, 1, 0, 1;
  g.constraint_lower << 2, 2, -kInfinity;
  g.constraint_upper << kInfinity, kInfinity, 1;
  g.variable_upper << 0.5, 1, 0.5;  // x0 + x1 <= 1.5 < 2
  EXPECT_EQ(s.solve(g), Status::primal_infeasible);
  // Warm solve after an infeasible one is still correct.
  Problem ok = identity_qp(1, 1, 1);
  ok.constraint_matrix << 1, 1;
  EXPECT_EQ(s.solve(ok, Start::warm), Status::optimal);
}

TEST(QpSolver, RandomInfeasibleProblemsAreNeverReportedOptimal) {
  // GIVEN a feasible random QP plus one row a'x >= a'x* + 1 whose a is a copy of an equality row
  // (x* satisfies a'x = a'x*): contradiction THEN primal_infeasible.
  Solver s(20, 81);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    test::Rng rng(test::trial_seed(99, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(2, 20);
    const int m = rng.integer(1, 4 * n);
    auto qp = test::random_qp(rng, n, m);
    Problem& p = qp.problem;
    Problem q = Problem::sized(n, m + 1);
    q.hessian = p.hessian;
    q.gradient = p.gradient;
    q.constraint_matrix.topRows(m) = p.constraint_matrix;
    q.constraint_lower.head(m) = p.constraint_lower;
    q.constraint_upper.head(m) = p.constraint_upper;
    q.variable_lower = p.variable_lower;
    q.variable_upper = p.variable_upper;
    // The new row equals row 0 and asks for a side beyond row 0's opposite bound.
    q.constraint_matrix.row(m) = p.constraint_matrix.row(0);
    if (std::isfinite(p.constraint_upper[0])) {
      q.constraint_lower[m] = p.constraint_upper[0] + 0.5;
    } else if (std::isfinite(p.constraint_lower[0])) {
      q.constraint_upper[m] = p.constraint_lower[0] - 0.5;
    } else {
      continue;
    }
    EXPECT_EQ(s.solve(q), Status::primal_infeasible) << "trial " << trial;
    EXPECT_FALSE(s.result().primal_feasible);
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(QpSolver, NotPositiveDefiniteHessianIsReported) {
  Solver s(3, 0);
  Problem p = Problem::sized(3, 0);
  p.hessian << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // eigenvalues 3, -1, 1
  EXPECT_EQ(s.solve(p), Status::not_positive_definite);
  p.hessian.setZero();  // semidefinite
  EXPECT_EQ(s.solve(p), Status::not_positive_definite);
  p.hessian = -Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(s.solve(p), Status::not_positive_definite);
  // Hessian::unchanged after a failure refactorises rather than reusing a stale factor.
  p.hessian.setIdentity();
  EXPECT_EQ(s.solve(p, Start::warm, Hessian::unchanged), Status::optimal);
}

TEST(QpSolver, NonFiniteDataIsInvalidNeverOptimal) {
  // GIVEN a small feasible QP, then the same with one NaN or infinite entry in f, A or H
  const auto base = [] {
    Problem p = identity_qp(1, 1.0, 2.0);
    p.variable_lower << -1, -1;
    p.variable_upper << 1, 1;
    p.constraint_matrix << 1, 1;
    p.constraint_lower << -0.5;
    p.constraint_upper << 0.5;
    return p;
  };
  Solver s(2, 1);
  ASSERT_EQ(s.solve(base()), Status::optimal);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf}) {
    for (int where = 0; where < 3; ++where) {
      Problem p = base();
      if (where == 0) p.gradient[1] = bad;
      if (where == 1) p.constraint_matrix(0, 1) = bad;
      if (where == 2) p.hessian(1, 0) = bad;  // lower triangle
      // (the solve before it factorises another H, 4 I)
      Problem other = base();
      other.hessian *= 4.0;
      ASSERT_EQ(s.solve(other), Status::optimal);
      // THEN the status is invalid_problem, cold and warm, and a following good solve that
      // claims an unchanged H refactorises (the bad problem's H was never factorised, and 4 I
      // must not be reused)
      EXPECT_EQ(s.solve(p), Status::invalid_problem) << "where " << where << " value " << bad;
      EXPECT_EQ(s.solve(p, Start::warm), Status::invalid_problem) << "where " << where;
      EXPECT_EQ(s.result().x.size(), 2);
      EXPECT_EQ(s.result().x[0], 0.0);
      EXPECT_EQ(s.result().x[1], 0.0);
      ASSERT_EQ(s.solve(base(), Start::warm, Hessian::unchanged), Status::optimal);
      EXPECT_LT(kkt_residuals(base(), s.result()).worst(), kKktTolerance);
    }
  }
}

TEST(QpSolver, OverflowingSolutionIsInvalidNeverOptimal) {
  // GIVEN finite data whose minimiser overflows: x = -f / H = -1e201 / 1e-112 (found by the
  // qp_reader fuzz target, fuzz/regressions/qp_reader/optimal_with_overflowing_x.qp)
  const double inf = std::numeric_limits<double>::infinity();
  Problem p = Problem::sized(1, 0);
  p.hessian(0, 0) = 1e-112;
  p.gradient[0] = 1e201;
  Solver s(1, 0);
  // THEN invalid_problem with x = 0, never optimal with an infinite x: unbounded, and also with a
  // lower bound (the dual method starts from the unconstrained minimiser, which is already
  // infinite, so no bound can be added from there)
  for (const double lower : {-inf, -1e300, -1.0}) {
    p.variable_lower[0] = lower;
    EXPECT_EQ(s.solve(p), Status::invalid_problem) << lower;
    EXPECT_EQ(s.result().x[0], 0.0) << lower;
    EXPECT_EQ(s.result().active_set_size, 0) << lower;
  }
  // The same QP scaled into range is solved: H = 1, f = 10 against x >= -1 gives x = -1.
  p.hessian(0, 0) = 1.0;
  p.gradient[0] = 10.0;
  ASSERT_EQ(s.solve(p), Status::optimal);
  EXPECT_EQ(s.result().x[0], -1.0);
  // With the split (two such variables, uncoupled) it is reported as by the whole solve.
  Problem two = Problem::sized(2, 0);
  two.hessian(0, 0) = two.hessian(1, 1) = 1e-112;
  two.gradient << 1.0, 1e201;
  Solver split(2, 0);
  EXPECT_EQ(split.solve(two), Status::invalid_problem);
  EXPECT_EQ(split.result().x[0], 0.0);
  EXPECT_EQ(split.result().x[1], 0.0);
}

TEST(QpSolver, LowerSideAtPlusInfinityIsInfeasible) {
  // GIVEN a side that no finite x meets: a lower bound or lower row side of +inf, an upper one of
  // -inf (equal to the other side, so not caught as lower > upper)
  const double inf = std::numeric_limits<double>::infinity();
  for (int where = 0; where < 4; ++where) {
    Problem p = identity_qp(1, 1.0, 2.0);  // bounds: a zero row, so H = I splits in two
    if (where >= 2) p.constraint_matrix << 1, 1;
    if (where == 0) p.variable_lower[1] = p.variable_upper[1] = inf;
    if (where == 1) p.variable_lower[0] = p.variable_upper[0] = -inf;
    if (where == 2) p.constraint_lower[0] = p.constraint_upper[0] = inf;
    if (where == 3) p.constraint_lower[0] = p.constraint_upper[0] = -inf;
    // THEN primal_infeasible, split or whole
    for (const bool decompose : {true, false}) {
      Solver s(2, 1, Settings{.decompose = decompose});
      EXPECT_EQ(s.solve(p), Status::primal_infeasible) << "where " << where << " decompose " << decompose;
    }
  }
}

TEST(QpSolver, IterationCapReportsLastIterateAndItsFeasibility) {
  // GIVEN a QP needing several iterations and a cap of 1
  test::Rng rng(11);
  const auto qp = test::random_qp(rng, 10, 30);
  Solver full(10, 30);
  ASSERT_EQ(full.solve(qp.problem), Status::optimal);
  ASSERT_GT(full.result().iterations, 2);
  for (int cap = 1; cap < full.result().iterations; ++cap) {
    Settings settings;
    settings.max_iterations = cap;
    Solver s(10, 30, settings);
    ASSERT_EQ(s.solve(qp.problem), Status::iteration_limit) << cap;
    EXPECT_EQ(s.result().iterations, cap);
    // The feasibility flag agrees with an independent check of the returned x.
    const auto k = kkt_residuals(qp.problem, s.result());
    EXPECT_EQ(s.result().primal_feasible, k.primal_feasibility <= settings.feasibility_tolerance) << cap;
    EXPECT_EQ(s.result().x.size(), 10);
  }
  // A problem that needs no iteration is optimal (and feasible) even with a cap of 1.
  Settings one;
  one.max_iterations = 1;
  Solver s(10, 30, one);
  Problem easy = qp.problem;
  easy.constraint_lower.setConstant(-kInfinity);
  easy.constraint_upper.setConstant(kInfinity);
  easy.variable_lower.setConstant(-kInfinity);
  easy.variable_upper.setConstant(kInfinity);
  EXPECT_EQ(s.solve(easy), Status::optimal);  // no iteration needed
  EXPECT_TRUE(s.result().primal_feasible);
}

TEST(QpSolver, OversizedProblemIsInvalidNotAThrow) {
  Solver s(2, 1);
  Problem p = Problem::sized(3, 0);
  p.hessian.setIdentity();
  EXPECT_EQ(s.solve(p), Status::invalid_problem);
  Problem q = Problem::sized(2, 2);
  q.hessian.setIdentity();
  EXPECT_EQ(s.solve(q), Status::invalid_problem);
  EXPECT_THROW(Solver(0, 0), std::invalid_argument);
  EXPECT_THROW(Solver(kMaxVariables + 1, 0), std::invalid_argument);
  EXPECT_THROW(Solver(3, -1), std::invalid_argument);
}

TEST(QpSolver, SolveAllocatesNothing) {
  // GIVEN a solver sized for n = 30, m = 120 and problems of several sizes (built beforehand)
  test::Rng rng(3);
  std::vector<Problem> problems;
  for (int k = 0; k < 20; ++k) {
    const int n = rng.integer(1, 30);
    problems.push_back(test::random_qp(rng, n, rng.integer(0, 4 * n)).problem);
  }
  Problem infeasible = identity_qp(2, 0, 0);
  infeasible.constraint_matrix << 1, 1, 1, 1;
  infeasible.constraint_lower << 1, 2;
  infeasible.constraint_upper << 1, 2;
  Problem indefinite = Problem::sized(3, 0);
  indefinite.hessian = -Eigen::MatrixXd::Identity(3, 3);
  Solver s(30, 120);
  Settings capped;
  capped.max_iterations = 1;
  Solver c(30, 120, capped);
  // WHEN solving cold, warm, infeasible, indefinite and capped problems THEN no allocation.
  test::AllocationCounter counter;
  int optimal = 0;
  for (const auto& p : problems) {
    optimal += s.solve(p) == Status::optimal;
    optimal += s.solve(p, Start::warm, Hessian::unchanged) == Status::optimal;
    c.solve(p);
  }
  const Status si = s.solve(infeasible);
  const Status sn = s.solve(indefinite);
  const Status sc = c.solve(problems[0]);
  const auto allocations = counter.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(optimal, 40);
  EXPECT_EQ(si, Status::primal_infeasible);
  EXPECT_EQ(sn, Status::not_positive_definite);
  (void)sc;
}

// Rows with at most two non-zeros take the sparse (index, value) path; one extra dense row
// that can never be violated (both sides infinite) sends the same problem down the dense path.
// The iterates must be the same bit for bit: the sparse products are the dense sums without
// their exact-zero terms, including the per-row ||J1' a_j||^2 and ||L^-1 a_j||^2 that the choice
// of the next constraint reads.
TEST(QpSolver, SparseRowPathEqualsDensePath) {
  test::Rng rng(2026);
  for (int nc : {3, 10}) {
    for (int rep = 0; rep < 50; ++rep) {
      const Problem p = test::mpc_shaped_qp(rng, nc);
      const int n = p.num_variables();
      const int m = p.num_constraints();
      Problem dense = Problem::sized(n, m + 1);
      dense.hessian = p.hessian;
      dense.gradient = p.gradient;
      dense.variable_lower = p.variable_lower;
      dense.variable_upper = p.variable_upper;
      dense.constraint_matrix.topRows(m) = p.constraint_matrix;
      for (int k = 0; k < n; ++k) dense.constraint_matrix(m, k) = 1.0 + 0.1 * k;
      dense.constraint_lower.head(m) = p.constraint_lower;
      dense.constraint_upper.head(m) = p.constraint_upper;
      dense.constraint_lower[m] = -std::numeric_limits<double>::infinity();
      dense.constraint_upper[m] = std::numeric_limits<double>::infinity();
      Solver a(n, m);
      Solver b(n, m + 1);
      ASSERT_EQ(a.solve(p), Status::optimal);
      ASSERT_EQ(b.solve(dense), Status::optimal);
      const Result& ra = a.result();
      const Result& rb = b.result();
      ASSERT_EQ(ra.iterations, rb.iterations) << "nc " << nc << " rep " << rep;
      ASSERT_EQ(ra.active_set_size, rb.active_set_size);
      for (int i = 0; i < ra.active_set_size; ++i) EXPECT_EQ(ra.active_set[i], rb.active_set[i]);
      for (int i = 0; i < n; ++i) {
        EXPECT_EQ(ra.x[i], rb.x[i]) << "nc " << nc << " rep " << rep << " i " << i;
        EXPECT_EQ(ra.multipliers_variable[i], rb.multipliers_variable[i]);
      }
      for (int j = 0; j < m; ++j) EXPECT_EQ(ra.multipliers_constraint[j], rb.multipliers_constraint[j]);
      EXPECT_EQ(rb.multipliers_constraint[m], 0.0);
    }
  }
}

}  // namespace
}  // namespace afmpc::qp

namespace afmpc::qp {
namespace {

// The solver keeps the structure of the last A (non-zeros, ||a_j||_1) and reuses it while A is
// bitwise the same. A solver that has seen another A must give exactly the answer of a fresh one,
// whether A changed its values, its sparsity (here to a dense row) or gained a zero row.
TEST(QpSolver, RowStructureIsReusedOnlyForTheSameA) {
  test::Rng rng(77);
  for (int rep = 0; rep < 20; ++rep) {
    const Problem base = test::mpc_shaped_qp(rng, 3);
    Problem scaled = base;  // same sparsity, other values
    scaled.constraint_matrix(4, 1) *= 2.0;
    Problem dense = base;  // row 5 gets three more non-zeros
    for (int k = 6; k < 9; ++k) dense.constraint_matrix(5, k) = 0.25;
    Problem zero_row = base;  // row 2 vanishes; its bounds still admit 0
    zero_row.constraint_matrix.row(2).setZero();
    zero_row.constraint_lower[2] = -1.0;
    zero_row.constraint_upper[2] = 1.0;
    Problem contradictory = zero_row;  // and now they do not: lA > 0
    contradictory.constraint_lower[2] = 0.5;
    Solver reused(9, 9);
    const std::initializer_list<const Problem*> sequence = {&base,     &scaled,        &base, &dense,
                                                            &zero_row, &contradictory, &base};
    for (const Problem* p : sequence) {
      Solver fresh(9, 9);
      const Status expected = fresh.solve(*p);
      ASSERT_EQ(reused.solve(*p), expected) << "rep " << rep;
      const Result& a = reused.result();
      const Result& b = fresh.result();
      ASSERT_EQ(a.iterations, b.iterations) << "rep " << rep;
      for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(a.x[i], b.x[i]) << "rep " << rep << " i " << i;
        EXPECT_EQ(a.multipliers_variable[i], b.multipliers_variable[i]);
        EXPECT_EQ(a.multipliers_constraint[i], b.multipliers_constraint[i]);
      }
    }
    EXPECT_EQ(reused.solve(contradictory), Status::primal_infeasible);
  }
}

// The scan lists the violated free constraints and adds the one with the largest full-step dual
// gain s^2 / ||J2' n||^2, first index on ties, bounds before rows. With H = I, f = 0 and
// separable constraints (mutually orthogonal normals) ||J2' n|| = ||n||, so the gain is the square
// of the distance-scaled violation (bounds: violation, rows: violation / ||a||_2) and the order is
// known in advance; nothing is ever dropped, so the active set is the order of addition.
TEST(QpSolver, ConstraintChoiceIsFirstMaximumBoundsBeforeRows) {
  for (const auto& [n, m] : {std::pair{9, 9}, std::pair{9, 12}, std::pair{10, 9}, std::pair{12, 14}}) {
    Problem p = Problem::sized(n, m);
    p.hessian.setIdentity();
    p.variable_lower[0] = 1.0;        // violation 1
    p.variable_lower[3] = 1.0;        // violation 1
    p.constraint_matrix(0, 7) = 2.0;  // 2 x7 >= 3: 3 / 2 = 1.5
    p.constraint_lower[0] = 3.0;
    p.constraint_matrix(2, 5) = 1.0;  // x5 >= 1: 1
    p.constraint_lower[2] = 1.0;
    p.constraint_matrix(4, 6) = 1.0;  // x6 >= 1: 1
    p.constraint_lower[4] = 1.0;
    p.constraint_matrix(6, 8) = -1.0;  // -x8 <= -1: 1 (upper side)
    p.constraint_upper[6] = -1.0;
    p.constraint_matrix(8, 1) = 1.0;  // x1 >= 0.5: 0.5
    p.constraint_lower[8] = 0.5;
    p.constraint_matrix(3, 2) = 1.0;  // inactive row
    p.constraint_lower[3] = -1.0;
    // H = I splits into one block per variable; the kernel's order is that of one block.
    Solver s(n, m, Settings{.decompose = false});
    ASSERT_EQ(s.solve(p), Status::optimal) << n << " " << m;
    const Result& r = s.result();
    EXPECT_EQ(r.blocks, 1);
    const std::vector<int> expected = {n + 0, 0, 3, n + 2, n + 4, n + 6, n + 8};
    ASSERT_EQ(r.active_set_size, static_cast<int>(expected.size())) << n << " " << m;
    for (std::size_t i = 0; i < expected.size(); ++i)
      EXPECT_EQ(r.active_set[i], expected[i]) << n << " " << m << " " << i;
    EXPECT_EQ(r.iterations, static_cast<int>(expected.size()));
    EXPECT_EQ(r.activity_constraint[6], Activity::upper);
  }
}

}  // namespace
}  // namespace afmpc::qp
