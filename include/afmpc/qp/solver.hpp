#pragma once
/// Dense dual active-set QP solver (API; see the implementation notes below).
#include <Eigen/Core>
#include <cstdint>

#include "afmpc/qp/problem.hpp"

namespace afmpc::qp {

enum class Status : std::uint8_t {
  optimal,                ///< KKT point found
  iteration_limit,        ///< cap reached; Result::x is the last iterate, see primal_feasible
  primal_infeasible,      ///< no x satisfies the constraints
  not_positive_definite,  ///< H is not (numerically) positive definite
};

/// How to start a solve.
enum class Start : std::uint8_t {
  cold,  ///< from the unconstrained minimiser, empty active set
  warm,  ///< from the previous call's final active set (same n and m required; else cold)
};

/// Whether H is the same as in the previous solve (its factorisation is then reused).
enum class Hessian : std::uint8_t { changed, unchanged };

struct Settings {
  int max_iterations = 0;            ///< 0: automatic cap, 5 (n + m) + 10
  double feasibility_tolerance = 1e-9;  ///< scaled primal violation accepted as feasible
};

/// Per-constraint activity in the final active set.
enum class Activity : std::int8_t { lower = -1, inactive = 0, upper = 1, equality = 2 };

/// Filled by every solve. Vectors are sized to the problem (no allocation after the first
/// solve at a given size: storage is reserved for the maximum sizes at construction).
struct Result {
  Status status = Status::optimal;
  int iterations = 0;
  Eigen::VectorXd x;                      ///< primal solution (or last iterate), n
  Eigen::VectorXd multipliers_variable;   ///< bound multipliers, n (qp-format.md sign convention)
  Eigen::VectorXd multipliers_constraint; ///< general-constraint multipliers, m
  bool primal_feasible = false;           ///< x satisfies all constraints within tolerance
  double max_violation = 0.0;             ///< largest absolute constraint violation of x
};

/// Sign convention (qp-format.md): lambda > 0 means the upper side is active, lambda < 0 the
/// lower side, and  H x + f + lambda_box + A' lambda_A = 0  at the optimum.
class Solver {
 public:
  Solver(int max_variables, int max_constraints, Settings settings = {});

  /// Solve; performs no heap allocation when n <= max_variables and m <= max_constraints.
  Status solve(const Problem& problem, Start start = Start::cold, Hessian hessian = Hessian::changed);

  [[nodiscard]] const Result& result() const noexcept;
};

/// Scaled KKT residuals of a (problem, result) pair, computed independently of the solver.
struct KktResiduals {
  double stationarity = 0.0;      ///< ||H x + f + lambda_box + A' lambda_A||_inf / (1 + scale)
  double primal_feasibility = 0.0;
  double dual_feasibility = 0.0;  ///< wrong-sign multipliers on inactive/one-sided constraints
  double complementarity = 0.0;
  [[nodiscard]] double worst() const;
};
KktResiduals kkt_residuals(const Problem& problem, const Result& result);

}  // namespace afmpc::qp
