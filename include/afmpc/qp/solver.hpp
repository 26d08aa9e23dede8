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
///  - Independent blocks (Settings::decompose): when H is factorised, the connected components of
///    the variables' coupling graph (H's lower triangle and the rows of A) are solved as separate
///    QPs by the same kernel. The pattern of H is scanned every such solve (a full first column
///    ends the scan: one block); the rows' patterns and the split's layout are kept while A is
///    bitwise the same.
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

/// Ordered by severity: a split solve (Settings::decompose) reports the largest of its blocks'.
enum class Status : std::uint8_t {
  optimal,                ///< KKT point found
  iteration_limit,        ///< cap reached; Result::x is the last iterate, see primal_feasible
  primal_infeasible,      ///< no x satisfies the constraints (also a lower side +inf, an upper -inf)
  not_positive_definite,  ///< H is not (numerically) positive definite
  /// sizes inconsistent or above the solver's capacity, a NaN bound, a NaN or infinite entry
  /// in f, A or (when it is factorised) the lower triangle of H, or finite data whose iterate
  /// overflows (e.g. the unconstrained minimiser -H^-1 f the dual method starts from; x is then 0,
  /// never `optimal` with an infinite x)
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
  /// Solve independent blocks separately when H is factorised (Hessian::changed, or no kept
  /// factorisation). The variables are split into the connected components of their coupling
  /// graph (x_i and x_k are coupled by a non-zero H_ik of the lower triangle, or by a row of A in
  /// which both have a non-zero entry); each component, with its bounds and the rows that touch
  /// it, is a QP of its own (a zero row goes with the first), and the answers are combined:
  /// iterations and kept warm-start constraints add up, max_iterations caps their sum, and the
  /// status is the most severe of the blocks' (Status is ordered by severity). Faults
  /// (invalid_problem, not_positive_definite) are reported by the whole problem's solve, as with
  /// decompose = false. A QP of a size with a compile-time kernel (n = 9, and n = m = 3) is split
  /// only into blocks that have one too: the hover-model MPC QP splits into its three n = m = 3
  /// axes; the fuzzy model's H couples them (at rest it may split off yaw, and then stays whole).
  /// A solve with Hessian::unchanged is always one QP: it reuses the factorisation (after a split
  /// solve, the blocks' factors put in place), and the split's fixed cost per block would not pay.
  /// false: always one QP.
  bool decompose = true;
};

/// Per-constraint activity in the final active set.
enum class Activity : std::int8_t { lower = -1, inactive = 0, upper = 1, equality = 2 };

/// Filled by every solve. All storage is fixed-capacity: no heap allocation ever.
struct Result {
  Status status = Status::optimal;
  /// Dual iterations (constraint additions and deletions of the GI loop). The warm-start
  /// prefix (re-adding the previous active set) is counted in warm_start_constraints instead.
  int iterations = 0;
  int warm_start_constraints = 0;  ///< constraints kept from the previous active set
  /// Independent blocks the QP was solved as (Settings::decompose); 1 when not split.
  int blocks = 1;
  VariableVector x;                         ///< primal solution (or last iterate), n
  VariableVector multipliers_variable;      ///< bound multipliers, n (qp-format.md sign convention)
  ConstraintVector multipliers_constraint;  ///< general-constraint multipliers, m
  bool primal_feasible = false;             ///< x satisfies all constraints within tolerance
  double max_violation = 0.0;               ///< largest absolute constraint violation of x
  /// Final active set in the order it was built (block after block when split): index i < n is
  /// the bound on x_i, index n + j is row j of A. Only the first active_set_size entries are
  /// meaningful.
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
  // A QP as column-major arrays: the problem's own data, or a copy of one block's.
  struct View {
    int n = 0;
    int m = 0;
    const double* h = nullptr;
    const double* f = nullptr;
    const double* a = nullptr;
    const double* lb = nullptr;
    const double* ub = nullptr;
    const double* la = nullptr;
    const double* ua = nullptr;
  };
  // One kernel call: a block's QP, where its answers go in the whole problem's result, where its
  // factorisation is kept, its warm-start set and its share of the iteration budget.
  struct Block {
    View qp;
    const int* variable = nullptr;  // index in the whole problem of local variable i
    const int* row = nullptr;       // index in the whole problem of local row j
    int total_n = 0;                // n of the whole problem (active-set index of row j: total_n + row[j])
    double* j0 = nullptr;           // factorisation storage: J0 = L^-T, L^-1, ||L^-1 e_i||^2
    double* linv = nullptr;
    double* bound_norm2 = nullptr;
    bool refactor = true;                  // factorise H (else the storage holds this H's factors)
    bool factor_ok = false;                // out: the storage holds this H's factors
    const int* warm_constraint = nullptr;  // warm-start set in local indices, in order
    const std::int8_t* warm_side = nullptr;
    int warm_size = 0;
    int max_iterations = 0;           // iterations this block may take
    bool keep_row_structure = false;  // use (and update) row_structure_
    bool clear_result = false;        // start from an empty result (the whole problem's only block)
    // The rows' analysis, when done already (a block's rows): as in RowStructure, per local row.
    const int* row_index = nullptr;
    const double* row_value = nullptr;
    const double* row_norm1 = nullptr;
    int row_max_nnz = 0;
  };
  template <int N, int M>
  Status solve_kernel(Block& block) noexcept;
  template <int N>
  bool factorize(const double* h, int n_rt, double* j0, double* linv, double* bound_norm2) noexcept;
  // Connected components of the coupling graph (Settings::decompose) into block_of_ and
  // row_block_, and the layout of the split (build_layout); returns their number.
  int find_blocks(const Problem& problem) noexcept;
  void build_layout(const double* A, int n, int m, int blocks) noexcept;
  // Block `block` of the layout: its numbers of variables and rows and their indices.
  struct Extent {
    int n;
    int m;
    const int* variables;
    const int* rows;
  };
  [[nodiscard]] Extent extent(int block) const noexcept;
  Status solve_whole(const Problem& problem, Hessian hessian) noexcept;
  Status solve_split(const Problem& problem, int blocks) noexcept;
  Status run_kernel(Block& block) noexcept;
  // Whether solving the found blocks apart is expected to be faster than solving the whole QP.
  [[nodiscard]] bool split_pays(int n, int m, int blocks) const noexcept;
  // The whole H's factors (j0_, linv_, bound_norm2_) from the kept blocks' (H unchanged since).
  void assemble_factors(int n) noexcept;
  template <int N, int M>
  void clear_result(int n_rt, int m_rt) noexcept;
  // Records the status and the warm-start memory; an overflowed iterate becomes invalid_problem.
  Status end_solve(Status status, int n, int m) noexcept;
  [[nodiscard]] int iteration_cap(int n, int m) const noexcept;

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
  // Warm-start memory: the last final active set (indices of the whole problem) and the copy a
  // solve reads it from while the kernels write the new one.
  std::vector<int> prev_active_;
  std::vector<std::int8_t> prev_side_;
  int prev_q_ = -1;
  int prev_n_ = -1;
  int prev_m_ = -1;
  int prev_fill_ = 0;
  std::vector<int> warm_constraint_;
  std::vector<std::int8_t> warm_side_;
  int warm_size_ = 0;
  std::vector<int> block_warm_constraint_;
  std::vector<std::int8_t> block_warm_side_;
  // Decomposition: the pattern of the last H that was not connected, the row masks of the last A
  // (reused while A is bitwise the same) and the blocks found.
  std::array<std::uint64_t, kMaxVariables> h_below_{};  // column k: bits i > k with H_ik != 0
  bool h_connected_ = false;
  std::vector<double> mask_a_;
  std::vector<std::uint64_t> row_mask_;
  int mask_rows_ = -1;
  int mask_cols_ = -1;
  std::vector<int> block_of_;   // block of each variable
  std::vector<int> row_block_;  // block of each row (0 for a zero row)
  int factor_blocks_ = 0;       // blocks the kept factorisation is of (1: the whole H in j0_, linv_, ...)
  // The blocks' factorisations of the last split solve, block after block (nb x nb each).
  std::vector<double> block_j0_, block_linv_, block_bound_norm2_;
  std::vector<int> identity_;  // 0, 1, 2, ...: the index maps of an unsplit solve
  // The split layout, kept while the patterns of H and A and the values of A are the same:
  // variables and rows grouped by block (increasing within a block), each block's rows copied out
  // of A (at offset sum of nb mb of the blocks before) with their analysis (local column indices).
  int layout_blocks_ = 0;
  int layout_n_ = -1;
  int layout_m_ = -1;
  int h_pattern_n_ = -1;  // h_below_ holds the pattern of an H of this size that is not connected
  bool a_finite_ = true;  // every entry of the kept A (mask_a_) is finite
  std::array<int, kMaxVariables + 1> var_start_{};
  std::array<int, kMaxVariables + 1> row_start_{};
  std::array<int, kMaxVariables> block_max_nnz_{};
  std::vector<int> block_variables_;
  std::vector<int> block_rows_;
  std::vector<int> local_index_;  // index of a variable (or row, after max_n_) within its block
  std::vector<double> split_a_;
  std::vector<int> split_index_;
  std::vector<double> split_value_;
  std::vector<double> split_norm1_;
  // One block's H, f and bounds, copied out of the problem.
  std::vector<double> block_h_, block_f_, block_lb_, block_ub_, block_la_, block_ua_;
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
