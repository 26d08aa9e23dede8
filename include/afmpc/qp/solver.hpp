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
///    optimum of the new QP whatever the previous set was.
///
/// Multiplier sign convention (qp-format.md): lambda > 0 means the upper side is active,
/// lambda < 0 the lower side, and  H x + f + lambda_box + A' lambda_A = 0  at the optimum.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "afmpc/qp/problem.hpp"

namespace afmpc::qp {

/// Capacity of the fixed-size result vectors (and upper limit of Solver's max sizes).
inline constexpr int kMaxVariables = 48;
inline constexpr int kMaxConstraints = 192;

/// Dynamic-size vectors with fixed capacity: resizing them never touches the heap.
using VariableVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxVariables, 1>;
using ConstraintVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxConstraints, 1>;

enum class Status : std::uint8_t {
  optimal,                ///< KKT point found
  iteration_limit,        ///< cap reached; Result::x is the last iterate, see primal_feasible
  primal_infeasible,      ///< no x satisfies the constraints
  not_positive_definite,  ///< H is not (numerically) positive definite
  /// sizes inconsistent or above the solver's capacity, a NaN bound, or a NaN or infinite entry
  /// in f, A or (when it is factorised) the lower triangle of H
  invalid_problem,
};

/// Lower-case name of a status ("optimal", "iteration_limit", ...).
const char* to_string(Status status) noexcept;

/// How to start a solve.
enum class Start : std::uint8_t {
  cold,  ///< from the unconstrained minimiser, empty active set (equalities added first)
  warm,  ///< from the previous call's final active set (same n and m required; else cold)
};

/// Whether H is the same as in the previous solve (its factorisation is then reused).
enum class Hessian : std::uint8_t { changed, unchanged };

struct Settings {
  int max_iterations = 0;  ///< 0: automatic cap, 5 (n + m) + 10 dual iterations
  /// Scaled violation accepted as feasible for Result::primal_feasible (same scaling as
  /// KktResiduals::primal_feasibility).
  double feasibility_tolerance = 1e-9;
  /// A constraint is added when its violation exceeds
  /// activation_tolerance * (1 + |bound| + ||a||_1 ||x||_inf)  (a = e_i for a bound).
  double activation_tolerance = 1e-12;
  /// A constraint normal n is dependent on the active ones when ||J2' n|| <= this * ||J' n||.
  double dependency_tolerance = 1e-11;
  /// H is not positive definite when a Cholesky pivot is <= this * max_i H_ii.
  double pivot_tolerance = 1e-14;
};

/// Per-constraint activity in the final active set.
enum class Activity : std::int8_t { lower = -1, inactive = 0, upper = 1, equality = 2 };

/// Filled by every solve. All storage is fixed-capacity: no heap allocation ever.
struct Result {
  Status status = Status::optimal;
  /// Dual iterations (constraint additions and deletions of the GI loop). The warm-start
  /// prefix (re-adding the previous active set) is counted in warm_start_constraints instead.
  int iterations = 0;
  int warm_start_constraints = 0;           ///< constraints kept from the previous active set
  VariableVector x;                         ///< primal solution (or last iterate), n
  VariableVector multipliers_variable;      ///< bound multipliers, n (qp-format.md sign convention)
  ConstraintVector multipliers_constraint;  ///< general-constraint multipliers, m
  bool primal_feasible = false;             ///< x satisfies all constraints within tolerance
  double max_violation = 0.0;               ///< largest absolute constraint violation of x
  /// Final active set in the order it was built: index i < n is the bound on x_i, index n + j
  /// is row j of A. Only the first active_set_size entries are meaningful.
  std::array<int, kMaxVariables> active_set{};
  int active_set_size = 0;
  std::array<Activity, kMaxVariables> activity_variable{};      ///< first n entries meaningful
  std::array<Activity, kMaxConstraints> activity_constraint{};  ///< first m entries meaningful
};

/// Dual active-set solver object. Sized once; solve() is noexcept and allocation-free.
class Solver {
 public:
  /// Throws std::invalid_argument unless 1 <= max_variables <= kMaxVariables and
  /// 0 <= max_constraints <= kMaxConstraints, or if a setting is out of range
  /// (max_iterations >= 0; tolerances finite and > 0).
  Solver(int max_variables, int max_constraints, Settings settings = {});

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
  void reset_warm_start() noexcept { prev_q_ = -1; }

 private:
  template <int N, int M>
  Status solve_kernel(const Problem& problem, Start start, Hessian hessian) noexcept;
  template <int N>
  bool factorize(const double* h, int n_rt) noexcept;

  int max_n_;
  int max_m_;
  Settings settings_;
  Result result_;

  // Structure of the last finite A (reused while A is bitwise the same): per row the first two
  // non-zeros as (index, value) pairs, padded with (0, 0.0), and ||a_j||_1.
  struct RowStructure {
    std::vector<double> a;      // copy of A, column-major, rows x cols
    std::vector<int> index;     // 2 per row
    std::vector<double> value;  // 2 per row
    std::vector<double> norm1;
    int rows = -1;  // -1: nothing kept
    int cols = -1;
    int max_nnz = 0;  // largest non-zero count of a row
  };
  RowStructure row_structure_;

  // Factorisation: J0 = L^-T (upper) and its transpose L^-1, column-major with leading
  // dimension n; L lives only in factorize().
  std::vector<double> j0_;
  std::vector<double> linv_;
  std::vector<double> bound_norm2_;  // ||L^-1 e_i||^2 = (H^-1)_ii
  int factor_n_ = -1;
  // GI state: Q1 (n x q, orthonormal, in w = L'x space; GI's J1 = L^-T Q1) and R (upper q x q),
  // both column-major with leading dimension n.
  std::vector<double> j_;
  std::vector<double> j1_;
  std::vector<double> r_;
  std::vector<double> d_, z_, step_, u_, normal_, x_, g_, rinv_, h_, hz_, ax_, sax_, lo_, hi_, norm1_, rhs_,
      score_, pen_, row_norm2_, j1_rowdot2_, j1_row2_, arow_;
  std::vector<int> active_;        // constraint index per active position
  std::vector<std::int8_t> side_;  // +1: lower side (n = +a), -1: upper side (n = -a)
  std::vector<int> position_;      // active position per constraint, -1 inactive, -2 ignored
  // Warm-start memory.
  std::vector<int> prev_active_;
  std::vector<std::int8_t> prev_side_;
  int prev_q_ = -1;
  int prev_n_ = -1;
  int prev_m_ = -1;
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
  double stationarity = 0.0;
  double primal_feasibility = 0.0;
  double dual_feasibility = 0.0;
  double complementarity = 0.0;
  [[nodiscard]] double worst() const;
};
/// Preconditions: result.x, multipliers sized to the problem (else all residuals are +inf).
KktResiduals kkt_residuals(const Problem& problem, const Result& result);

}  // namespace afmpc::qp
