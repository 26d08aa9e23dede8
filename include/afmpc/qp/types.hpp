#pragma once
/// Settings, statuses and the result of a qp::Solver solve (include/afmpc/qp/solver.hpp), and the
/// solver's capacity.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "afmpc/scalar.hpp"

namespace afmpc::qp {

// The solver's capacity, set when the core is configured (CMake AFMPC_QP_MAX_VARIABLES and
// AFMPC_QP_MAX_CONSTRAINTS, defaults 48 and 192; a consumer gets them from the afmpc::core target).
#ifndef AFMPC_QP_MAX_VARIABLES
#define AFMPC_QP_MAX_VARIABLES 48
#endif
#ifndef AFMPC_QP_MAX_CONSTRAINTS
#define AFMPC_QP_MAX_CONSTRAINTS 192
#endif

/// Capacity of the fixed-size result vectors, of every buffer of the solver and of a solve's
/// stack (and upper limit of Solver's max sizes). A firmware sets it to its QP (docs/embedded.md).
inline constexpr int kMaxVariables = AFMPC_QP_MAX_VARIABLES;
inline constexpr int kMaxConstraints = AFMPC_QP_MAX_CONSTRAINTS;
static_assert(kMaxVariables >= 1 && kMaxVariables <= 64, "the solver's masks hold 64 variables");
static_assert(kMaxConstraints >= 1 && kMaxConstraints <= 1024, "AFMPC_QP_MAX_CONSTRAINTS: 1 .. 1024");

#ifndef AFMPC_QP_BLOCK_SPLIT
#define AFMPC_QP_BLOCK_SPLIT 1
#endif
/// Whether the solver has the independent-block split (Settings::decompose; CMake
/// AFMPC_QP_BLOCK_SPLIT, off in the firmware build).
inline constexpr bool kHasBlockSplit = AFMPC_QP_BLOCK_SPLIT != 0;

/// Dynamic-size vectors with fixed capacity: resizing them never touches the heap.
using VariableVector = Eigen::Matrix<Real, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxVariables, 1>;
using ConstraintVector = Eigen::Matrix<Real, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxConstraints, 1>;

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
  Real feasibility_tolerance = AFMPC_SCALAR_TOLERANCE(1e-9, 1e-4);
  /// A constraint is added when its violation exceeds
  /// activation_tolerance * (1 + |bound| + ||a||_1 ||x||_inf)  (a = e_i for a bound).
  Real activation_tolerance = AFMPC_SCALAR_TOLERANCE(1e-12, 5e-6);
  /// A constraint normal n is dependent on the active ones when ||J2' n|| <= this * ||J' n||.
  Real dependency_tolerance = AFMPC_SCALAR_TOLERANCE(1e-11, 1e-5);
  /// H is not positive definite when a Cholesky pivot is <= this * max_i H_ii.
  Real pivot_tolerance = AFMPC_SCALAR_TOLERANCE(1e-14, 1e-6);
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
  /// false: always one QP. A build without the split (kHasBlockSplit false) defaults to false and
  /// refuses true.
  bool decompose = kHasBlockSplit;
};

/// Per-constraint activity in the final active set.
enum class Activity : std::int8_t { lower = -1, inactive = 0, upper = 1, equality = 2 };

/// What became of a warm start (docs/qp-solver.md, "Warm start"). S is the previous QP's final
/// active set, S' the one before it. The two declines are tested only with Hessian::unchanged.
enum class WarmStartOutcome : std::uint8_t {
  cold,           ///< a cold solve, or nothing kept (first solve, reset, other sizes, S empty)
  kept,           ///< started from S
  unsettled,      ///< declined, solved cold: |S delta S'| > max(2, |S| / 2), the sets do not settle
  poor_start,     ///< declined, solved cold: -H^-1 f meets >= half of S's inequalities, infeasible
  unconstrained,  ///< -H^-1 f meets >= half of them and is feasible: started from an empty set
};

/// A warm start that was declined and solved cold instead.
[[nodiscard]] constexpr bool declined_warm_start(WarmStartOutcome outcome) noexcept {
  return outcome == WarmStartOutcome::unsettled || outcome == WarmStartOutcome::poor_start;
}

/// Filled by every solve. All storage is fixed-capacity: no heap allocation ever.
struct Result {
  Status status = Status::optimal;
  /// Dual iterations (constraint additions and deletions of the GI loop). The warm-start
  /// prefix (re-adding the previous active set) is counted in warm_start_constraints instead.
  int iterations = 0;
  int warm_start_constraints = 0;                        ///< constraints kept from the previous active set
  WarmStartOutcome warm_start = WarmStartOutcome::cold;  ///< what became of a Start::warm request
  int warm_start_met = 0;  ///< inequalities of the kept set met by -H^-1 f (0 unless tested)
  /// Independent blocks the QP was solved as (Settings::decompose); 1 when not split.
  int blocks = 1;
  VariableVector x;                         ///< primal solution (or last iterate), n
  VariableVector multipliers_variable;      ///< bound multipliers, n (qp-format.md sign convention)
  ConstraintVector multipliers_constraint;  ///< general-constraint multipliers, m
  bool primal_feasible = false;             ///< x satisfies all constraints within tolerance
  Real max_violation = 0.0;                 ///< largest absolute constraint violation of x
  /// Final active set in the order it was built (block after block when split): index i < n is
  /// the bound on x_i, index n + j is row j of A. Only the first active_set_size entries are
  /// meaningful.
  std::array<int, kMaxVariables> active_set{};
  int active_set_size = 0;
  std::array<Activity, kMaxVariables> activity_variable{};      ///< first n entries meaningful
  std::array<Activity, kMaxConstraints> activity_constraint{};  ///< first m entries meaningful
};

}  // namespace afmpc::qp
