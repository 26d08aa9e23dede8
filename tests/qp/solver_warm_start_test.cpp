// The tests of a warm start (Result::warm_start): when they decline, and that a
// warm solve, declined or not, reaches the cold solve's KKT point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/qp/solver.hpp"
#include "instance_files.hpp"

namespace afmpc::qp {
namespace {

constexpr double kKktTolerance = 1e-9;
// Two KKT points of a strictly convex QP are the same x; 1e-9 relative to |x| leaves room for
// the rounding of two different active-set paths.
constexpr double kAgreement = 1e-9;

// min 1/2 x^2 + f x subject to lb <= x <= 1.
Problem one_variable(double f, double lb) {
  Problem p = Problem::sized(1, 0);
  p.hessian(0, 0) = 1.0;
  p.gradient[0] = f;
  p.variable_lower[0] = lb;
  p.variable_upper[0] = 1.0;
  return p;
}

TEST(QpWarmStart, KeepsASetTheNewMinimiserViolatesAndDeclinesOneItMeets) {
  // GIVEN the optimum x = 1 on the upper bound (x0 = 2).
  Solver s(1, 0);
  ASSERT_EQ(s.solve(one_variable(-2.0, -1.0)), Status::optimal);
  // WHEN x0 = 3 violates the bound again THEN the set is kept.
  ASSERT_EQ(s.solve(one_variable(-3.0, -1.0), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::kept);
  EXPECT_EQ(s.result().warm_start_constraints, 1);
  EXPECT_DOUBLE_EQ(s.result().x[0], 1.0);
  // WHEN x0 = -3 meets the upper bound and violates the lower THEN the solve starts cold.
  ASSERT_EQ(s.solve(one_variable(3.0, -1.0), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::poor_start);
  EXPECT_EQ(s.result().warm_start_constraints, 0);
  EXPECT_DOUBLE_EQ(s.result().x[0], -1.0);
}

// min 1/2 |x|^2 + f'x subject to -10 <= x <= 1 (three variables).
Problem three_variables(double f0, double f1, double f2) {
  Problem p = Problem::sized(3, 0);
  p.hessian.setIdentity();
  p.gradient << f0, f1, f2;
  p.variable_lower.setConstant(-10.0);
  p.variable_upper.setConstant(1.0);
  return p;
}

TEST(QpWarmStart, KeepsASetOfWhichTheNewMinimiserMeetsFewerThanHalf) {
  // GIVEN the optimum x = (1, 1, 1) on three upper bounds (x0 = (2, 2, 2)).
  Solver s(3, 0);
  ASSERT_EQ(s.solve(three_variables(-2.0, -2.0, -2.0)), Status::optimal);
  // WHEN x0 = (3, 3, -0.5) meets one of the three bounds THEN the set is kept, and the met bound
  // is dropped by the dual iteration.
  ASSERT_EQ(s.solve(three_variables(-3.0, -3.0, 0.5), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::kept);
  EXPECT_EQ(s.result().warm_start_met, 1);
  EXPECT_GT(s.result().warm_start_constraints, 0);
  EXPECT_DOUBLE_EQ(s.result().x[0], 1.0);
  EXPECT_DOUBLE_EQ(s.result().x[1], 1.0);
  EXPECT_DOUBLE_EQ(s.result().x[2], -0.5);
  // WHEN, from the three bounds again, x0 = (3, -0.5, -0.5) meets two of them THEN the set is
  // declined and the QP solved cold.
  ASSERT_EQ(s.solve(three_variables(-3.0, -3.0, -2.0), Start::warm, Hessian::unchanged), Status::optimal);
  ASSERT_EQ(s.solve(three_variables(-3.0, 0.5, 0.5), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::poor_start);
  EXPECT_EQ(s.result().warm_start_met, 2);
  EXPECT_EQ(s.result().warm_start_constraints, 0);
  EXPECT_DOUBLE_EQ(s.result().x[0], 1.0);
  EXPECT_DOUBLE_EQ(s.result().x[1], -0.5);
  EXPECT_DOUBLE_EQ(s.result().x[2], -0.5);
}

TEST(QpWarmStart, AFeasibleMinimiserIsTheAnswerWithoutADecline) {
  Solver s(1, 0);
  ASSERT_EQ(s.solve(one_variable(-2.0, -10.0)), Status::optimal);
  // x0 = -3 meets the kept upper bound and every other side: nothing to add, no cold solve.
  ASSERT_EQ(s.solve(one_variable(3.0, -10.0), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::unconstrained);
  EXPECT_EQ(s.result().warm_start_constraints, 0);
  EXPECT_EQ(s.result().iterations, 0);
  EXPECT_DOUBLE_EQ(s.result().x[0], -3.0);
}

// GIVEN a final set {x1, x2 on their upper bounds} that replaced {x0 on its upper bound}
// (|S delta S'| = 3 > max(2, |S| / 2)) THEN the next warm start that reuses the factors is
// declined as unsettled and the QP solved cold to the same answer; one that refactorises H (and so
// is split as a cold solve is) keeps the set.
TEST(QpWarmStart, DeclinesTheSetOfASequenceWhoseSetsDoNotSettle) {
  for (const Hessian hessian : {Hessian::unchanged, Hessian::changed}) {
    const bool reuses = hessian == Hessian::unchanged;
    Solver s(3, 0);
    ASSERT_EQ(s.solve(three_variables(-2.0, 0.0, 0.0)), Status::optimal);
    ASSERT_EQ(s.result().active_set_size, 1);
    ASSERT_EQ(s.solve(three_variables(0.0, -2.0, -2.0)), Status::optimal);
    ASSERT_EQ(s.result().active_set_size, 2);
    ASSERT_EQ(s.solve(three_variables(0.0, -3.0, -3.0), Start::warm, hessian), Status::optimal);
    EXPECT_EQ(s.result().warm_start, reuses ? WarmStartOutcome::unsettled : WarmStartOutcome::kept);
    EXPECT_EQ(s.result().warm_start_constraints, reuses ? 0 : 2);
    EXPECT_EQ(s.result().warm_start_met, 0);
    EXPECT_EQ(s.result().iterations, reuses ? 2 : 0);
    EXPECT_DOUBLE_EQ(s.result().x[0], 0.0);
    EXPECT_DOUBLE_EQ(s.result().x[1], 1.0);
    EXPECT_DOUBLE_EQ(s.result().x[2], 1.0);
    // The same set again settled (S = S'): the next warm start keeps it.
    ASSERT_EQ(s.solve(three_variables(0.0, -4.0, -4.0), Start::warm, hessian), Status::optimal);
    EXPECT_EQ(s.result().warm_start, WarmStartOutcome::kept);
    EXPECT_EQ(s.result().warm_start_constraints, 2);
    EXPECT_EQ(s.result().iterations, 0);
  }
}

// A change of two constraints ({x0} to {x1}) is small enough to keep the set: a closed loop's
// transient releases its bounds one or two at a time.
TEST(QpWarmStart, KeepsTheSetAfterAChangeOfTwoConstraints) {
  Solver s(3, 0);
  ASSERT_EQ(s.solve(three_variables(-2.0, 0.0, 0.0)), Status::optimal);
  ASSERT_EQ(s.solve(three_variables(0.0, -2.0, 0.0)), Status::optimal);
  ASSERT_EQ(s.solve(three_variables(0.0, -3.0, 0.0), Start::warm, Hessian::unchanged), Status::optimal);
  EXPECT_EQ(s.result().warm_start, WarmStartOutcome::kept);
  EXPECT_EQ(s.result().warm_start_constraints, 1);
}

// GIVEN each instance file solved in order, cold and warm (Hessian::unchanged where H repeats, as
// `afmpc qp bench --warm`) THEN both satisfy the KKT certificate and agree; the random-state
// files' previous sets are mostly poor starts (declined), the closed-loop files' never are.
TEST(QpWarmStart, WarmAgreesWithColdOnEveryInstanceFileAndDeclinesOnlyPoorStarts) {
  const auto files = test::instance_files();
  ASSERT_GE(files.size(), 5u);
  for (const auto& file : files) {
    const auto problems = io::read_qp_file(file);
    ASSERT_FALSE(problems.empty());
    Solver cold(problems[0].num_variables(), problems[0].num_constraints());
    Solver warm(problems[0].num_variables(), problems[0].num_constraints());
    int with_set = 0;  // warm solves after a non-empty final active set
    int declined = 0;
    long dropped = 0;
    long cold_work = 0;  // dual iterations
    long warm_work = 0;  // dual iterations and re-added constraints of the start
    double worst_gap = 0.0;
    double worst_kkt = 0.0;
    for (std::size_t k = 0; k < problems.size(); ++k) {
      const auto& p = problems[k];
      const std::string where = file.filename().string() + " #" + std::to_string(k + 1);
      with_set += warm.result().active_set_size > 0 && k > 0;
      ASSERT_EQ(cold.solve(p), Status::optimal) << where;
      const bool same_h = k > 0 && p.hessian == problems[k - 1].hessian;
      ASSERT_EQ(warm.solve(p, Start::warm, same_h ? Hessian::unchanged : Hessian::changed), Status::optimal)
          << where;
      declined += static_cast<int>(declined_warm_start(warm.result().warm_start));
      dropped += warm.result().warm_start_met;
      cold_work += cold.result().iterations;
      warm_work += warm.result().iterations + warm.result().warm_start_constraints;
      const double kkt_cold = kkt_residuals(p, cold.result()).worst();
      const double kkt_warm = kkt_residuals(p, warm.result()).worst();
      ASSERT_LT(kkt_cold, kKktTolerance) << where;
      ASSERT_LT(kkt_warm, kKktTolerance) << where;
      worst_kkt = std::max({worst_kkt, kkt_cold, kkt_warm});
      const auto& xc = cold.result().x;
      const double gap =
          (warm.result().x - xc).lpNorm<Eigen::Infinity>() / (1.0 + xc.lpNorm<Eigen::Infinity>());
      ASSERT_LT(gap, kAgreement) << where;
      worst_gap = std::max(worst_gap, gap);
    }
    std::printf(
        "%s: %zu QPs, worst KKT %.3g; %d warm solves after a non-empty set, %d declined, %ld "
        "set constraints met at x0; mean steps cold %.2f, warm %.2f; worst warm-cold gap %.3g\n",
        file.filename().c_str(), problems.size(), worst_kkt, with_set, declined, dropped,
        static_cast<double>(cold_work) / static_cast<double>(problems.size()),
        static_cast<double>(warm_work) / static_cast<double>(problems.size()), worst_gap);
    if (file.filename().string().starts_with("rand_")) {
      EXPECT_GE(declined, 3 * with_set / 4) << file;
    } else {
      EXPECT_EQ(declined, 0) << file;
    }
  }
}

}  // namespace
}  // namespace afmpc::qp
