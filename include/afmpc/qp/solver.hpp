#pragma once
/// Dense strictly convex QP solver: the dual active-set method of Goldfarb & Idnani,
/// "A numerically stable dual method for solving strictly convex quadratic programs",
/// Math. Programming 27:1-33 (1983), doi:10.1007/BF02591962.
///
/// Solves   minimize 1/2 x'Hx + f'x   s.t.  lb <= x <= ub,  lA <= A x <= uA
/// (H n x n SPD, A m x n). Implementation notes (see docs/qp-solver.md):
///  - H = L L' is factorised once (Hessian::unchanged reuses it), keeping J0 = L^-T, L^-1 and
///    (H^-1)_ii = ||L^-1 e_i||^2.
///  - Active-set factorisation, "partial J": GI's J = L^-T Q and R with  J' N_active = [R; 0]
///    (GI §3, eq. 3.2), of which only the active part is kept, as Q1 (n x q, orthonormal) in the
///    space w = L'x, where the Hessian is I and a normal n becomes m = L^-1 n. GI uses J2 only
///    through J2 J2' n = L^-T (m - Q1 Q1' m), so a constraint addition is one Gram-Schmidt step:
///    d1 = Q1' m = J1' n (a row of J1 for a bound), zw = m - Q1 d1, new column zw / ||zw|| of Q1
///    and [d1; ||zw||] of R, primal direction z = L^-T zw (O(q n) instead of GI's O(n^2) Givens
///    sweep over all of J; the same iterates in exact arithmetic). zw is re-orthogonalised once
///    when ||zw|| < ||m|| / sqrt 10.
///    A deletion re-triangularises R with Givens rotations applied to Q1's columns (GI §4.2).
///    Factoring the active normals in the H^-1 metric instead of keeping a full-space QR is also
///    the idea of the recursive-LDL' dual active-set method of Arnström, Bemporad & Axehill,
///    "A dual active-set solver for embedded quadratic programming using recursive LDL'
///    updates", IEEE TAC 67(8), 2022, doi:10.1109/TAC.2022.3176430 (here R'R = N_A' H^-1 N_A).
///  - The constraint added next is the violated one with the largest full-step dual gain
///    s^2 / (2 ||J2' n||^2) (s the violation), from cached ||L^-1 n||^2 and ||J1' n||^2 kept per
///    constraint with J1 = L^-T Q1; ties go to the first index, bounds before rows.
///  - Simple bounds are native: a bound's normal is e_i, so  L^-1 e_i  is a column of L^-1 and
///    J1' e_i  a row of J1 (no A row, no products).
///  - Two-sided rows are one constraint: the violated side decides the orientation
///    (n = +a, b = lA for the lower side; n = -a, b = -uA for the upper side).
///  - Equalities (lb_i == ub_i, lA_j == uA_j) are added first and never dropped.
///  - Linearly dependent constraints are detected by ||J2' n|| <= dependency_tolerance * ||J' n||
///    (GI's "z = 0" case): a dependent constraint is handled by a partial (dual-only) step that
///    drops a blocking constraint, or proves primal infeasibility (GI §3, step 2(c)(i)).
///  - Warm start: the previous final active set is re-added, in order, as a prefix (dependent
///    ones skipped), the multipliers of that equality-constrained subproblem are computed, and
///    inequalities with a wrong-sign multiplier are dropped one at a time until the pair is
///    dual feasible. This is a valid starting S-pair for GI, so the method converges to the
///    optimum of the new QP whatever the previous set was. With Hessian::unchanged the set is
///    first tested, and the QP solved cold if the last two final sets differ in more than
///    max(2, |S| / 2) constraints, or if the new unconstrained minimiser -H^-1 f meets at least
///    half of the set's inequalities (Result::warm_start).
///
///  - Independent blocks (Settings::decompose): when H is factorised, the connected components of
///    the variables' coupling graph (H's lower triangle and the rows of A) are solved as separate
///    QPs by the same kernel. The pattern of H is scanned every such solve (a full first column
///    ends the scan: one block); the rows' patterns and the split's layout are kept while A is
///    bitwise the same.
///
/// Multiplier sign convention (qp-format.md): lambda > 0 means the upper side is active,
/// lambda < 0 the lower side, and  H x + f + lambda_box + A' lambda_A = 0  at the optimum.
#include <memory>

#include "afmpc/qp/problem.hpp"
#include "afmpc/qp/types.hpp"
#include "afmpc/scalar.hpp"

namespace afmpc::qp {

/// Dual active-set solver object. Sized once; solve() is noexcept and allocation-free.
class Solver {
 public:
  /// Throws std::invalid_argument unless 1 <= max_variables <= kMaxVariables and
  /// 0 <= max_constraints <= kMaxConstraints, or if a setting is out of range
  /// (max_iterations >= 0; tolerances finite and > 0).
  Solver(int max_variables, int max_constraints, Settings settings = {});
  ~Solver();
  Solver(const Solver& other);
  Solver& operator=(const Solver& other);
  Solver(Solver&& other) noexcept;
  Solver& operator=(Solver&& other) noexcept;

  /// Solve `problem` (n <= max_variables, m <= max_constraints, else Status::invalid_problem).
  /// Start::warm uses the previous solve's final active set when n and m are unchanged.
  /// Hessian::unchanged reuses the factorisation of the previous H (same n required; the
  /// caller guarantees H is unchanged). Only the lower triangle of H is read. The analysis of A (its
  /// non-zeros and ||a_j||_1) is reused while A is bitwise the same as the last finite A seen.
  Status solve(const Problem& problem, Start start = Start::cold,
               Hessian hessian = Hessian::changed) noexcept;

  [[nodiscard]] const Result& result() const noexcept { return result_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }
  [[nodiscard]] int max_variables() const noexcept { return max_n_; }
  [[nodiscard]] int max_constraints() const noexcept { return max_m_; }
  /// Forget the stored active set (the next warm solve starts cold).
  void reset_warm_start() noexcept;

 private:
  // The solver's parts and memory, sized at construction (src/qp/solver_state.hpp): the kept
  // analysis of A, the factorisation, the run-time-size workspace, the warm-start memory and
  // the independent-block split.
  struct State;
  Status solve_whole(const Problem& problem, Hessian hessian) noexcept;

  int max_n_;
  int max_m_;
  Settings settings_;
  Result result_;
  std::unique_ptr<State> state_;
};

/// Scaled KKT residuals of a (problem, result) pair, computed independently of the solver
/// from problem data, result.x and the multipliers only. With s = H x + f + lambda_box + A'lambda_A,
/// dual scale D = 1 + max(||Hx||_inf, ||f||_inf) and per-constraint primal scale
/// P_i = 1 + |x_i| (bound) or P_j = 1 + sum_k |A_jk x_k| (row):
///  - stationarity       = ||s||_inf / (1 + max(||Hx||, ||f||, ||lambda_box||, ||A'lambda_A||)_inf)
///  - primal_feasibility = max over constraints of (violation of lb/ub or lA/uA) / P
///  - dual_feasibility   = max of |lambda| * ||a||_inf / D over multipliers whose side is infinite
///                         (lambda > 0 with upper = +inf, or lambda < 0 with lower = -inf)
///  - complementarity    = max over constraints of min(|lambda| ||a||_inf / D, slack / P), where
///                         slack is the distance of the value to the side lambda's sign selects
/// (a = e_i for a bound; |v| >= 1e20 counts as infinite).
struct KktResiduals {
  Real stationarity = 0.0;
  Real primal_feasibility = 0.0;
  Real dual_feasibility = 0.0;
  Real complementarity = 0.0;
  [[nodiscard]] Real worst() const;
};
/// Preconditions: result.x, multipliers sized to the problem (else all residuals are +inf).
KktResiduals kkt_residuals(const Problem& problem, const Result& result);

}  // namespace afmpc::qp
