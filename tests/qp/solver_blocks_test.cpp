// Block decomposition of the QP solver (Settings::decompose): independent blocks of variables
// (connected components of the coupling graph of H's lower triangle and the rows of A) are solved
// as QPs of their own. The combined answer must be the answer of the undecomposed solve.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "afmpc/qp/solver.hpp"
#include "random_qp.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc::qp {
namespace {

using test::Rng;

constexpr std::uint64_t kSeed = 20250117;
constexpr double kKktTolerance = 1e-9;

Settings with_decompose(bool decompose, int max_iterations = 0) {
  Settings s;
  s.decompose = decompose;
  s.max_iterations = max_iterations;
  return s;
}

/// Blocks of a solve (Settings::decompose): one that factorises H is split into its components;
/// one that reuses a kept factorisation (Hessian::unchanged after a good solve) is solved whole.
// A solve that factorises H splits; one that reuses the factors does not, unless it declined a
// warm start and so is a cold solve.
int expected_blocks(Hessian h, int components, const Result& r) {
  return h == Hessian::changed || declined_warm_start(r.warm_start) ? components : 1;
}

double inf_norm(const Eigen::VectorXd& v) { return v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0; }

std::vector<int> random_permutation(Rng& rng, int n) {
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  for (int i = n - 1; i > 0; --i)
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(rng.integer(0, i))]);
  return p;
}

// --- Coupling graph, computed independently of the solver.

/// Component label per variable (labels numbered in order of their smallest variable) of the
/// graph with an edge i - k for H(i, k) != 0, i > k, and for two non-zeros in one row of A.
std::vector<int> component_labels(const Problem& p, int& count) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  };
  const auto unite = [&](int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); };
  for (int k = 0; k < n; ++k)
    for (int i = k + 1; i < n; ++i)
      if (p.hessian(i, k) != 0.0) unite(i, k);
  for (int j = 0; j < m; ++j) {
    int first = -1;
    for (int k = 0; k < n; ++k) {
      if (p.constraint_matrix(j, k) == 0.0) continue;
      if (first < 0) {
        first = k;
      } else {
        unite(first, k);
      }
    }
  }
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  std::vector<int> root_label(static_cast<std::size_t>(n), -1);
  count = 0;
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    if (root_label[static_cast<std::size_t>(r)] < 0) root_label[static_cast<std::size_t>(r)] = count++;
    label[static_cast<std::size_t>(i)] = root_label[static_cast<std::size_t>(r)];
  }
  return label;
}

int component_count(const Problem& p) {
  int count = 0;
  component_labels(p, count);
  return count;
}

/// The sizes the solver has a compile-time kernel for: n = 9 (any m) and n = m = 3.
bool fixed_size(int n, int m) { return n == 9 || (n == 3 && m == 3); }

/// Blocks a solve that factorises H is split into (Settings::decompose): the components, except
/// that a QP of a size with a compile-time kernel stays whole unless every component has one too
/// (the hover MPC's n = m = 3 axes). A row goes with the component of its first non-zero, a zero
/// row with component 0.
int split_blocks(const Problem& p) {
  int count = 0;
  const std::vector<int> label = component_labels(p, count);
  if (count == 1 || !fixed_size(p.num_variables(), p.num_constraints())) return count;
  std::vector<int> vars(static_cast<std::size_t>(count), 0);
  std::vector<int> rows(static_cast<std::size_t>(count), 0);
  for (int i = 0; i < p.num_variables(); ++i)
    ++vars[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])];
  for (int j = 0; j < p.num_constraints(); ++j) {
    int first = 0;
    while (first < p.num_variables() && p.constraint_matrix(j, first) == 0.0) ++first;
    ++rows[first < p.num_variables() ? static_cast<std::size_t>(label[static_cast<std::size_t>(first)]) : 0];
  }
  for (int c = 0; c < count; ++c)
    if (!fixed_size(vars[static_cast<std::size_t>(c)], rows[static_cast<std::size_t>(c)])) return 1;
  return count;
}

/// One component as a QP of its own: its variables and the rows touching them, both ascending.
struct SubQp {
  Problem problem;
  std::vector<int> vars;
  std::vector<int> rows;
};

std::vector<SubQp> split_into_components(const Problem& p) {
  int count = 0;
  const std::vector<int> label = component_labels(p, count);
  const int n = p.num_variables();
  const int m = p.num_constraints();
  std::vector<SubQp> out(static_cast<std::size_t>(count));
  for (int i = 0; i < n; ++i)
    out[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])].vars.push_back(i);
  for (int j = 0; j < m; ++j) {
    for (int k = 0; k < n; ++k) {
      if (p.constraint_matrix(j, k) != 0.0) {
        out[static_cast<std::size_t>(label[static_cast<std::size_t>(k)])].rows.push_back(j);
        break;
      }
    }
  }
  for (SubQp& s : out) {
    const int nb = static_cast<int>(s.vars.size());
    const int mb = static_cast<int>(s.rows.size());
    s.problem = Problem::sized(nb, mb);
    for (int a = 0; a < nb; ++a) {
      const int ga = s.vars[static_cast<std::size_t>(a)];
      s.problem.gradient[a] = p.gradient[ga];
      s.problem.variable_lower[a] = p.variable_lower[ga];
      s.problem.variable_upper[a] = p.variable_upper[ga];
      for (int b = 0; b < nb; ++b)
        s.problem.hessian(a, b) = p.hessian(ga, s.vars[static_cast<std::size_t>(b)]);
    }
    for (int r = 0; r < mb; ++r) {
      const int gr = s.rows[static_cast<std::size_t>(r)];
      s.problem.constraint_lower[r] = p.constraint_lower[gr];
      s.problem.constraint_upper[r] = p.constraint_upper[gr];
      for (int a = 0; a < nb; ++a)
        s.problem.constraint_matrix(r, a) = p.constraint_matrix(gr, s.vars[static_cast<std::size_t>(a)]);
    }
  }
  return out;
}

// --- Decomposable random QPs.

/// Independent random QPs embedded into one, variables and rows permuted.
struct BlockQp {
  Problem problem;
  Eigen::VectorXd solution;  ///< x* (every part's x* at its variables)
  int parts = 0;
};

/// interleave: variable k of part b at the k-th round of a round-robin over the parts (the MPC's
/// 3k + axis layout); otherwise a random permutation. zero_rows all-zero rows (0 within their
/// sides) are mixed in; all rows are randomly permuted.
BlockQp embed(Rng& rng, const std::vector<test::RandomQp>& parts, bool interleave, int zero_rows) {
  int n = 0;
  int m = zero_rows;
  for (const auto& q : parts) {
    n += q.problem.num_variables();
    m += q.problem.num_constraints();
  }
  std::vector<std::vector<int>> var(parts.size());
  if (interleave) {
    int next = 0;
    for (int k = 0; next < n; ++k)
      for (std::size_t b = 0; b < parts.size(); ++b)
        if (k < parts[b].problem.num_variables()) var[b].push_back(next++);
  } else {
    const std::vector<int> perm = random_permutation(rng, n);
    std::size_t next = 0;
    for (std::size_t b = 0; b < parts.size(); ++b)
      for (int i = 0; i < parts[b].problem.num_variables(); ++i) var[b].push_back(perm[next++]);
  }
  const std::vector<int> row_perm = random_permutation(rng, m);
  std::size_t next_row = 0;
  BlockQp out;
  out.parts = static_cast<int>(parts.size());
  out.problem = Problem::sized(n, m);
  out.solution = Eigen::VectorXd::Zero(n);
  Problem& p = out.problem;
  for (std::size_t b = 0; b < parts.size(); ++b) {
    const Problem& q = parts[b].problem;
    const auto& v = var[b];
    for (int i = 0; i < q.num_variables(); ++i) {
      const int gi = v[static_cast<std::size_t>(i)];
      p.gradient[gi] = q.gradient[i];
      p.variable_lower[gi] = q.variable_lower[i];
      p.variable_upper[gi] = q.variable_upper[i];
      out.solution[gi] = parts[b].solution[i];
      for (int k = 0; k < q.num_variables(); ++k)
        p.hessian(gi, v[static_cast<std::size_t>(k)]) = q.hessian(i, k);
    }
    for (int r = 0; r < q.num_constraints(); ++r) {
      const int gr = row_perm[next_row++];
      p.constraint_lower[gr] = q.constraint_lower[r];
      p.constraint_upper[gr] = q.constraint_upper[r];
      for (int k = 0; k < q.num_variables(); ++k)
        p.constraint_matrix(gr, v[static_cast<std::size_t>(k)]) = q.constraint_matrix(r, k);
    }
  }
  for (int z = 0; z < zero_rows; ++z) {
    const int gr = row_perm[next_row++];
    if (rng.chance(0.25)) {
      p.constraint_lower[gr] = p.constraint_upper[gr] = 0.0;
    } else {
      p.constraint_lower[gr] = rng.chance(0.3) ? -kInfinity : -rng.uniform(0.0, 1.0);
      p.constraint_upper[gr] = rng.chance(0.3) ? kInfinity : rng.uniform(0.0, 1.0);
    }
  }
  return out;
}

/// 2..max_parts random parts of 1..8 variables and 0..2 nb rows each (n <= 48, m <= 96 + 2).
BlockQp random_block_qp(Rng& rng, int max_parts = 6) {
  const int k = rng.integer(2, max_parts);
  std::vector<test::RandomQp> parts;
  for (int b = 0; b < k; ++b) {
    const int nb = rng.integer(1, 8);
    parts.push_back(test::random_qp(rng, nb, rng.integer(0, 2 * nb)));
  }
  const bool interleave = rng.chance(0.5);
  const int zero_rows = rng.chance(0.3) ? rng.integer(1, 2) : 0;
  return embed(rng, parts, interleave, zero_rows);
}

/// The condensed hover-model MPC shape with the axes decoupled: variable 3k + a is input k of axis
/// a, H has one SPD block per axis, and the rate rows u_k - u_{k-1} stay within one axis.
Problem axis_split_mpc(Rng& rng, int nc) {
  Problem p = test::mpc_shaped_qp(rng, nc);
  p.hessian.setZero();
  for (int a = 0; a < 3; ++a) {
    const Eigen::MatrixXd hb = test::random_spd(rng, nc, 0.05) * 1000.0;
    for (int k = 0; k < nc; ++k)
      for (int l = 0; l < nc; ++l) p.hessian(3 * k + a, 3 * l + a) = hb(k, l);
  }
  return p;
}

// --- Result comparisons.

/// Same x (relative x_tolerance), multipliers (relative lambda_tolerance) and, wherever a
/// multiplier is clearly non-zero, the same activity. lambda_tolerance = kInfinity: x only (for
/// QPs whose multipliers are not unique).
testing::AssertionResult same_solution(const Problem& p, const Result& a, const Result& b, double x_tolerance,
                                       double lambda_tolerance) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  if (a.x.size() != n || b.x.size() != n || a.multipliers_variable.size() != n ||
      b.multipliers_variable.size() != n || a.multipliers_constraint.size() != m ||
      b.multipliers_constraint.size() != m) {
    return testing::AssertionFailure() << "result sizes differ from n = " << n << ", m = " << m;
  }
  const Eigen::VectorXd xa = a.x;
  const Eigen::VectorXd xb = b.x;
  const double dx = inf_norm(xa - xb);
  if (!(dx <= x_tolerance * (1.0 + inf_norm(xb)))) return testing::AssertionFailure() << "|dx| = " << dx;
  const Eigen::VectorXd la = a.multipliers_variable;
  const Eigen::VectorXd lb = b.multipliers_variable;
  const Eigen::VectorXd ma = a.multipliers_constraint;
  const Eigen::VectorXd mb = b.multipliers_constraint;
  const double scale = 1.0 + std::max(inf_norm(lb), inf_norm(mb));
  if (lambda_tolerance == kInfinity) return testing::AssertionSuccess();  // x only
  const double dl = std::max(inf_norm(la - lb), inf_norm(ma - mb));
  if (!(dl <= lambda_tolerance * scale)) return testing::AssertionFailure() << "|d lambda| = " << dl;
  for (int i = 0; i < n; ++i) {
    if (std::abs(lb[i]) > 1e-6 && a.activity_variable[static_cast<std::size_t>(i)] !=
                                      b.activity_variable[static_cast<std::size_t>(i)]) {
      return testing::AssertionFailure() << "activity of bound " << i << " differs";
    }
  }
  for (int j = 0; j < m; ++j) {
    if (std::abs(mb[j]) > 1e-6 && a.activity_constraint[static_cast<std::size_t>(j)] !=
                                      b.activity_constraint[static_cast<std::size_t>(j)]) {
      return testing::AssertionFailure() << "activity of row " << j << " differs";
    }
  }
  return testing::AssertionSuccess();
}

/// The active set holds distinct global indices (i < n bound of x_i, n + j row j) whose
/// activities are set, no other activity is set, and only active constraints have multipliers.
testing::AssertionResult active_set_consistent(const Problem& p, const Result& r) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  std::vector<char> seen(static_cast<std::size_t>(n + m), 0);
  if (r.active_set_size < 0 || r.active_set_size > kMaxVariables)
    return testing::AssertionFailure() << "active_set_size " << r.active_set_size;
  for (int i = 0; i < r.active_set_size; ++i) {
    const int c = r.active_set[static_cast<std::size_t>(i)];
    if (c < 0 || c >= n + m) return testing::AssertionFailure() << "active index " << c << " out of range";
    if (seen[static_cast<std::size_t>(c)])
      return testing::AssertionFailure() << "active index " << c << " twice";
    seen[static_cast<std::size_t>(c)] = 1;
  }
  for (int c = 0; c < n + m; ++c) {
    const Activity a = c < n ? r.activity_variable[static_cast<std::size_t>(c)]
                             : r.activity_constraint[static_cast<std::size_t>(c - n)];
    const double lambda = c < n ? r.multipliers_variable[c] : r.multipliers_constraint[c - n];
    if ((a != Activity::inactive) != (seen[static_cast<std::size_t>(c)] != 0))
      return testing::AssertionFailure()
             << "activity of constraint " << c << " disagrees with the active set";
    if (lambda != 0.0 && !seen[static_cast<std::size_t>(c)])
      return testing::AssertionFailure() << "inactive constraint " << c << " has multiplier " << lambda;
    if (a == Activity::lower && lambda > 0.0)
      return testing::AssertionFailure() << "lower side, lambda > 0 at " << c;
    if (a == Activity::upper && lambda < 0.0)
      return testing::AssertionFailure() << "upper side, lambda < 0 at " << c;
  }
  return testing::AssertionSuccess();
}

// ------------------------------------------------------------------------------------------------

TEST(QpSolverBlocks, RandomBlockDiagonalQpsMatchTheUndecomposedSolve) {
  // GIVEN 2..6 independent random QPs (1..8 variables, 0..2 nb rows each) embedded into one QP
  // with interleaved or permuted variables, permuted rows and a few zero rows
  // WHEN solved with decompose = true and = false
  // THEN both are optimal at x*, agree in x, multipliers and (clear) activities, and the
  // decomposed solve reports the number of connected components as its blocks.
  Solver decomposed(kMaxVariables, kMaxConstraints, with_decompose(true));
  Solver whole(kMaxVariables, kMaxConstraints, with_decompose(false));
  long iterations_decomposed = 0;
  long iterations_whole = 0;
  int separable = 0;
  long rewarm_iterations = 0;
  double worst = 0.0;
  constexpr int kTrials = 600;
  for (int trial = 0; trial < kTrials; ++trial) {
    Rng rng(test::trial_seed(kSeed, static_cast<std::uint64_t>(trial)));
    const BlockQp qp = random_block_qp(rng);
    const Problem& p = qp.problem;
    EXPECT_EQ(component_count(p), qp.parts) << "trial " << trial;  // each random part has a dense H
    const int components = split_blocks(p);
    separable += component_count(p) > 1;
    ASSERT_EQ(whole.solve(p), Status::optimal) << "trial " << trial;
    ASSERT_EQ(decomposed.solve(p), Status::optimal) << "trial " << trial;
    const Result& rd = decomposed.result();
    const Result& rw = whole.result();
    EXPECT_EQ(rd.blocks, components) << "trial " << trial << " n " << p.num_variables() << " m "
                                     << p.num_constraints();
    EXPECT_EQ(rw.blocks, 1) << "trial " << trial;
    ASSERT_TRUE(same_solution(p, rd, rw, 1e-9, 1e-8)) << "trial " << trial;
    ASSERT_TRUE(active_set_consistent(p, rd)) << "trial " << trial;
    const auto k = kkt_residuals(p, rd);
    ASSERT_LT(k.worst(), kKktTolerance)
        << "trial " << trial << " stat " << k.stationarity << " prim " << k.primal_feasibility << " dual "
        << k.dual_feasibility << " comp " << k.complementarity;
    ASSERT_LT(inf_norm(Eigen::VectorXd(rd.x) - qp.solution), 1e-7) << "trial " << trial;
    EXPECT_TRUE(rd.primal_feasible) << "trial " << trial;
    EXPECT_EQ(rd.warm_start_constraints, 0);
    worst = std::max(worst, k.worst());
    iterations_decomposed += rd.iterations;
    iterations_whole += rw.iterations;
    // Re-solving the same QP warm (H refactorised, so split again) starts from its own optimal
    // active set: every constraint of it with a clearly non-zero multiplier is kept, and only a
    // degenerate one (zero multiplier, dropped or not by rounding) may cost an iteration. The QP
    // is solved cold once more first, so that the last two final sets agree (a set that replaced
    // the previous trial's is declined as unsettled: QpWarmStart).
    const Result cold_decomposed = rd;
    const Result cold_whole = rw;
    for (Solver* t : {&decomposed, &whole}) {
      const Result& before = t == &decomposed ? cold_decomposed : cold_whole;
      const char* which = t == &decomposed ? " decomposed" : " whole";
      int clear = 0;
      for (int i = 0; i < before.active_set_size; ++i) {
        const int c = before.active_set[static_cast<std::size_t>(i)];
        const int n = p.num_variables();
        clear +=
            std::abs(c < n ? before.multipliers_variable[c] : before.multipliers_constraint[c - n]) > 1e-9;
      }
      ASSERT_EQ(t->solve(p), Status::optimal) << "trial " << trial;
      ASSERT_EQ(t->solve(p, Start::warm, Hessian::changed), Status::optimal) << "trial " << trial;
      const Result& again = t->result();
      EXPECT_EQ(again.warm_start,
                before.active_set_size > 0 ? WarmStartOutcome::kept : WarmStartOutcome::cold)
          << "trial " << trial << which;
      EXPECT_LE(again.iterations, before.active_set_size - clear) << "trial " << trial << which;
      EXPECT_GE(again.warm_start_constraints, clear) << "trial " << trial << which;
      EXPECT_LE(again.warm_start_constraints, before.active_set_size) << "trial " << trial << which;
      EXPECT_EQ(again.blocks, t == &decomposed ? components : 1);
      ASSERT_TRUE(same_solution(p, again, cold_whole, 1e-9, 1e-8)) << "trial " << trial;
      rewarm_iterations += again.iterations;
    }
  }
  EXPECT_EQ(separable, kTrials);
  std::printf("%d block QPs: worst KKT %.3g, iterations decomposed %ld, whole %ld, warm re-solves %ld\n",
              kTrials, worst, iterations_decomposed, iterations_whole, rewarm_iterations);
}

TEST(QpSolverBlocks, BlockCountFollowsTheCouplingGraph) {
  // GIVEN H = I (n = 5) and rows added one after the other
  Problem p = Problem::sized(5, 0);
  p.hessian.setIdentity();
  p.gradient << 1, -2, 3, -4, 5;
  Solver s(5, 3, with_decompose(true));
  Solver off(5, 3, with_decompose(false));
  const auto check = [&](const Problem& q, int expected_blocks, const char* what) {
    ASSERT_EQ(component_count(q), expected_blocks) << what;  // the test's own graph agrees
    ASSERT_EQ(s.solve(q), Status::optimal) << what;
    ASSERT_EQ(off.solve(q), Status::optimal) << what;
    EXPECT_EQ(s.result().blocks, expected_blocks) << what;
    EXPECT_EQ(off.result().blocks, 1) << what;
    EXPECT_TRUE(same_solution(q, s.result(), off.result(), 1e-12, 1e-12)) << what;
    EXPECT_TRUE(active_set_consistent(q, s.result())) << what;
  };
  check(p, 5, "H = I, no rows");
  EXPECT_EQ(Eigen::VectorXd(s.result().x), -p.gradient);

  Problem row = Problem::sized(5, 1);
  row.hessian.setIdentity();
  row.gradient = p.gradient;
  row.constraint_matrix.row(0) << 1, 1, 0, 0, 0;
  row.constraint_lower[0] = 2.0;  // active: x0 + x1 >= 2 against -1 + 2 = 1
  check(row, 4, "row [1 1 0 0 0]");
  EXPECT_EQ(s.result().activity_constraint[0], Activity::lower);

  Problem single = row;  // a row with one non-zero couples nothing
  single.constraint_matrix.row(0) << 0, 0, 3, 0, 0;
  single.constraint_lower[0] = -6.0;
  check(single, 5, "row [0 0 3 0 0]");

  Problem zero = row;  // a zero row belongs to no variable
  zero.constraint_matrix.row(0).setZero();
  zero.constraint_lower[0] = -1.0;
  zero.constraint_upper[0] = 1.0;
  check(zero, 5, "zero row");

  Problem chain = Problem::sized(5, 3);
  chain.hessian.setIdentity();
  chain.gradient = p.gradient;
  chain.constraint_matrix.row(0) << 1, 1, 0, 0, 0;
  chain.constraint_matrix.row(1) << 0, 1, 0, 0, 1;  // {0, 1, 4}
  chain.constraint_lower << 2.0, -kInfinity, -kInfinity;
  chain.constraint_upper << kInfinity, 1.0, kInfinity;
  check(chain, 3, "rows {0,1} and {1,4}");
  chain.constraint_matrix.row(2) << 0, 0, 1, 1, 0;  // and {2, 3}
  check(chain, 2, "rows {0,1}, {1,4}, {2,3}");

  // The lower triangle of H couples; an entry only in the upper triangle is not read at all.
  Problem lower = p;
  lower.hessian(3, 2) = 0.5;
  check(lower, 4, "H(3, 2) != 0");
  Problem upper = p;
  upper.hessian(2, 3) = 0.5;
  check(upper, 5, "H(2, 3) != 0 only");
  EXPECT_EQ(Eigen::VectorXd(s.result().x), -p.gradient);  // solved as H = I

  // A tridiagonal H joins everything.
  Problem tri = p;
  for (int i = 1; i < 5; ++i) tri.hessian(i, i - 1) = tri.hessian(i - 1, i) = 0.3;
  check(tri, 1, "tridiagonal H");

  // decompose = false never splits.
  ASSERT_EQ(off.solve(p), Status::optimal);
  EXPECT_EQ(off.result().blocks, 1);

  // A NaN in the upper triangle is never read: it neither couples nor invalidates.
  Problem nan_upper = p;
  nan_upper.hessian(1, 4) = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(s.solve(nan_upper), Status::optimal);
  EXPECT_EQ(s.result().blocks, 5);
  EXPECT_EQ(Eigen::VectorXd(s.result().x), -p.gradient);
  // In the lower triangle it is an invalid problem.
  Problem nan_lower = p;
  nan_lower.hessian(4, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.solve(nan_lower), Status::invalid_problem);
  EXPECT_EQ(off.solve(nan_lower), Status::invalid_problem);
}

TEST(QpSolverBlocks, ManySmallBlocksAtFullCapacity) {
  // GIVEN n = kMaxVariables with a diagonal H and m = kMaxConstraints rows of one or two
  // non-zeros (and some zero rows), feasible around a point x0: up to 48 blocks
  // THEN the decomposed solve equals the undecomposed one and counts the components.
  const int n = kMaxVariables;
  const int m = kMaxConstraints;
  Solver s(n, m, with_decompose(true));
  Solver off(n, m, with_decompose(false));
  int most = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Rng rng(test::trial_seed(kSeed + 9, static_cast<std::uint64_t>(trial)));
    Problem p = Problem::sized(n, m);
    Eigen::VectorXd x0(n);
    for (int i = 0; i < n; ++i) {
      x0[i] = rng.uniform(-1.0, 1.0);
      p.hessian(i, i) = rng.uniform(0.5, 2.0);
      p.gradient[i] = rng.uniform(-3.0, 3.0);
      p.variable_lower[i] = rng.chance(0.5) ? -kInfinity : x0[i] - rng.uniform(0.0, 1.0);
      p.variable_upper[i] = rng.chance(0.5) ? kInfinity : x0[i] + rng.uniform(0.0, 1.0);
    }
    // A few H couplings (lower triangle only: the upper one is not read).
    const int h_pairs = rng.integer(0, 4);
    for (int e = 0; e < h_pairs; ++e) {
      const int i = rng.integer(1, n - 1);
      p.hessian(i, rng.integer(0, i - 1)) = rng.uniform(-0.2, 0.2);
    }
    const double p_pair = rng.uniform(0.0, 0.05);  // mostly single-entry rows: many blocks
    for (int j = 0; j < m; ++j) {
      if (rng.chance(0.05)) {  // zero row
        p.constraint_lower[j] = -rng.uniform(0.0, 1.0);
        p.constraint_upper[j] = rng.uniform(0.0, 1.0);
        continue;
      }
      p.constraint_matrix(j, rng.integer(0, n - 1)) = rng.uniform(0.5, 2.0);
      if (rng.chance(p_pair)) p.constraint_matrix(j, rng.integer(0, n - 1)) += rng.uniform(-1.0, 1.0);
      const double v = p.constraint_matrix.row(j).dot(x0);
      p.constraint_lower[j] = rng.chance(0.5) ? -kInfinity : v - rng.uniform(0.0, 0.5);
      p.constraint_upper[j] = rng.chance(0.5) ? kInfinity : v + rng.uniform(0.0, 0.5);
    }
    // The lower-triangle solve sees H = tril(H) + tril(H, -1)'; the KKT check needs that H.
    Eigen::MatrixXd h = p.hessian.triangularView<Eigen::Lower>();
    h += p.hessian.triangularView<Eigen::StrictlyLower>().transpose();
    p.hessian = h;
    const int components = split_blocks(p);
    most = std::max(most, components);
    ASSERT_EQ(off.solve(p), Status::optimal) << "trial " << trial;
    ASSERT_EQ(s.solve(p, Start::warm), Status::optimal) << "trial " << trial;
    EXPECT_EQ(s.result().blocks, components) << "trial " << trial;
    // (two rows may share a normal: x only)
    ASSERT_TRUE(same_solution(p, s.result(), off.result(), 1e-9, kInfinity)) << "trial " << trial;
    ASSERT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance) << "trial " << trial;
    ASSERT_TRUE(active_set_consistent(p, s.result())) << "trial " << trial;
  }
  EXPECT_GT(most, 20);
}

TEST(QpSolverBlocks, ActiveSetHoldsGlobalIndices) {
  // GIVEN H = I, f = 0, n = 5: a zero row 0, row 1 x0 + x1 >= 2 and the bound x3 >= 1
  // THEN x = (1, 1, 0, 1, 0), the active set is {bound 3, row 1} = {3, 5 + 1} as global indices,
  // with lambda = -1 (lower sides), in 4 blocks ({0, 1}, {2}, {3}, {4}).
  Problem p = Problem::sized(5, 2);
  p.hessian.setIdentity();
  p.constraint_lower[0] = -1.0;
  p.constraint_upper[0] = 1.0;
  p.constraint_matrix.row(1) << 1, 1, 0, 0, 0;
  p.constraint_lower[1] = 2.0;
  p.variable_lower[3] = 1.0;
  for (const bool decompose : {true, false}) {
    Solver s(5, 2, with_decompose(decompose));
    ASSERT_EQ(s.solve(p), Status::optimal);
    const Result& r = s.result();
    EXPECT_EQ(r.blocks, decompose ? 4 : 1);
    Eigen::VectorXd expected(5);
    expected << 1, 1, 0, 1, 0;
    EXPECT_LT(inf_norm(Eigen::VectorXd(r.x) - expected), 1e-14) << decompose;
    ASSERT_EQ(r.active_set_size, 2) << decompose;
    std::vector<int> active(r.active_set.begin(), r.active_set.begin() + 2);
    std::sort(active.begin(), active.end());
    EXPECT_EQ(active, (std::vector<int>{3, 6})) << decompose;
    EXPECT_EQ(r.activity_variable[3], Activity::lower);
    EXPECT_EQ(r.activity_constraint[1], Activity::lower);
    EXPECT_EQ(r.activity_constraint[0], Activity::inactive);
    EXPECT_NEAR(r.multipliers_variable[3], -1.0, 1e-14);
    EXPECT_NEAR(r.multipliers_constraint[1], -1.0, 1e-14);
    EXPECT_EQ(r.multipliers_constraint[0], 0.0);
    EXPECT_TRUE(active_set_consistent(p, r));
    EXPECT_LT(kkt_residuals(p, r).worst(), kKktTolerance);
  }
}

TEST(QpSolverBlocks, HoverMpcShapeSplitsIntoItsThreeAxes) {
  // GIVEN the n = 9 / m = 9 (Nc = 3, the compile-time kernel's size) and n = 30 MPC shapes with
  // decoupled axes THEN 3 blocks whenever H is factorised (cold, or warm with Hessian::changed),
  // and always the same answer as the undecomposed solve (also warm with Hessian::unchanged).
  for (const int nc : {3, 10}) {
    const int n = 3 * nc;
    Solver s(n, n, with_decompose(true));
    Solver off(n, n, with_decompose(false));
    for (int rep = 0; rep < 100; ++rep) {
      Rng rng(test::trial_seed(kSeed + 1, static_cast<std::uint64_t>(rep + 1000 * nc)));
      const Problem p = axis_split_mpc(rng, nc);
      ASSERT_EQ(component_count(p), 3);
      for (const auto& [start, h] :
           {std::pair{Start::cold, Hessian::changed}, std::pair{Start::warm, Hessian::changed},
            std::pair{Start::warm, Hessian::unchanged}}) {
        ASSERT_EQ(off.solve(p), Status::optimal) << "nc " << nc << " rep " << rep;
        ASSERT_EQ(s.solve(p, start, h), Status::optimal) << "nc " << nc << " rep " << rep;
        EXPECT_EQ(s.result().blocks, expected_blocks(h, 3, s.result())) << "nc " << nc << " rep " << rep;
        // (rows 0..2 have the normals of bounds 0..2: the multipliers need not be unique)
        ASSERT_TRUE(same_solution(p, s.result(), off.result(), 1e-9, kInfinity))
            << "nc " << nc << " rep " << rep;
        ASSERT_LT(kkt_residuals(p, s.result()).worst(), kKktTolerance) << "nc " << nc << " rep " << rep;
      }
    }
  }
}

// Two blocks of two variables, interleaved: block 0 = {x0, x2} with row 0, block 1 = {x1, x3}
// with row 1, plus zero rows 2.. (0 within their sides).
Problem two_blocks(int zero_rows = 0) {
  Problem p = Problem::sized(4, 2 + zero_rows);
  p.hessian << 2, 0, 0.5, 0, 0, 3, 0, -1, 0.5, 0, 1, 0, 0, -1, 0, 2;
  p.gradient << -1, 2, -3, 1;
  p.constraint_matrix.row(0) << 1, 0, 1, 0;
  p.constraint_upper[0] = 1.0;
  p.constraint_matrix.row(1) << 0, 1, 0, -1;
  p.constraint_lower[1] = -0.5;
  p.constraint_upper[1] = 0.5;
  p.variable_lower.setConstant(-2.0);
  p.variable_upper.setConstant(2.0);
  for (int z = 0; z < zero_rows; ++z) {
    p.constraint_lower[2 + z] = -1.0;
    p.constraint_upper[2 + z] = 1.0;
  }
  return p;
}

/// After a failed solve the result carries nothing: x = 0 (size n), no multipliers, empty set.
testing::AssertionResult empty_result(const Problem& p, const Result& r) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  if (r.x.size() != n) return testing::AssertionFailure() << "x has size " << r.x.size();
  for (int i = 0; i < n; ++i) {
    if (r.x[i] != 0.0) return testing::AssertionFailure() << "x[" << i << "] = " << r.x[i];
    if (r.multipliers_variable.size() == n && r.multipliers_variable[i] != 0.0)
      return testing::AssertionFailure() << "bound multiplier " << i << " = " << r.multipliers_variable[i];
    if (r.activity_variable[static_cast<std::size_t>(i)] != Activity::inactive)
      return testing::AssertionFailure() << "bound " << i << " active";
  }
  for (int j = 0; j < m; ++j) {
    if (r.multipliers_constraint.size() == m && r.multipliers_constraint[j] != 0.0)
      return testing::AssertionFailure() << "row multiplier " << j << " = " << r.multipliers_constraint[j];
    if (r.activity_constraint[static_cast<std::size_t>(j)] != Activity::inactive)
      return testing::AssertionFailure() << "row " << j << " active";
  }
  if (r.active_set_size != 0) return testing::AssertionFailure() << "active_set_size " << r.active_set_size;
  return testing::AssertionSuccess();
}

TEST(QpSolverBlocks, BlockStatusesCombineByPrecedence) {
  // invalid_problem > not_positive_definite > primal_infeasible > iteration_limit > optimal,
  // whichever block fails; decompose = false gives the same statuses on these problems.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto npd = [](Problem& p, int a, int b) {  // make the 2x2 block {a, b} indefinite
    p.hessian(a, a) = p.hessian(b, b) = 1.0;
    p.hessian(a, b) = p.hessian(b, a) = 2.0;
  };
  struct Case {
    const char* name;
    Problem problem;
    Status expected;
  };
  std::vector<Case> cases;
  cases.push_back({"good", two_blocks(), Status::optimal});
  {
    Problem p = two_blocks();
    p.variable_lower[2] = 1.0;
    p.variable_upper[2] = 0.0;  // lb > ub in block 0
    cases.push_back({"lb > ub in block 0", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks();
    p.variable_lower[3] = 1.0;
    p.variable_upper[3] = 0.0;  // lb > ub in block 1
    cases.push_back({"lb > ub in block 1", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks();
    p.constraint_lower[1] = 1.0;  // lA > uA in block 1
    cases.push_back({"lA > uA in block 1", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks(1);  // row 2 = 2 (x1 - x3) >= 3 contradicts row 1's x1 - x3 <= 0.5
    p.constraint_matrix.row(2) << 0, 2, 0, -2;
    p.constraint_lower[2] = 3.0;
    p.constraint_upper[2] = kInfinity;
    cases.push_back({"contradictory rows in block 1", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks();
    p.constraint_lower[0] = 4.5;  // x0 + x2 >= 4.5 with x <= 2: found by iterations
    cases.push_back({"row against bounds in block 0", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks();
    npd(p, 0, 2);
    cases.push_back({"indefinite block 0", p, Status::not_positive_definite});
  }
  {
    Problem p = two_blocks();
    npd(p, 1, 3);
    cases.push_back({"indefinite block 1", p, Status::not_positive_definite});
  }
  {
    Problem p = two_blocks();
    npd(p, 1, 3);
    p.variable_lower[0] = 1.0;
    p.variable_upper[0] = 0.0;
    cases.push_back({"infeasible block 0, indefinite block 1", p, Status::not_positive_definite});
  }
  {
    Problem p = two_blocks();
    npd(p, 0, 2);
    p.gradient[3] = nan;
    cases.push_back({"indefinite block 0, NaN f in block 1", p, Status::invalid_problem});
  }
  {
    Problem p = two_blocks();
    npd(p, 1, 3);
    p.gradient[0] = nan;
    cases.push_back({"NaN f in block 0, indefinite block 1", p, Status::invalid_problem});
  }
  {
    Problem p = two_blocks();
    p.variable_lower[1] = 1.0;
    p.variable_upper[1] = 0.0;
    p.variable_upper[2] = nan;
    cases.push_back({"NaN bound in block 0, infeasible block 1", p, Status::invalid_problem});
  }
  {
    Problem p = two_blocks();
    p.constraint_matrix(1, 3) = nan;
    cases.push_back({"NaN in block 1's row", p, Status::invalid_problem});
  }
  {
    Problem p = two_blocks();
    p.hessian(1, 0) = kInfinity;  // lower triangle, between the blocks
    cases.push_back({"infinite H(1, 0)", p, Status::invalid_problem});
  }
  {
    Problem p = two_blocks(1);
    p.constraint_lower[2] = 0.5;  // zero row: 0 not in [0.5, 1]
    cases.push_back({"zero row, lA > 0", p, Status::primal_infeasible});
  }
  {
    Problem p = two_blocks(1);
    p.constraint_lower[2] = -kInfinity;
    p.constraint_upper[2] = -0.5;  // zero row: 0 not in [-inf, -0.5]
    cases.push_back({"zero row, uA < 0", p, Status::primal_infeasible});
  }
  cases.push_back({"zero row, 0 inside", two_blocks(1), Status::optimal});
  {
    Problem p = two_blocks(2);
    p.constraint_lower[3] = p.constraint_upper[3] = 0.0;
    cases.push_back({"zero rows, 0 inside and 0 = 0", p, Status::optimal});
  }
  const Problem good = two_blocks();
  Solver fresh(4, 4);
  ASSERT_EQ(fresh.solve(good), Status::optimal);
  for (const Case& c : cases) {
    for (const bool decompose : {true, false}) {
      Solver s(4, 4, with_decompose(decompose));
      ASSERT_EQ(s.solve(good), Status::optimal);
      EXPECT_EQ(s.result().blocks, decompose ? 2 : 1);
      for (const Start start : {Start::cold, Start::warm}) {
        EXPECT_EQ(s.solve(c.problem, start), c.expected)
            << c.name << (decompose ? " (decomposed)" : " (whole)") << " got "
            << to_string(s.result().status);
        EXPECT_EQ(s.result().status, c.expected) << c.name;
        if (c.expected == Status::optimal) {
          EXPECT_LT(kkt_residuals(c.problem, s.result()).worst(), kKktTolerance) << c.name;
          EXPECT_TRUE(s.result().primal_feasible) << c.name;
        } else if (c.expected == Status::primal_infeasible) {
          EXPECT_FALSE(s.result().primal_feasible) << c.name << (decompose ? " (decomposed)" : " (whole)");
        } else {
          EXPECT_TRUE(empty_result(c.problem, s.result()))
              << c.name << (decompose ? " (decomposed)" : " (whole)");
        }
      }
      // A following good solve (even one claiming an unchanged H) is right again.
      ASSERT_EQ(s.solve(good, Start::warm, Hessian::unchanged), Status::optimal) << c.name;
      EXPECT_TRUE(same_solution(good, s.result(), fresh.result(), 1e-12, 1e-12)) << c.name;
    }
  }
}

TEST(QpSolverBlocks, FailingBlockBeatsAnotherBlocksIterationLimit) {
  // GIVEN a random block needing several iterations, a cap of 1, and a second block that is
  // infeasible (lb > ub) or indefinite, its variables before or after the first block's
  // THEN the failing block's status wins over iteration_limit.
  for (int trial = 0; trial < 20; ++trial) {
    Rng rng(test::trial_seed(kSeed + 2, static_cast<std::uint64_t>(trial)));
    const auto big = test::random_qp(rng, 6, 12);
    Solver alone(6, 12);
    ASSERT_EQ(alone.solve(big.problem), Status::optimal);
    if (alone.result().iterations < 2) continue;
    for (const bool failing_first : {true, false}) {
      for (const Status kind : {Status::primal_infeasible, Status::not_positive_definite}) {
        test::RandomQp small;
        small.problem = Problem::sized(2, 0);
        small.problem.hessian.setIdentity();
        small.solution = Eigen::VectorXd::Zero(2);
        if (kind == Status::primal_infeasible) {
          small.problem.variable_lower[1] = 1.0;
          small.problem.variable_upper[1] = -1.0;
        } else {
          small.problem.hessian << 1, 3, 3, 1;
        }
        std::vector<test::RandomQp> parts;
        if (failing_first) parts.push_back(small);
        parts.push_back(big);
        if (!failing_first) parts.push_back(small);
        const BlockQp qp = embed(rng, parts, false, 0);
        Solver s(8, 12, with_decompose(true, 1));
        EXPECT_EQ(s.solve(qp.problem), kind) << "trial " << trial << " first " << failing_first;
        EXPECT_LE(s.result().iterations, 1);
        if (kind == Status::not_positive_definite) {
          EXPECT_TRUE(empty_result(qp.problem, s.result()));
        }
      }
    }
  }
}

TEST(QpSolverBlocks, IterationCapIsSharedByAllBlocks) {
  // GIVEN 3 random blocks that need iterations plus an unconstrained block that needs none
  // THEN (a) the decomposed iterations are the sum of each block's iterations when solved as a
  // QP of its own, (b) a cap below that sum gives iteration_limit with at most cap iterations and
  // a truthful primal_feasible flag, (c) a cap equal to the sum is enough.
  int tested = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(test::trial_seed(kSeed + 3, static_cast<std::uint64_t>(trial)));
    std::vector<test::RandomQp> parts;
    for (int b = 0; b < 3; ++b) {
      const int nb = rng.integer(4, 8);
      parts.push_back(test::random_qp(rng, nb, 2 * nb));
    }
    test::RandomQp free_part;
    const int nf = rng.integer(1, 2);
    free_part.problem = Problem::sized(nf, 0);
    free_part.problem.hessian = test::random_spd(rng, nf, 0.5);
    free_part.solution = Eigen::VectorXd::Zero(nf);
    for (int i = 0; i < nf; ++i) free_part.solution[i] = rng.uniform(-1.0, 1.0);
    free_part.problem.gradient = -free_part.problem.hessian * free_part.solution;
    parts.insert(parts.begin() + rng.integer(0, 3), free_part);
    const BlockQp qp = embed(rng, parts, rng.chance(0.5), 0);
    const Problem& p = qp.problem;
    const int n = p.num_variables();
    const int m = p.num_constraints();
    ASSERT_EQ(component_count(p), 4);

    Solver uncapped(n, m, with_decompose(true));
    ASSERT_EQ(uncapped.solve(p), Status::optimal) << "trial " << trial;
    const int total = uncapped.result().iterations;
    EXPECT_EQ(uncapped.result().blocks, 4);
    // (a) each component on its own
    int sum = 0;
    for (const SubQp& sub : split_into_components(p)) {
      Solver alone(sub.problem.num_variables(), std::max(1, sub.problem.num_constraints()),
                   with_decompose(false));
      ASSERT_EQ(alone.solve(sub.problem), Status::optimal);
      sum += alone.result().iterations;
      for (std::size_t a = 0; a < sub.vars.size(); ++a) {
        const double xa = alone.result().x[static_cast<int>(a)];
        EXPECT_NEAR(uncapped.result().x[sub.vars[a]], xa, 1e-12 * (1.0 + std::abs(xa))) << "trial " << trial;
      }
    }
    EXPECT_EQ(total, sum) << "trial " << trial;
    if (total < 4) continue;
    ++tested;
    // (b) caps below the total
    for (int cap = 1; cap < total; ++cap) {
      Solver s(n, m, with_decompose(true, cap));
      EXPECT_EQ(s.solve(p), Status::iteration_limit) << "trial " << trial << " cap " << cap;
      EXPECT_LE(s.result().iterations, cap) << "trial " << trial << " cap " << cap;
      ASSERT_EQ(s.result().x.size(), n);
      const auto k = kkt_residuals(p, s.result());
      EXPECT_EQ(s.result().primal_feasible, k.primal_feasibility <= s.settings().feasibility_tolerance)
          << "trial " << trial << " cap " << cap;
    }
    // (c) a cap of exactly the total
    Solver exact(n, m, with_decompose(true, total));
    EXPECT_EQ(exact.solve(p), Status::optimal) << "trial " << trial << " cap " << total;
    EXPECT_EQ(exact.result().iterations, total);
    EXPECT_TRUE(same_solution(p, exact.result(), uncapped.result(), 1e-15, 1e-15)) << "trial " << trial;
  }
  EXPECT_GT(tested, 30);
}

/// Next QP of a drifting sequence: f perturbed (by `size`), all constraints translated by a small
/// dx (x* + dx stays feasible), and some finite sides widened. The coupling pattern is unchanged.
void drift(Rng& rng, Problem& p, double size) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  Eigen::VectorXd dx(n);
  for (int i = 0; i < n; ++i) dx[i] = rng.uniform(-0.02, 0.02);
  const Eigen::VectorXd adx = p.constraint_matrix * dx;
  for (int i = 0; i < n; ++i) {
    p.gradient[i] += size * rng.uniform(-1.0, 1.0);
    p.variable_lower[i] += dx[i] - (rng.chance(0.1) ? rng.uniform(0.0, 0.05) : 0.0);
    p.variable_upper[i] += dx[i] + (rng.chance(0.1) ? rng.uniform(0.0, 0.05) : 0.0);
  }
  for (int j = 0; j < m; ++j) {
    p.constraint_lower[j] += adx[j] - (rng.chance(0.1) ? rng.uniform(0.0, 0.05) : 0.0);
    p.constraint_upper[j] += adx[j] + (rng.chance(0.1) ? rng.uniform(0.0, 0.05) : 0.0);
  }
}

TEST(QpSolverBlocks, WarmStartAcrossDecomposedSolvesMatchesColdInFewerIterations) {
  // GIVEN sequences of 15 decomposable QPs whose f and constraint sides drift (bigger f jumps
  // every 5th step), solved cold, warm with Hessian::changed (a decomposed solve started from the
  // previous decomposed solve's active set) and warm with Hessian::unchanged after the first
  // THEN the warm solutions equal the cold ones to 1e-9 and warm needs fewer iterations.
  Solver cold(kMaxVariables, kMaxConstraints, with_decompose(true));
  Solver warm(kMaxVariables, kMaxConstraints, with_decompose(true));       // Hessian::changed
  Solver warm_kept(kMaxVariables, kMaxConstraints, with_decompose(true));  // Hessian::unchanged
  long cold_iterations = 0;
  long warm_iterations = 0;
  long warm_kept_iterations = 0;
  long kept = 0;
  int solves = 0;
  int split_kept = 0;
  long dropped = 0;
  for (int seq = 0; seq < 120; ++seq) {
    Rng rng(test::trial_seed(kSeed + 4, static_cast<std::uint64_t>(seq)));
    BlockQp qp = random_block_qp(rng, 5);
    Problem& p = qp.problem;
    const int blocks = split_blocks(p);
    warm.reset_warm_start();
    warm_kept.reset_warm_start();
    for (int step = 0; step < 15; ++step) {
      if (step > 0) drift(rng, p, step % 5 == 4 ? 1.0 : 0.05);
      ASSERT_EQ(cold.solve(p), Status::optimal) << "seq " << seq << " step " << step;
      ASSERT_EQ(warm.solve(p, Start::warm, Hessian::changed), Status::optimal)
          << "seq " << seq << " step " << step;
      ASSERT_EQ(warm_kept.solve(p, Start::warm, step == 0 ? Hessian::changed : Hessian::unchanged),
                Status::optimal)
          << "seq " << seq << " step " << step;
      EXPECT_EQ(cold.result().blocks, blocks);
      EXPECT_EQ(warm.result().blocks, blocks);
      EXPECT_EQ(warm_kept.result().blocks, expected_blocks(step == 0 ? Hessian::changed : Hessian::unchanged,
                                                           blocks, warm_kept.result()));
      for (const Solver* w : {&warm, &warm_kept}) {
        ASSERT_TRUE(same_solution(p, w->result(), cold.result(), 1e-9, 1e-8))
            << "seq " << seq << " step " << step;
        ASSERT_LT(kkt_residuals(p, w->result()).worst(), kKktTolerance) << "seq " << seq << " step " << step;
        ASSERT_TRUE(active_set_consistent(p, w->result())) << "seq " << seq << " step " << step;
      }
      if (step > 0) {
        cold_iterations += cold.result().iterations;
        warm_iterations += warm.result().iterations;
        warm_kept_iterations += warm_kept.result().iterations;
        kept += warm.result().warm_start_constraints;
        split_kept += warm_kept.result().blocks > 1;
        dropped += warm_kept.result().warm_start_met;
        ++solves;
      }
    }
  }
  std::printf(
      "mean iterations over %d drifting block QPs: cold %.2f, warm %.2f (%.2f kept), warm with H "
      "unchanged %.2f (split in %d, %.2f met at x0)\n",
      solves, static_cast<double>(cold_iterations) / solves, static_cast<double>(warm_iterations) / solves,
      static_cast<double>(kept) / solves, static_cast<double>(warm_kept_iterations) / solves, split_kept,
      static_cast<double>(dropped) / solves);
  EXPECT_LT(warm_iterations, cold_iterations);
  EXPECT_LT(warm_kept_iterations, cold_iterations);
  // The tests of a warm start that reuses the factors (Hessian::unchanged) decline the starts
  // after a set changed by more than half (then the QP is split and solved cold), and keep the
  // coupled sets otherwise: the iterations stay below a quarter of the cold solves'.
  EXPECT_LT(4 * warm_kept_iterations, cold_iterations);
  EXPECT_LT(split_kept, solves / 10);
  EXPECT_GT(kept, 0);
}

/// A QP on a fixed H of small SPD blocks (1..3 variables, interleaved) whose rows are built around
/// a reference point x0 (so every variant stays feasible) and can be re-patterned.
struct PatternQp {
  Problem base;
  Eigen::VectorXd x0;
  std::vector<std::vector<int>> groups;  // variables of each H block
};

PatternQp pattern_qp(Rng& rng) {
  PatternQp out;
  const int k = rng.integer(3, 5);
  std::vector<int> sizes;
  int n = 0;
  for (int b = 0; b < k; ++b) {
    sizes.push_back(rng.integer(1, 3));
    n += sizes.back();
  }
  const std::vector<int> perm = random_permutation(rng, n);
  std::size_t next = 0;
  out.groups.resize(static_cast<std::size_t>(k));
  for (int b = 0; b < k; ++b)
    for (int i = 0; i < sizes[static_cast<std::size_t>(b)]; ++i)
      out.groups[static_cast<std::size_t>(b)].push_back(perm[next++]);
  const int m = 2 * k;
  Problem& p = out.base;
  p = Problem::sized(n, m);
  out.x0.resize(n);
  for (int i = 0; i < n; ++i) out.x0[i] = rng.uniform(-1.0, 1.0);
  for (const auto& g : out.groups) {
    const int nb = static_cast<int>(g.size());
    const Eigen::MatrixXd hb = test::random_spd(rng, nb, 0.2);
    for (int a = 0; a < nb; ++a)
      for (int c = 0; c < nb; ++c)
        p.hessian(g[static_cast<std::size_t>(a)], g[static_cast<std::size_t>(c)]) = hb(a, c);
  }
  for (int i = 0; i < n; ++i) {
    p.gradient[i] = rng.uniform(-3.0, 3.0);
    p.variable_lower[i] = rng.chance(0.3) ? -kInfinity : out.x0[i] - rng.uniform(0.05, 1.0);
    p.variable_upper[i] = rng.chance(0.3) ? kInfinity : out.x0[i] + rng.uniform(0.05, 1.0);
  }
  // Two rows per H block, within the block.
  for (int j = 0; j < m; ++j) {
    for (const int v : out.groups[static_cast<std::size_t>(j / 2)])
      p.constraint_matrix(j, v) = rng.uniform(-1.0, 1.0);
  }
  return out;
}

/// Sides of row j around x0 (gaps from the rng, an infinite side now and then).
void sides_around(Rng& rng, Problem& p, const Eigen::VectorXd& x0, int j) {
  const double v = p.constraint_matrix.row(j).dot(x0);
  p.constraint_lower[j] = rng.chance(0.25) ? -kInfinity : v - rng.uniform(0.0, 0.5);
  p.constraint_upper[j] = rng.chance(0.25) ? kInfinity : v + rng.uniform(0.0, 0.5);
}

TEST(QpSolverBlocks, HessianUnchangedAndWarmStartSurviveCouplingChanges) {
  // GIVEN one H (small SPD blocks) and a sequence of QPs whose rows merge blocks (a row gains
  // entries in another block's variables, a coupling row is appended), regroup them, split them
  // again, or vanish, solved warm and/or with Hessian::unchanged throughout
  // THEN every answer equals a fresh solver's cold Hessian::changed solve, and blocks follows
  // the coupling graph (or is 1 for a solve the solver did not split).
  int merges = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Rng rng(test::trial_seed(kSeed + 5, static_cast<std::uint64_t>(trial)));
    PatternQp pq = pattern_qp(rng);
    Problem& base = pq.base;
    const int n = base.num_variables();
    const int m = base.num_constraints();
    for (int j = 0; j < m; ++j) sides_around(rng, base, pq.x0, j);
    const auto& groups = pq.groups;
    const int k = static_cast<int>(groups.size());

    std::vector<Problem> sequence;
    sequence.push_back(base);
    Problem merged = base;  // row 0 (block 0) also reaches into block 1: same m, new pattern
    for (const int v : groups[1]) merged.constraint_matrix(0, v) = rng.uniform(-1.0, 1.0);
    sides_around(rng, merged, pq.x0, 0);
    sequence.push_back(merged);
    Problem other = base;  // as many blocks, other members: row 2 (block 1) reaches into block 2
    for (const int v : groups[2]) other.constraint_matrix(2, v) = rng.uniform(-1.0, 1.0);
    sides_around(rng, other, pq.x0, 2);
    sequence.push_back(other);
    sequence.push_back(merged);
    sequence.push_back(base);  // split again
    Problem all = merged;      // rows 2, 4, ... reach into the next block: one block
    for (int b = 1; b + 1 < k; ++b) {
      for (const int v : groups[static_cast<std::size_t>(b + 1)])
        all.constraint_matrix(2 * b, v) = rng.uniform(-1.0, 1.0);
      sides_around(rng, all, pq.x0, 2 * b);
    }
    sequence.push_back(all);
    Problem more = Problem::sized(n, m + 1);  // an extra row coupling the first and last block
    more.hessian = base.hessian;
    more.gradient = base.gradient;
    more.variable_lower = base.variable_lower;
    more.variable_upper = base.variable_upper;
    more.constraint_matrix.topRows(m) = base.constraint_matrix;
    more.constraint_lower.head(m) = base.constraint_lower;
    more.constraint_upper.head(m) = base.constraint_upper;
    more.constraint_matrix(m, groups.front().front()) = 1.0;
    more.constraint_matrix(m, groups.back().back()) = -1.0;
    sides_around(rng, more, pq.x0, m);
    sequence.push_back(more);
    sequence.push_back(merged);
    Problem vanished = merged;  // row 0 becomes a zero row: blocks 0 and 1 split
    vanished.constraint_matrix.row(0).setZero();
    vanished.constraint_lower[0] = -1.0;
    vanished.constraint_upper[0] = 1.0;
    sequence.push_back(vanished);
    Problem shifted = base;  // f changes
    for (int i = 0; i < n; ++i) shifted.gradient[i] += rng.uniform(-1.0, 1.0);
    sequence.push_back(shifted);
    sequence.push_back(all);

    merges +=
        component_count(all) == 1 && component_count(other) == k - 1 && component_count(merged) == k - 1;
    // s: warm, H unchanged; cold_unchanged: cold, H unchanged; warm_changed: warm, H changed (a
    // decomposed solve from the previous layout's active set); mixed: warm, H mode at random.
    Solver s(n, m + 1, with_decompose(true));
    Solver cold_unchanged(n, m + 1, with_decompose(true));
    Solver warm_changed(n, m + 1, with_decompose(true));
    Solver mixed(n, m + 1, with_decompose(true));
    for (std::size_t step = 0; step < sequence.size(); ++step) {
      const Problem& p = sequence[step];
      const std::string where = "trial " + std::to_string(trial) + " step " + std::to_string(step);
      const Hessian h = step == 0 ? Hessian::changed : Hessian::unchanged;
      const Hessian hm = step == 0 || rng.chance(0.5) ? Hessian::changed : Hessian::unchanged;
      Solver fresh(n, m + 1, with_decompose(true));
      ASSERT_EQ(fresh.solve(p), Status::optimal) << where;
      ASSERT_EQ(s.solve(p, Start::warm, h), Status::optimal) << where;
      ASSERT_EQ(cold_unchanged.solve(p, Start::cold, h), Status::optimal) << where;
      ASSERT_EQ(warm_changed.solve(p, Start::warm, Hessian::changed), Status::optimal) << where;
      ASSERT_EQ(mixed.solve(p, Start::warm, hm), Status::optimal) << where;
      const int components = split_blocks(p);
      EXPECT_EQ(fresh.result().blocks, components) << where;
      EXPECT_EQ(warm_changed.result().blocks, components) << where;
      EXPECT_EQ(s.result().blocks, expected_blocks(h, components, s.result())) << where;
      EXPECT_EQ(cold_unchanged.result().blocks, expected_blocks(h, components, cold_unchanged.result()))
          << where;
      EXPECT_EQ(mixed.result().blocks, expected_blocks(hm, components, mixed.result())) << where;
      for (const Solver* t : {&s, &cold_unchanged, &warm_changed, &mixed}) {
        ASSERT_TRUE(same_solution(p, t->result(), fresh.result(), 1e-9, 1e-8)) << where;
        ASSERT_LT(kkt_residuals(p, t->result()).worst(), kKktTolerance) << where;
      }
    }
  }
  EXPECT_EQ(merges, 60);
}

TEST(QpSolverBlocks, DecomposedSolveAllocatesNothing) {
  // GIVEN decomposable problems built beforehand (random blocks, the axis-split MPC at n = m = 9,
  // a coupling change, failing blocks) WHEN solved cold, warm, with an unchanged H, capped,
  // infeasible, indefinite and invalid THEN no heap allocation, and the solves were decomposed.
  std::vector<Problem> problems;
  for (int k = 0; k < 12; ++k) {
    Rng rng(test::trial_seed(kSeed + 6, static_cast<std::uint64_t>(k)));
    problems.push_back(random_block_qp(rng).problem);
  }
  Rng rng(kSeed + 7);
  const Problem mpc = axis_split_mpc(rng, 3);
  Problem mpc_coupled = mpc;  // rate row 4 also reaches into axis 0: two blocks
  mpc_coupled.constraint_matrix(4, 3) = 0.25;
  mpc_coupled.constraint_lower[4] = -kInfinity;
  mpc_coupled.constraint_upper[4] = kInfinity;
  Problem infeasible = two_blocks();
  infeasible.variable_lower[2] = 1.0;
  infeasible.variable_upper[2] = 0.0;
  Problem against = two_blocks();
  against.constraint_lower[0] = 4.5;
  Problem indefinite = two_blocks();
  indefinite.hessian(1, 1) = indefinite.hessian(3, 3) = 1.0;
  indefinite.hessian(1, 3) = indefinite.hessian(3, 1) = 2.0;
  Problem invalid = two_blocks();
  invalid.gradient[1] = std::numeric_limits<double>::quiet_NaN();
  Problem zero_row = two_blocks(1);
  zero_row.constraint_lower[2] = 0.5;
  Solver s(kMaxVariables, kMaxConstraints, with_decompose(true));
  Solver c(kMaxVariables, kMaxConstraints, with_decompose(true, 2));
  Solver s9(9, 9, with_decompose(true));
  Solver s4(4, 3, with_decompose(true));

  const std::vector<const Problem*> mpc_sequence = {&mpc, &mpc_coupled, &mpc, &mpc_coupled};

  test::AllocationCounter counter;
  int optimal = 0;
  int blocks = 0;
  int solves = 0;
  int split_solves = 0;  // solves with Hessian::changed: each must be split
  for (const auto& p : problems) {
    optimal += s.solve(p) == Status::optimal;
    blocks += s.result().blocks;
    optimal += s.solve(p, Start::warm, Hessian::changed) == Status::optimal;
    blocks += s.result().blocks;
    optimal += s.solve(p, Start::warm, Hessian::unchanged) == Status::optimal;
    c.solve(p);
    c.solve(p, Start::warm, Hessian::changed);
    c.solve(p, Start::warm, Hessian::unchanged);
    solves += 3;
    split_solves += 2;
  }
  for (const Problem* p : mpc_sequence) {
    optimal += s9.solve(*p, Start::warm, Hessian::changed) == Status::optimal;
    blocks += s9.result().blocks;
    optimal += s9.solve(*p, Start::warm, Hessian::unchanged) == Status::optimal;
    solves += 2;
    ++split_solves;
  }
  const Status si = s4.solve(infeasible);
  const Status sa = s4.solve(against, Start::warm);
  const Status sn = s4.solve(indefinite);
  const Status sv = s4.solve(invalid);
  const Status sz = s4.solve(zero_row, Start::warm, Hessian::unchanged);
  const auto allocations = counter.allocations();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(optimal, solves);
  EXPECT_GE(blocks, 2 * split_solves);  // every problem here has at least two blocks
  EXPECT_EQ(si, Status::primal_infeasible);
  EXPECT_EQ(sa, Status::primal_infeasible);
  EXPECT_EQ(sn, Status::not_positive_definite);
  EXPECT_EQ(sv, Status::invalid_problem);
  EXPECT_EQ(sz, Status::primal_infeasible);
}

TEST(QpSolverBlocks, ConnectedQpIsSolvedWholeBitForBit) {
  // GIVEN connected random QPs (dense H: one component) THEN decompose = true does not split them
  // and its solve is the undecomposed one bit for bit (iterations, active set, x).
  Solver on(30, 120, with_decompose(true));
  Solver off(30, 120, with_decompose(false));
  for (int trial = 0; trial < 300; ++trial) {
    Rng rng(test::trial_seed(kSeed + 8, static_cast<std::uint64_t>(trial)));
    const int n = rng.integer(2, 30);
    const auto qp = test::random_qp(rng, n, rng.integer(0, 4 * n));
    ASSERT_EQ(component_count(qp.problem), 1);
    ASSERT_EQ(on.solve(qp.problem), Status::optimal) << "trial " << trial;
    ASSERT_EQ(off.solve(qp.problem), Status::optimal) << "trial " << trial;
    const Result& a = on.result();
    const Result& b = off.result();
    EXPECT_EQ(a.blocks, 1);
    EXPECT_EQ(b.blocks, 1);
    ASSERT_EQ(a.iterations, b.iterations) << "trial " << trial;
    ASSERT_EQ(a.active_set_size, b.active_set_size) << "trial " << trial;
    for (int i = 0; i < a.active_set_size; ++i)
      EXPECT_EQ(a.active_set[static_cast<std::size_t>(i)], b.active_set[static_cast<std::size_t>(i)]);
    for (int i = 0; i < n; ++i) ASSERT_EQ(a.x[i], b.x[i]) << "trial " << trial << " i " << i;
  }
}

TEST(QpSolverBlocks, UnchangedHessianAfterASplitSolveReusesTheBlocksFactors) {
  // GIVEN a split solve (Hessian::changed) WHEN the next QP has the same H (Hessian::unchanged,
  // solved whole from the blocks' factors put in place) THEN its answer is that of a solver that
  // factorised the whole H itself: to rounding for random blocks (block and whole factorisations
  // may use different kernels), bit for bit for the hover MPC's 3 x 3 axes at n = 9 (the same
  // LDL' arithmetic: the other axes' entries are exact zeros).
  int split_trials = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Rng rng(test::trial_seed(kSeed + 9, static_cast<std::uint64_t>(trial)));
    const bool mpc = trial % 4 == 0;
    const Problem first = mpc ? axis_split_mpc(rng, 3) : random_block_qp(rng).problem;
    if (split_blocks(first) < 2) continue;  // solved whole (n = 9 with a block of another size)
    ++split_trials;
    Problem second = first;
    for (int i = 0; i < second.num_variables(); ++i) second.gradient[i] += rng.uniform(-1.0, 1.0) * 100.0;
    const int n = first.num_variables();
    const int m = first.num_constraints();
    Solver split(n, m, with_decompose(true));
    Solver whole(n, m, with_decompose(false));
    ASSERT_EQ(split.solve(first), Status::optimal) << "trial " << trial;
    ASSERT_EQ(split.result().blocks, split_blocks(first)) << "trial " << trial;
    ASSERT_EQ(whole.solve(first), Status::optimal) << "trial " << trial;
    ASSERT_EQ(split.solve(second, Start::cold, Hessian::unchanged), Status::optimal) << "trial " << trial;
    ASSERT_EQ(whole.solve(second, Start::cold, Hessian::unchanged), Status::optimal) << "trial " << trial;
    const Result& a = split.result();
    const Result& b = whole.result();
    EXPECT_EQ(a.blocks, 1);
    ASSERT_LT(kkt_residuals(second, a).worst(), kKktTolerance) << "trial " << trial;
    if (mpc) {
      ASSERT_EQ(a.iterations, b.iterations) << "trial " << trial;
      for (int i = 0; i < n; ++i) ASSERT_EQ(a.x[i], b.x[i]) << "trial " << trial << " i " << i;
    } else {
      ASSERT_TRUE(same_solution(second, a, b, 1e-9, 1e-8)) << "trial " << trial;
    }
  }
  EXPECT_GE(split_trials, 150);
}

TEST(QpSolverBlocks, NineVariablesAreSplitOnlyIntoThreeByThreeBlocks) {
  // GIVEN n = 9 (the compile-time kernel's size) whose H couples roll and pitch (6 variables) but
  // not yaw (3) WHEN it is factorised THEN it is solved whole (a 6-variable block would run the
  // slower run-time-size kernel); the same two components at n = 12 (no compile-time kernel for
  // the whole) are split. Both answers equal the undecomposed solve's.
  for (const int nc : {3, 4}) {
    Rng rng(kSeed + 10 + static_cast<std::uint64_t>(nc));
    Problem p = axis_split_mpc(rng, nc);
    const Eigen::MatrixXd hb = test::random_spd(rng, 2 * nc, 0.05) * 1000.0;
    for (int k = 0; k < nc; ++k)
      for (int l = 0; l < nc; ++l)
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) p.hessian(3 * k + a, 3 * l + b) = hb(2 * k + a, 2 * l + b);
    ASSERT_EQ(component_count(p), 2);
    const int n = 3 * nc;
    Solver s(n, n, with_decompose(true));
    Solver off(n, n, with_decompose(false));
    ASSERT_EQ(s.solve(p), Status::optimal);
    ASSERT_EQ(off.solve(p), Status::optimal);
    EXPECT_EQ(s.result().blocks, nc == 3 ? 1 : 2) << "n " << n;
    EXPECT_EQ(split_blocks(p), nc == 3 ? 1 : 2) << "n " << n;
    EXPECT_TRUE(same_solution(p, s.result(), off.result(), 1e-9, kInfinity)) << "n " << n;
  }
}

}  // namespace
}  // namespace afmpc::qp
